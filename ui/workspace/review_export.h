#pragma once
// File > Export: the reviewed key poses in the formats of core/annotation (docs/export-formats.md)
// and pictures of the timeline, each written to a path given by the caller (the menu asks for it
// with a dialog; tests pass it directly). Errors are thrown (kp::FileError) for the window's
// banner.
#include <string>

#include <QString>

#include "annotation/annotation_export.h"
#include "workspace/timeline_picture.h"

namespace kp {
struct ExportFormat;
struct MotionClip;
}  // namespace kp

namespace kp::ui {

enum class ReviewExport {
  Csv,
  Json,
  Audacity,
  Elan,
  C3dEvents,
  Clips,
  KeyPoseSheet,
  TimelinePng,
  TimelineSvg,
  TimelinePdf
};

struct ReviewExportInputs {
  const AnnotationDocument* document = nullptr;
  ExportSource source;
  const MotionClip* clip = nullptr;    // needed by C3D events and clips; figures in the sheet
  TimelineWidget* timeline = nullptr;  // for the pictures
  TimelinePictureSize picture;         // their size and resolution (zeros: as on screen)
  std::string title;                   // of the key pose sheet
  std::string language = "en";         // of the key pose sheet ("en" or "ja")
  ExportOptions options;               // rejected key poses in the key pose lists, or not
};

// The row of core/annotation/export_formats.h behind a format; null for the pictures of the
// timeline, which only the application writes.
const ExportFormat* core_format(ReviewExport format);

// Clips writes a folder (path is a directory); every other format one file.
bool writes_folder(ReviewExport format);
bool needs_motion(ReviewExport format);
QString file_suffix(ReviewExport format);  // "csv", ... ("" for the clips folder)

void export_review(ReviewExport format, const QString& path, const ReviewExportInputs& inputs);

}  // namespace kp::ui
