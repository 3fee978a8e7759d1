#include "workspace/workspace_actions.h"

#include <cmath>

#include <QAction>
#include <QActionGroup>
#include <QWidget>

#include "playback/transport.h"
#include "review/key_pose_model.h"
#include "time_cursor.h"
#include "timeline/timeline_viewport.h"
#include "timeline/timeline_widget.h"
#include "workspace/cursor_navigation.h"

namespace kp::ui {

namespace {
// The id of the item (key pose or beat) nearest time_s within tolerance_s, or 0.
template <class Items>
int nearest_id(const Items& items, double time_s, double tolerance_s) {
  int best = 0;
  double best_distance = tolerance_s;
  for (const auto& item : items) {
    const double d = std::abs(item.time_s - time_s);
    if (d <= best_distance) {
      best_distance = d;
      best = item.id;
    }
  }
  return best;
}
}  // namespace

WorkspaceActions::WorkspaceActions(TimeCursor* cursor, Transport* transport,
                                   KeyPoseModel* review_model, TimelineWidget* timeline,
                                   QWidget* window)
    : QObject(window),
      cursor_(cursor),
      transport_engine_(transport),
      review_model_(review_model),
      timeline_(timeline),
      window_(window) {
  play_ = make(transport_, tr("Play / pause"), Qt::Key_Space,
               tr("Play or pause the music and the dance"));
  play_->setCheckable(true);
  connect(play_, &QAction::triggered, transport_engine_, &Transport::togglePlay);
  connect(transport_engine_, &Transport::playingChanged, play_, &QAction::setChecked);

  connect(make(transport_, tr("Back one frame"), Qt::Key_Left,
               tr("Move the cursor one motion frame back")),
          &QAction::triggered, this, [this] { stepFrames(-1); });
  connect(make(transport_, tr("Forward one frame"), Qt::Key_Right,
               tr("Move the cursor one motion frame on")),
          &QAction::triggered, this, [this] { stepFrames(1); });
  connect(make(transport_, tr("Back ten frames"), Qt::ALT | Qt::Key_Left,
               tr("Move the cursor ten frames back")),
          &QAction::triggered, this, [this] { stepFrames(-10); });
  connect(make(transport_, tr("Forward ten frames"), Qt::ALT | Qt::Key_Right,
               tr("Move the cursor ten frames on")),
          &QAction::triggered, this, [this] { stepFrames(10); });
  connect(make(transport_, tr("Previous key pose"), Qt::CTRL | Qt::Key_Left,
               tr("Go to the previous key pose")),
          &QAction::triggered, this, [this] { goToKeyPose(-1); });
  connect(make(transport_, tr("Next key pose"), Qt::CTRL | Qt::Key_Right,
               tr("Go to the next key pose")),
          &QAction::triggered, this, [this] { goToKeyPose(1); });
  connect(make(transport_, tr("Previous beat"), Qt::Key_PageUp, tr("Go to the previous beat")),
          &QAction::triggered, this, [this] { goToBeat(-1); });
  connect(make(transport_, tr("Next beat"), Qt::Key_PageDown, tr("Go to the next beat")),
          &QAction::triggered, this, [this] { goToBeat(1); });

  connect(make(transport_, tr("Go to start"), Qt::Key_Home, tr("Move the cursor to the start")),
          &QAction::triggered, this, [this] { moveCursorTo(0.0); });
  connect(make(transport_, tr("Go to end"), Qt::Key_End, tr("Move the cursor to the end")),
          &QAction::triggered, this, [this] { moveCursorTo(cursor_->duration()); });

  speeds_ = new QActionGroup(this);
  const struct {
    double rate;
    const char* text;
    Qt::Key key;
  } rates[] = {{1.0, QT_TR_NOOP("Normal speed"), Qt::Key_8},
               {0.5, QT_TR_NOOP("Half speed"), Qt::Key_9},
               {0.25, QT_TR_NOOP("Quarter speed"), Qt::Key_0}};
  for (const auto& r : rates) {
    QAction* a = make(transport_, tr(r.text), r.key, tr("Play at this speed"));
    a->setCheckable(true);
    a->setChecked(r.rate == 1.0);
    a->setActionGroup(speeds_);
    const double rate = r.rate;
    connect(a, &QAction::triggered, transport_engine_,
            [this, rate] { transport_engine_->setRate(rate); });
  }

  connect(make(review_, tr("Accept and next"), Qt::Key_A,
               tr("Accept the key pose at the cursor and go to the next one to review")),
          &QAction::triggered, this, [this] { review(true); });
  connect(make(review_, tr("Reject and next"), Qt::Key_R,
               tr("Reject the key pose at the cursor and go to the next one to review")),
          &QAction::triggered, this, [this] { review(false); });
  QAction* add =
      make(review_, tr("Add key pose"), Qt::Key_Return, tr("Add a key pose at the cursor"));
  add->setShortcuts({QKeySequence(Qt::Key_Return), QKeySequence(Qt::Key_Enter)});
  connect(add, &QAction::triggered, this, [this] {
    if (!keyPoseAtCursor()) review_model_->addKeyPose(cursor_->time());
  });
  connect(
      make(review_, tr("Delete key pose"), Qt::Key_Delete, tr("Remove the key pose at the cursor")),
      &QAction::triggered, this, [this] {
        if (const int id = keyPoseAtCursor()) review_model_->deleteKeyPose(id);
      });
  // The key pose at the cursor moved without the mouse: to a beat, or by one frame.
  connect(make(review_, tr("Move key pose to previous beat"), Qt::CTRL | Qt::Key_PageUp,
               tr("Move the key pose at the cursor to the beat before it")),
          &QAction::triggered, this, [this] { moveKeyPoseToBeat(-1); });
  connect(make(review_, tr("Move key pose to next beat"), Qt::CTRL | Qt::Key_PageDown,
               tr("Move the key pose at the cursor to the beat after it")),
          &QAction::triggered, this, [this] { moveKeyPoseToBeat(1); });
  connect(make(review_, tr("Move key pose one frame earlier"), Qt::CTRL | Qt::SHIFT | Qt::Key_Left,
               tr("Move the key pose at the cursor one motion frame back")),
          &QAction::triggered, this, [this] { moveKeyPoseByFrames(-1); });
  connect(make(review_, tr("Move key pose one frame later"), Qt::CTRL | Qt::SHIFT | Qt::Key_Right,
               tr("Move the key pose at the cursor one motion frame on")),
          &QAction::triggered, this, [this] { moveKeyPoseByFrames(1); });
  // Beat lines a master corrects; dragging one on the timeline moves it.
  connect(make(review_, tr("Add beat"), Qt::Key_B, tr("Add a beat line at the cursor")),
          &QAction::triggered, this, [this] {
            if (!beatAtCursor(cursorTolerance())) review_model_->addBeat(cursor_->time());
          });
  connect(make(review_, tr("Delete beat"), Qt::SHIFT | Qt::Key_B,
               tr("Remove the beat line nearest the cursor (within a quarter of a beat)")),
          &QAction::triggered, this, [this] {
            const double period = review_model_->document().beat_period_s;
            if (const int id = beatAtCursor(period > 0 ? period / 4 : 0.1))
              review_model_->deleteBeat(id);
          });
  QAction* undo = review_model_->undoStack()->createUndoAction(this, tr("Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = review_model_->undoStack()->createRedoAction(this, tr("Redo"));
  // The platform's redo keys (Ctrl+Shift+Z here) and Ctrl+Y, as most editors on every platform.
  QList<QKeySequence> redo_keys = QKeySequence::keyBindings(QKeySequence::Redo);
  if (!redo_keys.contains(QKeySequence(Qt::CTRL | Qt::Key_Y)))
    redo_keys << QKeySequence(Qt::CTRL | Qt::Key_Y);
  redo->setShortcuts(redo_keys);
  review_ << undo << redo;

  TimelineViewport* vp = timeline_->viewport();
  connect(make(view_, tr("Zoom in"), QKeySequence::ZoomIn, tr("Show less time, in more detail")),
          &QAction::triggered, vp, &TimelineViewport::zoomIn);
  connect(make(view_, tr("Zoom out"), QKeySequence::ZoomOut, tr("Show more time")),
          &QAction::triggered, vp, &TimelineViewport::zoomOut);
  connect(make(view_, tr("Zoom to fit"), Qt::CTRL | Qt::Key_0, tr("Show the whole performance")),
          &QAction::triggered, vp, &TimelineViewport::zoomToFit);
  connect(make(view_, tr("Zoom to selection"), Qt::Key_Z,
               tr("Show the time range selected with Shift+drag")),
          &QAction::triggered, timeline_, &TimelineWidget::zoomToSelection);
  connect(
      make(view_, tr("Scroll left"), Qt::SHIFT | Qt::Key_Left, tr("Move the view back by a tenth")),
      &QAction::triggered, vp, [vp] { vp->panByFraction(-0.1); });
  connect(
      make(view_, tr("Scroll right"), Qt::SHIFT | Qt::Key_Right, tr("Move the view on by a tenth")),
      &QAction::triggered, vp, [vp] { vp->panByFraction(0.1); });
  QAction* log = make(view_, tr("Logarithmic frequency"), Qt::Key_L,
                      tr("Spectrogram frequency axis: logarithmic or linear"));
  log->setCheckable(true);
  log->setChecked(timeline_->logFrequency());
  connect(log, &QAction::toggled, timeline_, &TimelineWidget::setLogFrequency);

  connect(make(offset_, tr("Music earlier by 10 ms"), Qt::Key_BracketLeft,
               tr("Nudge the offset between music and motion by -10 ms")),
          &QAction::triggered, this, [this] { emit offsetNudged(-kOffsetNudge_s); });
  connect(make(offset_, tr("Music later by 10 ms"), Qt::Key_BracketRight,
               tr("Nudge the offset between music and motion by +10 ms")),
          &QAction::triggered, this, [this] { emit offsetNudged(kOffsetNudge_s); });
}

QAction* WorkspaceActions::make(QList<QAction*>& list, const QString& text, const QKeySequence& key,
                                const QString& tip) {
  auto* a = new QAction(text, this);
  a->setShortcut(key);
  a->setToolTip(tip);
  a->setStatusTip(tip);
  a->setShortcutContext(Qt::WindowShortcut);
  window_->addAction(a);  // the shortcut works wherever the focus is in the window
  list << a;
  return a;
}

void WorkspaceActions::setSnapshot(std::shared_ptr<const AnalysisSnapshot> snapshot) {
  snapshot_ = std::move(snapshot);
}

void WorkspaceActions::moveCursorTo(double t) {
  cursor_->setTime(t);
  timeline_->viewport()->follow(cursor_->time());
}

void WorkspaceActions::stepFrames(int frames) {
  const MotionClip* clip = snapshot_ && snapshot_->motion ? snapshot_->motion.get() : nullptr;
  moveCursorTo(step_frames(cursor_->time(), frames, clip ? clip->frame_rate : 0.0,
                           clip ? clip->start_time_s : 0.0));
}

void WorkspaceActions::goToBeat(int direction) {
  std::vector<double> beats = review_model_->document().beat_times();
  if (beats.empty() && snapshot_ && snapshot_->result) beats = snapshot_->result->beats.times_s;
  const double t = cursor_->time();
  moveCursorTo(direction > 0 ? next_time(beats, t) : previous_time(beats, t));
}

void WorkspaceActions::moveKeyPoseToBeat(int direction) {
  const int id = keyPoseAtCursor();
  const KeyPose* k = id ? review_model_->document().key_pose(id) : nullptr;
  if (!k) return;
  const std::vector<double> beats = review_model_->document().beat_times();
  const double t = direction > 0 ? next_time(beats, k->time_s) : previous_time(beats, k->time_s);
  if (t == k->time_s || !review_model_->moveKeyPose(id, t)) return;
  moveCursorTo(t);
}

void WorkspaceActions::moveKeyPoseByFrames(int frames) {
  const int id = keyPoseAtCursor();
  const KeyPose* k = id ? review_model_->document().key_pose(id) : nullptr;
  const MotionClip* clip = snapshot_ && snapshot_->motion ? snapshot_->motion.get() : nullptr;
  if (!k || !clip || !(clip->frame_rate > 0)) return;
  const double t = step_frames(k->time_s, frames, clip->frame_rate, clip->start_time_s);
  if (t == k->time_s || !review_model_->moveKeyPose(id, t)) return;
  moveCursorTo(t);
}

void WorkspaceActions::goToKeyPose(int direction) {
  std::vector<double> times;
  for (const KeyPose& k : review_model_->document().key_poses()) times.push_back(k.time_s);
  const double t = cursor_->time();
  moveCursorTo(direction > 0 ? next_time(times, t) : previous_time(times, t));
}

double WorkspaceActions::cursorTolerance() const {
  const MotionClip* clip = snapshot_ && snapshot_->motion ? snapshot_->motion.get() : nullptr;
  return clip && clip->frame_rate > 0 ? std::max(0.5 / clip->frame_rate, 0.04) : 0.04;
}

int WorkspaceActions::beatAtCursor(double tolerance_s) const {
  return nearest_id(review_model_->document().beats(), cursor_->time(), tolerance_s);
}

int WorkspaceActions::keyPoseAtCursor() const {
  return nearest_id(review_model_->document().key_poses(), cursor_->time(), cursorTolerance());
}

void WorkspaceActions::review(bool accept) {
  const int id = keyPoseAtCursor();
  int next = -1;
  if (id)
    next = accept ? review_model_->acceptAndNext(id) : review_model_->rejectAndNext(id);
  else
    next = review_model_->nextToReview(cursor_->time());  // nothing here: go to the next one
  if (next > 0)
    if (const KeyPose* k = review_model_->document().key_pose(next)) moveCursorTo(k->time_s);
}

}  // namespace kp::ui
