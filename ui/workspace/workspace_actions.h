#pragma once
// The keyboard of the workspace (docs/architecture.md, UI conventions), each key a QAction with its
// shortcut, so menus, tool bars and the key reference window are all built from the same objects:
// Space play/pause; Left/Right one frame (Alt: ten); Ctrl+Left/Right previous/next key pose;
// PgUp/PgDn previous/next beat; A accept and next; R reject and next; Enter add a key pose at
// the cursor; Delete remove it; B add a beat at the cursor, Shift+B delete the nearest; plus slow
// playback, zoom and pan, and nudging the offset.
#include <memory>

#include <QList>
#include <QObject>

#include "analysis_snapshot.h"

class QAction;
class QActionGroup;
class QWidget;

namespace kp::ui {

class KeyPoseModel;
class TimeCursor;
class TimelineWidget;
class Transport;

class WorkspaceActions : public QObject {
  Q_OBJECT
public:
  WorkspaceActions(TimeCursor* cursor, Transport* transport, KeyPoseModel* review_model,
                   TimelineWidget* timeline, QWidget* window);

  void setSnapshot(std::shared_ptr<const AnalysisSnapshot> snapshot);

  QList<QAction*> transportActions() const { return transport_; }
  QList<QAction*> reviewActions() const { return review_; }
  QList<QAction*> viewActions() const { return view_; }
  QList<QAction*> offsetActions() const { return offset_; }
  QAction* playAction() const { return play_; }

  // The key pose the review keys act on: the one at the cursor (within half a frame or 40 ms).
  int keyPoseAtCursor() const;
  // The beat nearest the cursor within tolerance_s (its id), or 0: what B and Shift+B act on.
  int beatAtCursor(double tolerance_s) const;
  static constexpr double kOffsetNudge_s = 0.010;

signals:
  void offsetNudged(double delta_s);

private:
  QAction* make(QList<QAction*>& list, const QString& text, const QKeySequence& key,
                const QString& tip);
  void stepFrames(int frames);
  void goToBeat(int direction);
  void goToKeyPose(int direction);
  void moveKeyPoseToBeat(int direction);
  void moveKeyPoseByFrames(int frames);
  void review(bool accept);
  void moveCursorTo(double t);
  double cursorTolerance() const;  // half a frame, at least 40 ms

  TimeCursor* cursor_;
  Transport* transport_engine_;
  KeyPoseModel* review_model_;
  TimelineWidget* timeline_;
  QWidget* window_;
  std::shared_ptr<const AnalysisSnapshot> snapshot_;
  QList<QAction*> transport_, review_, view_, offset_;
  QAction* play_ = nullptr;
  QActionGroup* speeds_ = nullptr;
};

}  // namespace kp::ui
