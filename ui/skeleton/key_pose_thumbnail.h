#pragma once
// One thumbnail of the key pose gallery: the skeleton at a key pose's time, its time, and its
// review status as a coloured frame AND a symbol (? detected, check accepted, arrows moved, cross
// rejected, plus added). Status colours avoid red and green, which mean left and right here.
// Reference key poses have a plain grey frame and no symbol. A click (or Space) presses it.
#include <QAbstractButton>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "annotation/annotation_document.h"
#include "skeleton/skeleton_figure.h"

namespace kp::ui {

class KeyPoseThumbnail : public QAbstractButton {
  Q_OBJECT
public:
  // status: none for a reference key pose.
  KeyPoseThumbnail(double time_s, std::optional<KeyPoseStatus> status,
                   std::shared_ptr<const SkeletonFigure> figure, std::vector<Eigen::Vector3f> pose,
                   QWidget* parent = nullptr);

  double time() const { return time_s_; }
  std::optional<KeyPoseStatus> status() const { return status_; }
  void setCurrent(bool current);  // the cursor is at this key pose
  bool isCurrent() const { return current_; }

  QSize sizeHint() const override;

  static QColor statusColour(std::optional<KeyPoseStatus> status);
  static QString statusName(KeyPoseStatus status);

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  void paintSymbol(QPainter& painter, const QRectF& badge) const;

  double time_s_;
  std::optional<KeyPoseStatus> status_;
  std::shared_ptr<const SkeletonFigure> figure_;
  std::vector<Eigen::Vector3f> pose_;
  bool current_ = false;
};

}  // namespace kp::ui
