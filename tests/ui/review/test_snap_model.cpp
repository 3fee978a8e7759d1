// Snapping: beats, subdivisions, other key poses and frames within a tolerance; Shift frees.
#include <QTest>

#include "review/snap_model.h"

using namespace kp;
using namespace kp::ui;

namespace {

AnnotationDocument document() {
  AnnotationDocument d;
  d.frame_rate = 120;
  for (double t : {1.0, 1.6, 2.2, 2.8}) d.insert_beat({0, t, false, t});  // ids 1..4
  KeyPose k;
  k.time_s = 2.05;
  d.insert_key_pose(k);  // id 1
  k.time_s = 2.5;
  k.status = KeyPoseStatus::Rejected;
  d.insert_key_pose(k);  // id 2: rejected ones are no snap target
  return d;
}

}  // namespace

class TestSnapModel : public QObject {
  Q_OBJECT
private slots:
  void snapsToTheNearestTargetInReach();
  void subdivisionsOfEachBeatInterval();
  void framesWhenNothingMusicalIsNear();
  void shiftAndExclusions();
};

void TestSnapModel::snapsToTheNearestTargetInReach() {
  const AnnotationDocument d = document();
  SnapModel snap(&d);
  SnapTarget t = snap.snap(1.63, 0.05, false);
  QCOMPARE(t.kind, SnapKind::Beat);
  QCOMPARE(t.time_s, 1.6);
  QCOMPARE(t.id, 2);
  t = snap.snap(2.07, 0.05, false);
  QCOMPARE(t.kind, SnapKind::KeyPose);
  QCOMPARE(t.time_s, 2.05);
  QCOMPARE(t.id, 1);
  // Equidistant between a key pose (2.05) and a beat (2.2)? The nearer wins: 2.14 -> beat.
  t = snap.snap(2.14, 0.1, false);
  QCOMPARE(t.kind, SnapKind::Beat);
  QCOMPARE(t.time_s, 2.2);
  // A tie goes to the beat.
  AnnotationDocument tie = d;
  KeyPose k;
  k.time_s = 3.0;
  tie.insert_key_pose(k);
  tie.insert_beat({0, 3.5, false, 3.5});
  SnapModel tie_snap(&tie);
  tie_snap.setOptions({true, 0, true, false});
  QCOMPARE(tie_snap.snap(3.25, 0.3, false).kind, SnapKind::Beat);  // both exactly 0.25 away
  // The rejected key pose at 2.5 is not a target; nor is anything out of reach.
  snap.setOptions({true, 0, true, false});
  QCOMPARE(snap.snap(2.5, 0.05, false).kind, SnapKind::None);
  QCOMPARE(snap.snap(2.5, 0.05, false).time_s, 2.5);
}

void TestSnapModel::subdivisionsOfEachBeatInterval() {
  const AnnotationDocument d = document();
  SnapModel snap(&d);
  snap.setOptions({true, 2, false, false});
  SnapTarget t = snap.snap(1.31, 0.05, false);
  QCOMPARE(t.kind, SnapKind::Subdivision);
  QVERIFY(std::abs(t.time_s - 1.3) < 1e-12);
  QCOMPARE(t.subdivision, 1);
  snap.setOptions({true, 3, false, false});
  t = snap.snap(2.0, 0.05, false);  // 1.6 + 0.6 * 2/3 = 2.0
  QCOMPARE(t.kind, SnapKind::Subdivision);
  QVERIFY(std::abs(t.time_s - 2.0) < 1e-12);
  QCOMPARE(t.subdivision, 2);
  snap.setOptions({true, 4, false, false});
  t = snap.snap(2.66, 0.05, false);  // 2.2 + 0.6 * 3/4 = 2.65
  QVERIFY(std::abs(t.time_s - 2.65) < 1e-12);
  QCOMPARE(t.subdivision, 3);
  // No subdivision after the last beat.
  QCOMPARE(snap.snap(2.95, 0.05, false).kind, SnapKind::None);
}

void TestSnapModel::framesWhenNothingMusicalIsNear() {
  const AnnotationDocument d = document();
  SnapModel snap(&d);
  const SnapTarget t = snap.snap(3.5031, 0.01, false);
  QCOMPARE(t.kind, SnapKind::Frame);
  QVERIFY(std::abs(t.time_s - 420.0 / 120.0) < 1e-12);
  AnnotationDocument no_rate = d;
  no_rate.frame_rate = 0;
  SnapModel without(&no_rate);
  QCOMPARE(without.snap(3.5031, 0.01, false).kind, SnapKind::None);
}

void TestSnapModel::shiftAndExclusions() {
  const AnnotationDocument d = document();
  SnapModel snap(&d);
  const SnapTarget free = snap.snap(1.61, 0.05, true);
  QCOMPARE(free.kind, SnapKind::None);
  QCOMPARE(free.time_s, 1.61);
  // The dragged key pose does not snap to itself, nor a dragged beat.
  QCOMPARE(snap.snap(2.06, 0.02, false, 1).kind, SnapKind::Frame);
  QCOMPARE(snap.snap(1.61, 0.02, false, 0, 2).kind, SnapKind::Frame);
  SnapModel empty;
  QCOMPARE(empty.snap(1.0, 0.1, false).kind, SnapKind::None);
}

QTEST_GUILESS_MAIN(TestSnapModel)
#include "test_snap_model.moc"
