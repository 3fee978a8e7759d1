#include "workspace/review_export.h"

#include "annotation/export_formats.h"
#include "common/file_error.h"
#include "workspace/timeline_picture.h"

namespace kp::ui {

const ExportFormat* core_format(ReviewExport format) {
  switch (format) {
    case ReviewExport::Csv:
      return find_export_format("csv");
    case ReviewExport::Json:
      return find_export_format("json");
    case ReviewExport::Audacity:
      return find_export_format("audacity");
    case ReviewExport::Elan:
      return find_export_format("eaf");
    case ReviewExport::C3dEvents:
      return find_export_format("c3d-events");
    case ReviewExport::Clips:
      return find_export_format("clips");
    case ReviewExport::KeyPoseSheet:
      return find_export_format("pdf");
    case ReviewExport::TimelinePng:
    case ReviewExport::TimelineSvg:
    case ReviewExport::TimelinePdf:
      return nullptr;
  }
  return nullptr;
}

bool writes_folder(ReviewExport format) {
  const ExportFormat* f = core_format(format);
  return f && f->writes_folder;
}
bool needs_motion(ReviewExport format) {
  const ExportFormat* f = core_format(format);
  return f && f->needs_motion;
}

QString file_suffix(ReviewExport format) {
  if (const ExportFormat* f = core_format(format)) return QString::fromLatin1(f->suffix);
  switch (format) {
    case ReviewExport::TimelinePng:
      return QStringLiteral("png");
    case ReviewExport::TimelineSvg:
      return QStringLiteral("svg");
    default:
      return QStringLiteral("pdf");
  }
}

void export_review(ReviewExport format, const QString& path, const ReviewExportInputs& in) {
  if (const ExportFormat* f = core_format(format)) {
    ExportInputs inputs;
    inputs.document = in.document;
    inputs.source = in.source;
    inputs.clip = in.clip;
    inputs.title = in.title;
    inputs.language = in.language;
    inputs.options = in.options;
    write_export(*f, path.toStdString(), inputs);
    return;
  }
  if (!in.timeline) throw FileError(path.toStdString(), "", "there is no timeline to draw");
  const TimelinePictureFormat picture =
      format == ReviewExport::TimelinePng   ? TimelinePictureFormat::Png
      : format == ReviewExport::TimelineSvg ? TimelinePictureFormat::Svg
                                            : TimelinePictureFormat::Pdf;
  write_timeline_picture(picture, path, *in.timeline, in.picture);
}

}  // namespace kp::ui
