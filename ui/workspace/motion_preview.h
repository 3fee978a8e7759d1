#pragma once
// A front view (x across, z up) of one frame of a clip, after a change of up axis and scale
// relative to how it was loaded: the import dialog's live preview. Painted with QPainter, so it
// works without OpenGL.
#include <memory>

#include <QWidget>

#include "motion/motion_clip.h"

namespace kp::ui {

class MotionPreview : public QWidget {
  Q_OBJECT
public:
  explicit MotionPreview(QWidget* parent = nullptr);
  void setClip(std::shared_ptr<const MotionClip> clip);
  // The clip was loaded with the file's axis `loaded_up` ('x', 'y' or 'z') up; shown with `up`
  // up instead (motion/world_axes.h), its coordinates multiplied by scale.
  void setTransform(char loaded_up, char up, double scale);
  double figureHeight() const { return height_m_; }  // metres, after the transform

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  std::vector<Eigen::Vector3f> framePoints() const;
  std::shared_ptr<const MotionClip> clip_;
  char loaded_up_ = 'z', up_ = 'z';
  double scale_ = 1.0;
  double height_m_ = 0.0;
};

}  // namespace kp::ui
