#include "workspace/review_export.h"

#include <algorithm>

#include <QPainter>
#include <QPdfWriter>
#include <QPixmap>
#include <QSaveFile>
#include <QWidget>

#include "annotation/key_pose_sheet.h"
#include "annotation/motion_export.h"
#include "common/file_error.h"

namespace kp::ui {
namespace {

// Written through QSaveFile: the picture replaces the file only once complete (atomic, as the
// core writers are).
class PictureFile {
public:
  explicit PictureFile(const QString& path) : file_(path) {
    if (!file_.open(QIODevice::WriteOnly))
      throw FileError(path.toStdString(), "", file_.errorString().toStdString());
  }
  QIODevice* device() { return &file_; }
  void commit() {
    if (!file_.commit())
      throw FileError(file_.fileName().toStdString(), "", file_.errorString().toStdString());
  }

private:
  QSaveFile file_;
};

void write_timeline_png(const QString& path, QWidget* timeline) {
  PictureFile file(path);
  if (!timeline->grab().save(file.device(), "PNG"))
    throw FileError(path.toStdString(), "", "the PNG encoder failed");
  file.commit();
}

void write_timeline_pdf(const QString& path, QWidget* timeline) {
  PictureFile file(path);
  {
    QPdfWriter writer(file.device());
    writer.setPageOrientation(QPageLayout::Landscape);
    writer.setTitle(QStringLiteral("Keypose Studio timeline"));
    QPainter painter(&writer);
    // The widget at its own size, scaled to fit the page (keeping its proportions).
    const QSize size = timeline->size();
    const double scale = std::min(double(writer.width()) / std::max(1, size.width()),
                                  double(writer.height()) / std::max(1, size.height()));
    painter.scale(scale, scale);
    timeline->render(&painter);
  }
  file.commit();
}

}  // namespace

bool writes_folder(ReviewExport format) {
  return format == ReviewExport::Clips;
}
bool needs_motion(ReviewExport format) {
  return format == ReviewExport::C3dEvents || format == ReviewExport::Clips;
}

QString file_suffix(ReviewExport format) {
  switch (format) {
    case ReviewExport::Csv:
      return QStringLiteral("csv");
    case ReviewExport::Json:
      return QStringLiteral("json");
    case ReviewExport::Audacity:
      return QStringLiteral("txt");
    case ReviewExport::Elan:
      return QStringLiteral("eaf");
    case ReviewExport::C3dEvents:
      return QStringLiteral("c3d");
    case ReviewExport::Clips:
      return {};
    case ReviewExport::KeyPoseSheet:
      return QStringLiteral("pdf");
    case ReviewExport::TimelinePng:
      return QStringLiteral("png");
    case ReviewExport::TimelinePdf:
      return QStringLiteral("pdf");
  }
  return {};
}

void export_review(ReviewExport format, const QString& path, const ReviewExportInputs& in) {
  const std::string out = path.toStdString();
  const AnnotationDocument& d = *in.document;
  if (needs_motion(format) && !in.clip)
    throw FileError(out, "", "this export needs the motion capture, and none is loaded");
  switch (format) {
    case ReviewExport::Csv:
      write_key_poses_csv(out, d);
      return;
    case ReviewExport::Json:
      write_key_poses_json(out, d, in.source);
      return;
    case ReviewExport::Audacity:
      write_audacity_labels(out, d);
      return;
    case ReviewExport::Elan:
      write_elan_eaf(out, d, in.source);
      return;
    case ReviewExport::C3dEvents:
      write_c3d_with_key_poses(out, *in.clip, d);
      return;
    case ReviewExport::Clips:
      write_primitive_clips(out, in.source.motion_path, *in.clip, d);
      return;
    case ReviewExport::KeyPoseSheet: {
      SheetOptions options;
      options.title = in.title;
      options.language = in.language;
      options.clip = in.clip;
      write_key_pose_sheet(out, d, in.source, options);
      return;
    }
    case ReviewExport::TimelinePng:
      write_timeline_png(path, in.timeline);
      return;
    case ReviewExport::TimelinePdf:
      write_timeline_pdf(path, in.timeline);
      return;
  }
}

}  // namespace kp::ui
