#pragma once
// The printable key pose sheet (PDF, A4): a header with the inputs, provenance and review counts
// (and the score when a reference is loaded), timeline strips with the beats and the key poses
// (each status its own colour AND shape), and a table of every key pose: number, stick figure,
// time, frame, status, parts, note. Labels in English or Japanese.
#include <string>

#include "annotation/annotation_document.h"
#include "annotation/annotation_export.h"
#include "motion/motion_clip.h"

namespace kp {

struct SheetOptions {
  std::string title;                 // e.g. the session's name; "" = "Key poses"
  std::string language = "en";       // "en" or "ja"
  const MotionClip* clip = nullptr;  // for the stick figures; null = no figures
  double seconds_per_strip = 15.0;
};

std::string key_pose_sheet_pdf(const AnnotationDocument& document, const ExportSource& source,
                               const SheetOptions& options);
void write_key_pose_sheet(const std::string& path, const AnnotationDocument& document,
                          const ExportSource& source, const SheetOptions& options);

}  // namespace kp
