// Editing on the timeline with the mouse, in the workspace window on a synthetic performance:
// beat lines dragged in the onset and spectrogram lanes (snapped to onset peaks or analysis
// frames, Shift free, a guide line, one undo step, Esc cancels, edited beats drawn apart, key
// poses snap to the corrected beat), beats added and deleted with B and Shift+B, and threshold
// lines dragged on their speed curves (the parameter panel follows, the analysis re-runs with the
// new value, Esc puts it back), and the lanes' text at 150 % (no overlaps). Real QMouseEvents
// on the QCustomPlot; the model is checked.
#include <qcustomplot.h>
#include <QAction>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QToolTip>
#include <QtTest>

#include "analysed_window.h"
#include "analysis/part_candidates.h"
#include "main_window.h"
#include "review/key_pose_model.h"
#include "synthetic_performance.h"
#include "time_cursor.h"
#include "timeline/beat_lines.h"
#include "timeline/beat_snap.h"
#include "timeline/key_pose_lane.h"
#include "timeline/lane_text_fit.h"
#include "timeline/speed_lane.h"
#include "timeline/threshold_drag.h"
#include "timeline/timeline_mouse.h"
#include "timeline/timeline_viewport.h"
#include "timeline/timeline_widget.h"
#include "tuning/parameter_panel.h"
#include "workspace/status_summary.h"

using namespace kp::ui;

namespace {

// A move with the left button held and the given modifiers (QTest::mouseMove has no modifiers).
void drag_move(QWidget* w, QPoint to, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QMouseEvent e(QEvent::MouseMove, QPointF(to), w->mapToGlobal(QPointF(to)), Qt::NoButton,
                Qt::LeftButton, modifiers);
  QApplication::sendEvent(w, &e);
}

// A hover: a move with no button held.
void hover(QWidget* w, QPoint at) {
  QMouseEvent e(QEvent::MouseMove, QPointF(at), w->mapToGlobal(QPointF(at)), Qt::NoButton,
                Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}

// With KP_SCREENSHOT_DIR set, a picture of the window mid-gesture (to look at, not compared).
void picture(QWidget* window, const char* name) {
  const QString dir = qEnvironmentVariable("KP_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  QApplication::processEvents();
  window->grab().save(dir + "/" + name + ".png");
}

const kp::Beat* beat_by_id(const KeyPoseModel& m, int id) {
  return m.document().beat(id);
}

bool contains(const std::vector<double>& v, double t) {
  return std::any_of(v.begin(), v.end(), [t](double x) { return std::abs(x - t) < 1e-9; });
}

}  // namespace

class TimelineEditingTest : public QObject {
  Q_OBJECT
  SyntheticPerformance* perf_ = nullptr;
  MainWindow* window_ = nullptr;
  QTemporaryDir recovery_;  // autosaves go here, never to the user's folder

  TimelineWidget* timeline() const { return window_->timeline(); }
  QCustomPlot* plot() const { return window_->timeline()->plot(); }
  KeyPoseModel* review() const { return window_->review(); }
  // Where the onset lane is, vertically (its middle).
  int onsetY() const { return timeline()->beatLaneRects()[1]->rect().center().y(); }
  // The analysis frame grid of the onset function, on the motion clock.
  bool onAnalysisFrame(double t) const {
    const auto s = window_->snapshot();
    const kp::OnsetFunction& d = s->audio->onset;
    const double f = (t + s->result->offset_s - d.first_time_s) * d.frame_rate;
    return std::abs(f - std::round(f)) < 1e-6;
  }
  // A beat inside the view with room on both sides, and its neighbours far enough to grab it.
  const kp::Beat& beatInView(double from_s) const {
    for (const kp::Beat& b : review()->document().beats())
      if (b.time_s > from_s) return b;
    return review()->document().beats().back();
  }

private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName(QStringLiteral("KeyposeTests"));
    perf_ = new SyntheticPerformance(20.0, 100.0);
    window_ = new MainWindow;
    window_->resize(1400, 900);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
    window_->activateWindow();  // window shortcuts (B, Shift+B) need the active window
    QVERIFY(QTest::qWaitForWindowActive(window_));
    QVERIFY2(open_analysed(*window_, *perf_, recovery_.path()), "the analysis never finished");
    window_->viewport()->setRange(4.0, 10.0);  // 100 BPM: a beat every 0.6 s, ~100 px apart
    timeline()->replotNow();
    QVERIFY(review()->document().beats().size() > 20);
  }
  void cleanupTestCase() {
    delete window_;
    delete perf_;
  }

  void beatSnapRules() {
    kp::OnsetFunction d;
    d.frame_rate = 100.0;
    d.first_time_s = 0.005;
    d.values.assign(300, 0.1f);
    d.values[150] = 1.0f;  // a strong onset at 1.505 s (audio clock)
    d.values[170] = 0.05f;
    BeatSnapGrid grid;
    grid.onset = &d;
    grid.onset_peak = largest_onset(d);
    grid.clocks.offset_s = 0.5;  // motion = audio - 0.5: the peak is at 1.005 s on the motion clock
    QCOMPARE(grid.onset_peak, 1.0f);
    BeatSnapTarget t = snap_beat(grid, 1.021, 0.03, false);
    QCOMPARE(t.kind, BeatSnapKind::OnsetPeak);
    QVERIFY(std::abs(t.time_s - 1.005) < 1e-12);
    t = snap_beat(grid, 1.021, 0.01, false);  // the peak out of reach: the nearest frame
    QCOMPARE(t.kind, BeatSnapKind::Frame);
    QVERIFY(std::abs(t.time_s - 1.025) < 1e-12);
    t = snap_beat(grid, 1.021, 0.03, true);  // Shift
    QCOMPARE(t.kind, BeatSnapKind::None);
    QCOMPARE(t.time_s, 1.021);
    // Without music: motion frames.
    BeatSnapGrid motion;
    motion.motion_rate = 120.0;
    t = snap_beat(motion, 1.0 + 0.4 / 120.0, 0.05, false);
    QCOMPARE(t.kind, BeatSnapKind::Frame);
    QVERIFY(std::abs(t.time_s - 1.0) < 1e-12);
  }

  void hoverShapesSayWhatAPressGrabs() {
    const kp::Beat b = beatInView(6.0);
    const int x = timeline()->xAt(b.time_s);
    hover(plot(), {x + 2, onsetY()});
    QCOMPARE(plot()->cursor().shape(), Qt::SizeHorCursor);
    hover(plot(), {x + 40, onsetY()});  // between two beats
    QCOMPARE(plot()->cursor().shape(), Qt::ArrowCursor);
    SpeedLane* lane = timeline()->speedLanes()[0];
    const int y = int(std::lround(
        lane->rect()->axis(QCPAxis::atLeft)->coordToPixel(lane->stopLine()->point1->coords().y())));
    hover(plot(), {x + 40, y + 2});
    QCOMPARE(plot()->cursor().shape(), Qt::SizeVerCursor);
    hover(plot(), {x + 40, onsetY()});
    QCOMPARE(plot()->cursor().shape(), Qt::ArrowCursor);
    // A key pose in its lane.
    const kp::KeyPose* pose = nullptr;
    for (const kp::KeyPose& k : review()->document().key_poses())
      if (k.time_s > window_->viewport()->start() + 0.5 &&
          k.time_s < window_->viewport()->end() - 0.5)
        pose = &k;
    QVERIFY(pose);
    const int ky = timeline()->keyPoseLane()->rect()->axis(QCPAxis::atLeft)->coordToPixel(1.0);
    hover(plot(), {timeline()->xAt(pose->time_s) + 3, ky});
    QCOMPARE(plot()->cursor().shape(), Qt::SizeHorCursor);
    hover(plot(), {timeline()->xAt(pose->time_s) + 3, onsetY()});
  }

  void beatDragSnapsShowsAGuideAndIsOneUndoStep() {
    QUndoStack* undo = review()->undoStack();
    const kp::Beat before = beatInView(6.0);
    const int id = before.id;
    const int x = timeline()->xAt(before.time_s);
    const int steps = undo->index();

    QTest::mousePress(plot(), Qt::LeftButton, {}, {x + 1, onsetY()});
    QVERIFY(review()->dragging());
    for (int dx = 5; dx <= 25; dx += 5) drag_move(plot(), {x + dx, onsetY()});
    const double placed = beat_by_id(*review(), id)->time_s;
    QVERIFY(placed > before.time_s + 0.02);
    QVERIFY2(onAnalysisFrame(placed), qPrintable(QString::number(placed, 'f', 6)));
    for (BeatLines* lines : timeline()->beatLines()) {
      QVERIFY(lines->guideShown());
      QCOMPARE(lines->guideTime(), placed);
    }
    QCOMPARE(undo->index(), steps);  // nothing pushed while dragging
    picture(window_, "beat-drag");
    QTest::mouseRelease(plot(), Qt::LeftButton, {}, {x + 25, onsetY()});
    QCOMPARE(undo->index(), steps + 1);
    QCOMPARE(window_->cursor()->time(), placed);  // the cursor goes to the dropped beat
    QVERIFY(beat_by_id(*review(), id)->edited);
    for (BeatLines* lines : timeline()->beatLines()) {
      QVERIFY(!lines->guideShown());
      QVERIFY(contains(lines->edited(), placed));  // drawn as edited
      QVERIFY(!contains(lines->detected(), placed));
      QVERIFY(!contains(lines->detected(), before.time_s));
    }

    undo->undo();  // back, and the lines follow
    QCOMPARE(beat_by_id(*review(), id)->time_s, before.time_s);
    QVERIFY(!beat_by_id(*review(), id)->edited);
    for (BeatLines* lines : timeline()->beatLines()) {
      QVERIFY(contains(lines->detected(), before.time_s));
      QVERIFY(!contains(lines->edited(), placed));
    }
    undo->redo();
    QCOMPARE(beat_by_id(*review(), id)->time_s, placed);
    QVERIFY(contains(timeline()->beatLines()[0]->edited(), placed));
    undo->undo();
  }

  void shiftMovesABeatFreelyAndEscCancels() {
    QUndoStack* undo = review()->undoStack();
    const kp::Beat before = beatInView(7.0);
    const int x = timeline()->xAt(before.time_s);
    const int steps = undo->index();
    QTest::mousePress(plot(), Qt::LeftButton, {}, {x, onsetY()});
    drag_move(plot(), {x + 17, onsetY()}, Qt::ShiftModifier);
    const double free_time = beat_by_id(*review(), before.id)->time_s;
    QCOMPARE(free_time, timeline()->timeAt(x + 17));  // exactly under the pointer
    QTest::mouseRelease(plot(), Qt::LeftButton, Qt::ShiftModifier, {x + 17, onsetY()});
    QCOMPARE(undo->index(), steps + 1);
    undo->undo();

    QTest::mousePress(plot(), Qt::LeftButton, {}, {x, onsetY()});
    drag_move(plot(), {x + 30, onsetY()});
    QVERIFY(beat_by_id(*review(), before.id)->time_s != before.time_s);
    QTest::keyClick(plot(), Qt::Key_Escape);
    QCOMPARE(beat_by_id(*review(), before.id)->time_s, before.time_s);
    QVERIFY(!review()->dragging());
    QVERIFY(!timeline()->beatLines()[0]->guideShown());
    drag_move(plot(), {x + 40, onsetY()});  // the rest of the gesture does nothing
    QTest::mouseRelease(plot(), Qt::LeftButton, {}, {x + 40, onsetY()});
    QCOMPARE(beat_by_id(*review(), before.id)->time_s, before.time_s);
    QCOMPARE(undo->index(), steps);
    // Esc without a drag is the window's again (Analysis > Cancel): the filter is gone.
    QVERIFY(!timeline()->mouse()->cancelDrag());
  }

  void aBeatDroppedNearAnOnsetLandsOnIt() {
    // The music has a strong onset on every beat: take the loudest frame of D(t) near a beat.
    const auto snapshot = window_->snapshot();
    const kp::OnsetFunction& d = snapshot->audio->onset;
    const double offset = snapshot->result->offset_s;
    const kp::Beat before = beatInView(8.5);
    int peak = -1;
    for (int i = 0; i < int(d.values.size()); ++i) {
      const double t = d.time(i) - offset;
      if (std::abs(t - before.time_s) < 0.1 && (peak < 0 || d.values[i] > d.values[peak])) peak = i;
    }
    QVERIFY(peak > 0);
    const double onset = d.time(peak) - offset;
    // Drag the beat 40 px away, then back to 3 px beside the onset, and drop it there.
    const int x = timeline()->xAt(before.time_s);
    QTest::mousePress(plot(), Qt::LeftButton, {}, {x, onsetY()});
    drag_move(plot(), {x + 40, onsetY()});
    QVERIFY(std::abs(beat_by_id(*review(), before.id)->time_s - onset) > 0.1);
    const int near = timeline()->xAt(onset) + 3;
    drag_move(plot(), {near, onsetY()});
    QTest::mouseRelease(plot(), Qt::LeftButton, {}, {near, onsetY()});
    QVERIFY2(
        std::abs(beat_by_id(*review(), before.id)->time_s - onset) < 1e-9,
        qPrintable(
            QString("%1 vs onset %2").arg(beat_by_id(*review(), before.id)->time_s).arg(onset)));
    if (beat_by_id(*review(), before.id)->time_s != before.time_s) review()->undoStack()->undo();
    QCOMPARE(beat_by_id(*review(), before.id)->time_s, before.time_s);
  }

  void spectrogramLaneDragsBeatsToo() {
    const kp::Beat before = beatInView(8.0);
    const int x = timeline()->xAt(before.time_s);
    const int y = timeline()->beatLaneRects()[0]->rect().center().y();
    QTest::mousePress(plot(), Qt::LeftButton, {}, {x, y});
    drag_move(plot(), {x - 20, y});
    QTest::mouseRelease(plot(), Qt::LeftButton, {}, {x - 20, y});
    QVERIFY(beat_by_id(*review(), before.id)->time_s < before.time_s - 0.05);
    review()->undoStack()->undo();
    QCOMPARE(beat_by_id(*review(), before.id)->time_s, before.time_s);
  }

  void keyPosesSnapToTheCorrectedBeat() {
    // Move a beat to a free place just after a key pose, then drag the key pose near it: it
    // lands on the corrected beat, not on the detected one.
    const auto& poses = review()->document().key_poses();
    const kp::KeyPose* pose = nullptr;
    for (const kp::KeyPose& k : poses)
      if (k.time_s > 5.0 && k.time_s < 9.0 && k.active()) {
        pose = &k;
        break;
      }
    QVERIFY(pose);
    const int pose_id = pose->id;
    const double pose_time = pose->time_s;
    // The beat after the pose, moved (freely) to 0.25 s after it.
    const kp::Beat* beat = nullptr;
    for (const kp::Beat& b : review()->document().beats())
      if (b.time_s > pose_time + 0.1) {
        beat = &b;
        break;
      }
    QVERIFY(beat);
    const int beat_id = beat->id;
    const int bx = timeline()->xAt(beat->time_s);
    const int target_x = timeline()->xAt(pose_time + 0.25);
    QTest::mousePress(plot(), Qt::LeftButton, {}, {bx, onsetY()});
    drag_move(plot(), {target_x, onsetY()}, Qt::ShiftModifier);
    QTest::mouseRelease(plot(), Qt::LeftButton, Qt::ShiftModifier, {target_x, onsetY()});
    const double corrected = beat_by_id(*review(), beat_id)->time_s;
    QCOMPARE(corrected, timeline()->timeAt(target_x));

    const int ky = timeline()->keyPoseLane()->rect()->axis(QCPAxis::atLeft)->coordToPixel(1.0);
    const int kx = timeline()->xAt(pose_time);
    QTest::mousePress(plot(), Qt::LeftButton, {}, {kx, ky});
    drag_move(plot(), {timeline()->xAt(corrected) + 3, ky});
    QTest::mouseRelease(plot(), Qt::LeftButton, {}, {timeline()->xAt(corrected) + 3, ky});
    QCOMPARE(review()->document().key_pose(pose_id)->time_s, corrected);
    // Esc during a key pose drag puts it back too.
    QTest::mousePress(plot(), Qt::LeftButton, {}, {timeline()->xAt(corrected), ky});
    drag_move(plot(), {timeline()->xAt(corrected) + 40, ky});
    QVERIFY(review()->document().key_pose(pose_id)->time_s != corrected);
    QTest::keyClick(plot(), Qt::Key_Escape);
    QCOMPARE(review()->document().key_pose(pose_id)->time_s, corrected);
    QTest::mouseRelease(plot(), Qt::LeftButton, {}, {timeline()->xAt(corrected) + 40, ky});
    QCOMPARE(review()->document().key_pose(pose_id)->time_s, corrected);
    review()->undoStack()->undo();
    review()->undoStack()->undo();
    QCOMPARE(review()->document().key_pose(pose_id)->time_s, pose_time);
  }

  void bAddsABeatAndShiftBDeletesIt() {
    QAction* add = action_with(window_, Qt::Key_B);
    QAction* del = action_with(window_, Qt::SHIFT | Qt::Key_B);
    QVERIFY(add && del);
    QVERIFY(add->toolTip().contains(QStringLiteral("B")));
    const std::size_t n = review()->document().beats().size();
    // Halfway between two beats: where a tracker that missed one would have it.
    const kp::Beat b = beatInView(6.0);
    const double period = review()->document().beat_period_s;
    QVERIFY(period > 0.5 && period < 0.7);
    const double t = b.time_s + period / 2;
    window_->cursor()->setTime(t);
    QTest::keyClick(window_, Qt::Key_B);
    QCOMPARE(review()->document().beats().size(), n + 1);
    // The status bar counts the beats in use.
    QVERIFY2(window_->statusSummary()->beatText().contains(QString::number(n + 1)),
             qPrintable(window_->statusSummary()->beatText()));
    bool found = false;
    for (const kp::Beat& x : review()->document().beats())
      if (x.time_s == window_->cursor()->time()) found = x.edited && !x.detected_time_s;
    QVERIFY(found);
    QVERIFY(contains(timeline()->beatLines()[1]->edited(), window_->cursor()->time()));
    QTest::keyClick(window_, Qt::Key_B);  // one there already: no second line
    QCOMPARE(review()->document().beats().size(), n + 1);
    QTest::keyClick(window_, Qt::Key_B, Qt::ShiftModifier);
    QCOMPARE(review()->document().beats().size(), n);
    // Shift+B deletes the nearest detected beat too, within a quarter of a beat.
    window_->cursor()->setTime(b.time_s + period / 5);
    const int b_id = b.id;
    QTest::keyClick(window_, Qt::Key_B, Qt::ShiftModifier);
    QCOMPARE(review()->document().beats().size(), n - 1);
    QVERIFY(!review()->document().beat(b_id));
    window_->cursor()->setTime(b.time_s + period / 2);  // far from every beat: nothing
    QTest::keyClick(window_, Qt::Key_B, Qt::ShiftModifier);
    QCOMPARE(review()->document().beats().size(), n - 1);
    review()->undoStack()->undo();
    QCOMPARE(review()->document().beats().size(), n);
  }

  void thresholdLineDragChangesTheParameterLive() {
    ParameterPanel* panel = window_->parameterPanel();
    SpeedLane* left = timeline()->speedLanes()[int(kp::Part::LeftHand)];
    SpeedLane* right = timeline()->speedLanes()[int(kp::Part::RightHand)];
    QCPAxis* axis = left->rect()->axis(QCPAxis::atLeft);
    const double before_ratio = panel->parameters().get("hands.stop_ratio");
    const double stop = left->stopLine()->point1->coords().y();
    const int y = int(std::lround(axis->coordToPixel(stop)));
    const int x = left->rect()->rect().center().x();

    // A click on the line seeks and changes nothing.
    QTest::mouseClick(plot(), Qt::LeftButton, {}, {x, y});
    QVERIFY(std::abs(window_->cursor()->time() - timeline()->timeAt(x)) < 1e-9);
    QCOMPARE(panel->parameters().get("hands.stop_ratio"), before_ratio);

    QSignalSpy dragged(timeline(), &TimelineWidget::thresholdDragged);
    // Up by a fifth of the lane's height, in steps (the ratio stays inside its range).
    const int up = std::max(4, left->rect()->height() / 5);
    QTest::mousePress(plot(), Qt::LeftButton, {}, {x, y});
    for (int dy = 1; dy <= up; ++dy) drag_move(plot(), {x, y - dy});
    QVERIFY(timeline()->thresholdDrag()->dragging());
    QVERIFY(!dragged.isEmpty());
    QCOMPARE(dragged.last().at(0).toString(), QStringLiteral("hands.stop_ratio"));
    const double ratio = dragged.last().at(1).toDouble();
    QVERIFY(ratio > before_ratio);
    // On the parameter's steps, in the panel at once: its value and its spin box.
    QVERIFY(std::abs(ratio * 100 - std::round(ratio * 100)) < 1e-9);
    QCOMPARE(panel->parameters().get("hands.stop_ratio"), ratio);
    QDoubleSpinBox* spin = nullptr;
    for (QDoubleSpinBox* s : panel->findChildren<QDoubleSpinBox*>())
      if (s->accessibleName() ==
          QCoreApplication::translate("kp::ParameterSpec", "Hand stop speed"))
        spin = s;
    QVERIFY(spin);
    QVERIFY(std::abs(spin->value() - ratio) < 1e-9);
    // The line is where the rule will put it: the ratio of the reference speed, or the floor;
    // then, unless held at the floor, within half a step of the pointer. It says its value.
    const auto snapshot = window_->snapshot();
    const kp::Parameters used = kp::Parameters::from_json(snapshot->result->parameters);
    const double reference =
        kp::speed_scale(*snapshot->speeds, used.get("motion.reference_percentile"))
            .reference[int(kp::Part::LeftHand)];
    const double line = timeline()->thresholdDrag()->lineSpeed();
    QVERIFY(std::abs(line - std::max(ratio * reference, used.get("hands.stop_floor"))) < 1e-9);
    if (ratio * reference > used.get("hands.stop_floor")) {
      const double half_step_px = 0.005 * reference / axis->range().size() * left->rect()->height();
      QVERIFY2(
          std::abs(axis->coordToPixel(line) - (y - up)) <= half_step_px + 1,
          qPrintable(
              QString("line at %1 px, pointer at %2").arg(axis->coordToPixel(line)).arg(y - up)));
    }
    QVERIFY(timeline()->thresholdDrag()->labelText().contains(QStringLiteral("m/s")));
    picture(window_, "threshold-drag");
    // Both hands follow the one parameter: the right hand's line moved too.
    const double right_reference =
        kp::speed_scale(*snapshot->speeds, used.get("motion.reference_percentile"))
            .reference[int(kp::Part::RightHand)];
    QVERIFY(std::abs(right->stopLine()->point1->coords().y() -
                     std::max(ratio * right_reference, used.get("hands.stop_floor"))) < 1e-9);
    QTest::mouseRelease(plot(), Qt::LeftButton, {}, {x, y - up});
    QVERIFY(!timeline()->thresholdDrag()->dragging());

    // The panel's throttled path re-runs the analysis with the new value; its lines are where the
    // drag left them.
    QTRY_VERIFY_WITH_TIMEOUT(
        window_->snapshot()->result->parameters["values"]["hands.stop_ratio"].get<double>() ==
            ratio,
        60000);
    const auto result = window_->snapshot()->result;
    QVERIFY(std::abs(result->thresholds[int(kp::Part::LeftHand)].stop_speed - line) < 1e-9);
    QVERIFY(std::abs(left->stopLine()->point1->coords().y() - line) < 1e-9);
    QVERIFY(std::abs(right->stopLine()->point1->coords().y() -
                     result->thresholds[int(kp::Part::RightHand)].stop_speed) < 1e-9);

    // Esc during a drag (down, so the stop line even when the peak line lies on it) puts the
    // value from before the drag back, in the panel too.
    const int y2 = int(std::lround(axis->coordToPixel(left->stopLine()->point1->coords().y())));
    QTest::mousePress(plot(), Qt::LeftButton, {}, {x, y2});
    drag_move(plot(), {x, y2 + 4});
    drag_move(plot(), {x, y2 + 8});
    QVERIFY(panel->parameters().get("hands.stop_ratio") < ratio);
    QTest::keyClick(plot(), Qt::Key_Escape);
    QCOMPARE(panel->parameters().get("hands.stop_ratio"), ratio);
    QVERIFY(std::abs(spin->value() - ratio) < 1e-9);
    QTest::mouseRelease(plot(), Qt::LeftButton, {}, {x, y2 + 8});
    QVERIFY(std::abs(left->stopLine()->point1->coords().y() - line) < 1e-9);

    // A peak line held at the stop speed lies on the stop line: a drag up takes the peak line, a
    // drag down the stop line.
    for (const auto& [dy, key] :
         {std::pair{-6, "hands.peak_ratio"}, std::pair{6, "hands.stop_ratio"}}) {
      const double at = left->stopLine()->point1->coords().y();
      left->peakLine()->point1->setCoords(0, at);
      left->peakLine()->point2->setCoords(1, at);
      left->peakLine()->setVisible(true);
      const int ly = int(std::lround(axis->coordToPixel(at)));
      dragged.clear();
      QTest::mousePress(plot(), Qt::LeftButton, {}, {x, ly});
      drag_move(plot(), {x, ly + dy / 2});
      drag_move(plot(), {x, ly + dy});
      QVERIFY(!dragged.isEmpty());
      QCOMPARE(dragged.last().at(0).toString(), QString::fromLatin1(key));
      QTest::keyClick(plot(), Qt::Key_Escape);
      QTest::mouseRelease(plot(), Qt::LeftButton, {}, {x, ly + dy});
    }
    QCOMPARE(panel->parameters().get("hands.stop_ratio"), ratio);
  }

  // Last: it changes the interface font. At 150 % text every lane is at least a few lines high
  // (the lanes scroll rather than shrink), no label is longer than its lane, and no two tick
  // labels of a lane, nor a lane's top tick and the lane above, come closer than a line.
  void laneTextFitsAtALargeTextSize() {
    const QFont normal = QApplication::font();
    const int normal_height = plot()->minimumHeight();
    QFont large = normal;
    large.setPointSizeF(normal.pointSizeF() * 1.5);
    QApplication::setFont(large);
    QApplication::processEvents();
    timeline()->replotNow();
    timeline()->replotNow();  // the first one thins the ticks for the new sizes
    const int line = QFontMetrics(large).height();
    QVERIFY(line > QFontMetrics(normal).height());
    QVERIFY2(plot()->minimumHeight() > normal_height * 1.3,
             qPrintable(QString("%1 -> %2").arg(normal_height).arg(plot()->minimumHeight())));
    for (SpeedLane* lane : timeline()->speedLanes()) {
      QCPAxis* axis = lane->rect()->axis(QCPAxis::atLeft);
      QCOMPARE(axis->labelFont().pointSizeF(), large.pointSizeF());
      QVERIFY(lane->rect()->height() >= 2 * line);
      QVERIFY2(QFontMetrics(axis->labelFont()).horizontalAdvance(axis->label()) <=
                   lane->rect()->outerRect().height(),
               qPrintable(axis->label()));
      const QVector<double> ticks = axis->tickVector();
      std::vector<double> shown;
      for (double t : ticks)
        if (axis->range().contains(t)) shown.push_back(axis->coordToPixel(t));
      QVERIFY(!shown.empty());
      for (std::size_t i = 1; i < shown.size(); ++i)
        QVERIFY2(std::abs(shown[i] - shown[i - 1]) >= line, qPrintable(axis->label()));
      const double top = *std::min_element(shown.begin(), shown.end());
      QVERIFY2(top - lane->rect()->top() >= 0.5 * line - 1, qPrintable(axis->label()));
    }
    // A shortened label shows whole as the tooltip over it.
    QCPAxisRect* spectrogram = timeline()->beatLaneRects()[0];
    QCPAxis* label_axis = spectrogram->axis(QCPAxis::atLeft);
    QVERIFY2(label_axis->label() != QStringLiteral("Spectrogram"), qPrintable(label_axis->label()));
    QCOMPARE(LaneTextFit::fullLabel(label_axis), QStringLiteral("Spectrogram"));
    hover(plot(), {spectrogram->outerRect().left() + 4, spectrogram->rect().center().y()});
    QTRY_COMPARE(QToolTip::text(), QStringLiteral("Spectrogram"));
    hover(plot(), {spectrogram->rect().center().x(), spectrogram->rect().center().y()});
    QApplication::setFont(normal);
    QApplication::processEvents();
    QCOMPARE(plot()->minimumHeight(), normal_height);
  }
};

QTEST_MAIN(TimelineEditingTest)
#include "test_timeline_editing.moc"
