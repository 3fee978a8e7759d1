#pragma once
// File > Export > Timeline as PNG/SVG/PDF asks first for the picture's size (pixels) and, for a
// PNG, its resolution (dots per inch), starting from the timeline's size on screen.
#include <QDialog>

#include "workspace/timeline_picture.h"

class QSpinBox;

namespace kp::ui {

class TimelinePictureDialog : public QDialog {
  Q_OBJECT
public:
  // with_resolution: show the resolution (PNG); SVG and PDF are vector pictures.
  TimelinePictureDialog(TimelinePictureSize initial, bool with_resolution,
                        QWidget* parent = nullptr);
  TimelinePictureSize size() const;

  QSpinBox* widthBox() const { return width_; }
  QSpinBox* heightBox() const { return height_; }
  QSpinBox* resolutionBox() const { return dpi_; }

private:
  QSpinBox* width_;
  QSpinBox* height_;
  QSpinBox* dpi_;
};

}  // namespace kp::ui
