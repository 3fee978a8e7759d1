#include "workspace/review_export.h"

#include <algorithm>

#include <QPainter>
#include <QPdfWriter>
#include <QPixmap>
#include <QSaveFile>
#include <QWidget>

#include "annotation/export_formats.h"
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
  return format == ReviewExport::TimelinePng ? QStringLiteral("png") : QStringLiteral("pdf");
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
  if (format == ReviewExport::TimelinePng)
    write_timeline_png(path, in.timeline);
  else
    write_timeline_pdf(path, in.timeline);
}

}  // namespace kp::ui
