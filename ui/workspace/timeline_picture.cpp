#include "workspace/timeline_picture.h"

#include <qcustomplot.h>
#include <QImage>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>

#include "common/file_error.h"
#include "timeline/timeline_widget.h"

namespace kp::ui {
namespace {

[[noreturn]] void fail(const QString& path, const QString& why) {
  throw FileError(path.toStdString(), "", why.toStdString());
}

// Written through QSaveFile: the picture replaces the file only once complete.
class PictureFile {
public:
  explicit PictureFile(const QString& path) : file_(path) {
    if (!file_.open(QIODevice::WriteOnly)) fail(path, file_.errorString());
  }
  QIODevice* device() { return &file_; }
  void commit() {
    if (!file_.commit()) fail(file_.fileName(), file_.errorString());
  }

private:
  QSaveFile file_;
};

}  // namespace

TimelinePictureSize resolved_picture_size(const TimelineWidget& timeline,
                                          TimelinePictureSize size) {
  const QSize screen = timeline.plot()->size();
  if (size.width <= 0) size.width = screen.width();
  if (size.height <= 0) size.height = screen.height();
  if (size.dpi <= 0) size.dpi = 96;
  return size;
}

void write_timeline_picture(TimelinePictureFormat format, const QString& path,
                            TimelineWidget& timeline, TimelinePictureSize size) {
  size = resolved_picture_size(timeline, size);
  const QSize layout(size.width, size.height);
  PictureFile file(path);
  switch (format) {
    case TimelinePictureFormat::Png: {
      const double scale = size.dpi / 96.0;
      QImage image(QSize(qRound(size.width * scale), qRound(size.height * scale)),
                   QImage::Format_ARGB32_Premultiplied);
      if (image.isNull()) fail(path, QStringLiteral("the picture is too large"));
      image.fill(Qt::white);
      image.setDotsPerMeterX(qRound(size.dpi / 0.0254));
      image.setDotsPerMeterY(qRound(size.dpi / 0.0254));
      {
        QCPPainter painter(&image);
        painter.scale(scale, scale);
        timeline.paintPicture(painter, layout);
      }
      if (!image.save(file.device(), "PNG")) fail(path, QStringLiteral("the PNG encoder failed"));
      break;
    }
    case TimelinePictureFormat::Svg: {
      QSvgGenerator svg;
      svg.setOutputDevice(file.device());
      svg.setSize(layout);
      svg.setViewBox(QRect(QPoint(0, 0), layout));
      svg.setTitle(QStringLiteral("Keypose Studio timeline"));
      QCPPainter painter(&svg);
      timeline.paintPicture(painter, layout);
      break;
    }
    case TimelinePictureFormat::Pdf: {
      // One page of the picture's size (a pixel drawn as a point), fonts embedded by Qt.
      QPdfWriter pdf(file.device());
      pdf.setTitle(QStringLiteral("Keypose Studio timeline"));
      pdf.setCreator(QStringLiteral("Keypose Studio"));
      pdf.setPageSize(QPageSize(QSizeF(size.width, size.height), QPageSize::Point));
      pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
      pdf.setResolution(72);
      QCPPainter painter(&pdf);
      timeline.paintPicture(painter, layout);
      break;
    }
  }
  file.commit();
}

}  // namespace kp::ui
