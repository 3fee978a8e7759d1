// The review model: every edit is one undo step; the tests walk the undo history back and forth
// and compare the whole document with the state recorded after each step.
#include <QSignalSpy>
#include <QTest>

#include "analysis/analysis_result.h"
#include "annotation/detection_merge.h"
#include "review/key_pose_model.h"

using namespace kp;
using namespace kp::ui;

namespace {

AnalysisResult detection(const std::vector<double>& times) {
  AnalysisResult r;
  r.beats.period_s = 0.5;
  for (int i = 0; i < 12; ++i) r.beats.times_s.push_back(0.5 * i);
  for (double t : times) r.keyposes.push_back({t, int(t * 100), {"left_hand", "com"}, t});
  return r;
}

// The model's rows must always agree with the document's order.
void checkRowsMatchDocument(const KeyPoseModel& model) {
  QCOMPARE(model.rowCount(), int(model.document().key_poses().size()));
  for (int row = 0; row < model.rowCount(); ++row) {
    const KeyPose& k = model.document().key_poses()[row];
    QCOMPARE(model.data(model.index(row), KeyPoseModel::IdRole).toInt(), k.id);
    QCOMPARE(model.data(model.index(row), KeyPoseModel::TimeRole).toDouble(), k.time_s);
    if (row > 0) QVERIFY(model.document().key_poses()[row - 1].time_s <= k.time_s);
  }
}

}  // namespace

class TestKeyPoseModel : public QObject {
  Q_OBJECT
private slots:
  void everyEditIsOneUndoStepAndTheHistoryWalksBothWays();
  void oneDragIsOneUndoStep();
  void cancelledDragLeavesNoTrace();
  void acceptAndRejectMoveOnToTheNextToReview();
  void beatEditsAreUndoableAndDeletedDetectedBeatsStayDeleted();
  void rerunningDetectionIsNoUndoStepAndKeepsDecisions();
  void rolesAndSignals();
};

void TestKeyPoseModel::everyEditIsOneUndoStepAndTheHistoryWalksBothWays() {
  KeyPoseModel model;
  model.resetDocument(document_from_analysis(detection({1.0, 2.0, 3.0, 4.0}), "2026"));
  QCOMPARE(model.undoStack()->count(), 0);
  std::vector<AnnotationDocument> states{model.document()};
  auto step = [&](bool done) {
    QVERIFY(done);
    states.push_back(model.document());
    QCOMPARE(model.undoStack()->count(), int(states.size()) - 1);
    checkRowsMatchDocument(model);
  };
  const int a = model.idAtRow(0), b = model.idAtRow(1), c = model.idAtRow(2), d = model.idAtRow(3);
  step(model.acceptKeyPose(a));
  step(model.rejectKeyPose(b));
  step(model.moveKeyPose(c, 4.5));  // overtakes d: the rows reorder
  QCOMPARE(model.idAtRow(3), c);
  QCOMPARE(model.document().key_pose(c)->status, KeyPoseStatus::Moved);
  const int added = model.addKeyPose(2.5);
  step(added > 0);
  QCOMPARE(model.document().key_pose(added)->status, KeyPoseStatus::Added);
  step(model.setKeyPoseNote(a, QString::fromUtf8("腕を高く")));
  step(model.deleteKeyPose(d));
  step(model.addNote(3.3, "chorus") > 0);
  step(model.moveBeat(model.document().beats()[2].id, 1.05));
  step(model.addBeat(6.25) > 0);
  QCOMPARE(model.reviewedCount(), 4);  // a accepted, b rejected, c moved, added
  QCOMPARE(model.keyPoseCount(), 4);

  // Back to the start, checking every state on the way, then forward again.
  for (int i = int(states.size()) - 2; i >= 0; --i) {
    model.undoStack()->undo();
    QVERIFY2(model.document() == states[i], qPrintable(QString("after undo to %1").arg(i)));
    checkRowsMatchDocument(model);
  }
  for (std::size_t i = 1; i < states.size(); ++i) {
    model.undoStack()->redo();
    QVERIFY2(model.document() == states[i], qPrintable(QString("after redo to %1").arg(i)));
    checkRowsMatchDocument(model);
  }
  // The re-added key pose kept its id through undo and redo.
  QVERIFY(model.document().key_pose(added));
  // An edit that changes nothing pushes nothing; an unknown id does nothing.
  const int count = model.undoStack()->count();
  QVERIFY(model.acceptKeyPose(a));
  QVERIFY(!model.acceptKeyPose(999));
  QVERIFY(!model.moveKeyPose(999, 1.0));
  QVERIFY(!model.moveKeyPose(a, std::nan("")));
  QCOMPARE(model.undoStack()->count(), count);
}

void TestKeyPoseModel::oneDragIsOneUndoStep() {
  KeyPoseModel model;
  model.resetDocument(document_from_analysis(detection({1.0, 2.0, 3.0}), "2026"));
  const AnnotationDocument before = model.document();
  const int id = model.idAtRow(0);
  QVERIFY(model.beginKeyPoseDrag(id));
  QVERIFY(model.dragging());
  for (double t = 1.0; t <= 3.5; t += 0.05) {
    model.dragKeyPose(t);
    QCOMPARE(model.document().key_pose(id)->time_s, t);  // the document follows live
    checkRowsMatchDocument(model);
  }
  QCOMPARE(model.undoStack()->count(), 0);  // nothing pushed during the drag
  model.endKeyPoseDrag();
  QVERIFY(!model.dragging());
  QCOMPARE(model.undoStack()->count(), 1);
  const AnnotationDocument after = model.document();
  QCOMPARE(after.key_pose(id)->status, KeyPoseStatus::Moved);
  QCOMPARE(model.idAtRow(2), id);
  model.undoStack()->undo();
  QVERIFY(model.document() == before);
  checkRowsMatchDocument(model);
  model.undoStack()->redo();
  QVERIFY(model.document() == after);
  // A drag that ends where it started pushes nothing.
  QVERIFY(model.beginKeyPoseDrag(id));
  model.dragKeyPose(0.2);
  model.dragKeyPose(after.key_pose(id)->time_s);
  model.endKeyPoseDrag();
  QCOMPARE(model.undoStack()->count(), 1);
}

void TestKeyPoseModel::cancelledDragLeavesNoTrace() {
  KeyPoseModel model;
  model.resetDocument(document_from_analysis(detection({1.0, 2.0}), "2026"));
  const AnnotationDocument before = model.document();
  const int beat = model.document().beats()[3].id;
  QVERIFY(model.beginBeatDrag(beat));
  model.dragBeat(1.7);
  QCOMPARE(model.document().beat(beat)->time_s, 1.7);
  model.cancelDrag();
  QVERIFY(model.document() == before);
  QCOMPARE(model.undoStack()->count(), 0);
  QVERIFY(model.beginKeyPoseDrag(model.idAtRow(0)));
  model.dragKeyPose(5.0);
  model.cancelDrag();
  QVERIFY(model.document() == before);
}

void TestKeyPoseModel::acceptAndRejectMoveOnToTheNextToReview() {
  KeyPoseModel model;
  model.resetDocument(document_from_analysis(detection({1.0, 2.0, 3.0}), "2026"));
  const int a = model.idAtRow(0), b = model.idAtRow(1), c = model.idAtRow(2);
  QSignalSpy counts(&model, &KeyPoseModel::reviewedCountChanged);
  QCOMPARE(model.nextToReview(-1), a);
  QCOMPARE(model.acceptAndNext(a), b);
  QCOMPARE(model.rejectAndNext(b), c);
  QCOMPARE(model.acceptAndNext(c), -1);  // all reviewed
  QCOMPARE(model.reviewedCount(), 3);
  QVERIFY(!counts.isEmpty());
  QCOMPARE(counts.last().at(0).toInt(), 3);
  QCOMPARE(counts.last().at(1).toInt(), 3);
  model.undoStack()->undo();
  QCOMPARE(model.reviewedCount(), 2);
  QCOMPARE(model.nextToReview(0.0), c);
  // Rejected then accepted: accepted. Accepting a moved one keeps it "moved".
  QVERIFY(model.acceptKeyPose(b));
  QCOMPARE(model.document().key_pose(b)->status, KeyPoseStatus::Accepted);
  QVERIFY(model.moveKeyPose(c, 3.1));
  QVERIFY(model.acceptKeyPose(c));
  QCOMPARE(model.document().key_pose(c)->status, KeyPoseStatus::Moved);
}

void TestKeyPoseModel::beatEditsAreUndoableAndDeletedDetectedBeatsStayDeleted() {
  KeyPoseModel model;
  model.resetDocument(document_from_analysis(detection({}), "2026"));
  const int beats = int(model.document().beats().size());
  const Beat third = model.document().beats()[2];
  QVERIFY(model.deleteBeat(third.id));
  QCOMPARE(int(model.document().beats().size()), beats - 1);
  QCOMPARE(model.document().deleted_detected_beats(), std::vector<double>{third.time_s});
  // A re-run does not bring it back, and is no undo step.
  const int steps = model.undoStack()->count();
  model.applyDetection(detection({}));
  QCOMPARE(int(model.document().beats().size()), beats - 1);
  QCOMPARE(model.undoStack()->count(), steps);
  model.undoStack()->undo();
  QCOMPARE(int(model.document().beats().size()), beats);
  QVERIFY(model.document().deleted_detected_beats().empty());
  QVERIFY(*model.document().beat(third.id) == third);
  const int added = model.addBeat(0.75);
  QVERIFY(model.document().beat(added)->edited);
  QVERIFY(!model.document().beat(added)->detected_time_s);
}

void TestKeyPoseModel::rerunningDetectionIsNoUndoStepAndKeepsDecisions() {
  KeyPoseModel model;
  model.resetDocument(document_from_analysis(detection({1.0, 2.0, 3.0, 4.0}), "2026"));
  const int a = model.idAtRow(0), deleted = model.idAtRow(2), kept_detected = model.idAtRow(3);
  model.acceptKeyPose(a);
  model.deleteKeyPose(deleted);
  QCOMPARE(model.undoStack()->count(), 2);
  const MergeReport report = model.applyDetection(detection({1.02, 2.5, 3.01, 4.0}));
  QCOMPARE(report.kept, 1);
  QCOMPARE(report.duplicates, 1);
  QCOMPARE(report.suppressed, 1);
  QCOMPARE(report.added, 2);
  QCOMPARE(model.undoStack()->count(), 2);  // derived: no step
  QVERIFY(model.undoStack()->isClean() == false);
  QCOMPARE(model.keyPoseCount(), 3);
  QCOMPARE(model.document().key_pose(a)->status, KeyPoseStatus::Accepted);
  QVERIFY(!model.document().key_pose(deleted));
  QVERIFY(model.document().key_pose(kept_detected));  // found again: same id
  checkRowsMatchDocument(model);
  // Undoing the deletion after the re-run brings that key pose back, once.
  model.undoStack()->undo();
  QVERIFY(model.document().key_pose(deleted));
  QVERIFY(model.document().deleted_key_poses().empty());
  checkRowsMatchDocument(model);
  model.undoStack()->redo();
  QVERIFY(!model.document().key_pose(deleted));
  QCOMPARE(model.document().deleted_key_poses().size(), std::size_t(1));
  // Starting over is the master's choice: one undo step.
  model.startOver(detection({1.02, 2.5}));
  QCOMPARE(model.reviewedCount(), 0);
  QCOMPARE(model.undoStack()->count(), 3);
  model.undoStack()->undo();
  QCOMPARE(model.document().key_pose(a)->status, KeyPoseStatus::Accepted);
}

void TestKeyPoseModel::rolesAndSignals() {
  KeyPoseModel model;
  AnnotationDocument d = document_from_analysis(detection({1.0}), "2026");
  d.frame_rate = 100;
  model.resetDocument(d);
  const QModelIndex i = model.index(0);
  QCOMPARE(model.data(i, KeyPoseModel::StatusKeyRole).toString(), QString("detected"));
  QCOMPARE(model.data(i, KeyPoseModel::FrameRole).toInt(), 100);
  QCOMPARE(model.data(i, KeyPoseModel::PartsRole).toStringList(),
           QStringList({"left_hand", "com"}));
  QCOMPARE(model.data(i, KeyPoseModel::DetectedTimeRole).toDouble(), 1.0);
  QSignalSpy changed(&model, &KeyPoseModel::keyPoseChanged);
  QSignalSpy data(&model, &QAbstractItemModel::dataChanged);
  QSignalSpy reference(&model, &KeyPoseModel::referenceChanged);
  model.rejectKeyPose(model.idAtRow(0));
  QCOMPARE(changed.count(), 1);
  QCOMPARE(data.count(), 1);
  QCOMPARE(model.data(i, KeyPoseModel::StatusRole).toInt(), int(KeyPoseStatus::Rejected));
  const int added = model.addKeyPose(0.5);
  QVERIFY(!model.data(model.index(model.rowOfId(added)), KeyPoseModel::DetectedTimeRole).isValid());
  model.setReference(ReferenceAnnotation{"r.csv", "csv", {1.0}, {""}});
  QCOMPARE(reference.count(), 1);
  model.undoStack()->undo();
  QCOMPARE(reference.count(), 2);
  QVERIFY(!model.document().reference);
}

QTEST_GUILESS_MAIN(TestKeyPoseModel)
#include "test_key_pose_model.moc"
