#pragma once
// One thumbnail of the key pose gallery: the skeleton at a key pose's time, its time, and its
// review status as a coloured frame AND the status's mark in a badge, both from the one table of
// status styles (core/annotation/key_pose_status_style.h) that the timeline and the PDF sheet
// use. Status colours avoid red and green, which mean left and right here.
// Reference key poses have a plain grey frame and no symbol. A click (or Space) presses it.
// The figure comes from the gallery's PoseThumbnailCache when the thumbnail first paints.
#include <QAbstractButton>
#include <optional>

#include "annotation/annotation_document.h"

namespace kp::ui {

class PoseThumbnailCache;

class KeyPoseThumbnail : public QAbstractButton {
  Q_OBJECT
public:
  // status: none for a reference key pose. figures: may be null (no figure drawn); it must
  // outlive the thumbnail (the gallery owns both).
  KeyPoseThumbnail(double time_s, std::optional<KeyPoseStatus> status, PoseThumbnailCache* figures,
                   QWidget* parent = nullptr);

  double time() const { return time_s_; }
  std::optional<KeyPoseStatus> status() const { return status_; }
  // The same column of the gallery showing a key pose that was moved or reviewed.
  void setKeyPose(double time_s, std::optional<KeyPoseStatus> status);
  void setCurrent(bool current);  // the cursor is at this key pose
  bool isCurrent() const { return current_; }

  QSize sizeHint() const override;

  static QColor statusColour(std::optional<KeyPoseStatus> status);
  static QString statusName(KeyPoseStatus status);

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  void paintSymbol(QPainter& painter, const QRectF& badge) const;
  void describe();

  double time_s_;
  std::optional<KeyPoseStatus> status_;
  PoseThumbnailCache* figures_;
  bool current_ = false;
};

}  // namespace kp::ui
