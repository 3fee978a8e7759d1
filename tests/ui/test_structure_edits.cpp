// The master's corrections of the dance's structure, walked as a master does them in the
// Primitives dock on a generated performance of repeated phrases: merge two classes (the dock's
// Merge menu), name the merged class, move one occurrence into a class of its own (the Move
// menu), split two occurrences off; each one undo step. Then save, close, reopen, change a
// threshold so the classes are found again, delete a key pose, and check at every step that
// every decision is still there and reaches the exports.
#include <algorithm>
#include <set>

#include <QAction>
#include <QMenu>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>

#include "annotation/annotation_export.h"
#include "main_window.h"
#include "review/key_pose_model.h"
#include "review_session.h"
#include "structure/primitives_panel.h"
#include "structure/structure_resolver.h"
#include "synth/structure_set.h"
#include "timeline/structure_lane.h"
#include "timeline/timeline_widget.h"
#include "workspace/session_recovery.h"

using namespace kp::ui;

namespace {

constexpr int kAnalysisTimeoutMs = 180000;

// A class as the master knows it: the start times (ms) of its occurrences.
std::set<long> starts_of(const kp::DanceStructure& s, int class_index) {
  std::set<long> out;
  for (int i : s.classes[std::size_t(class_index)].occurrences)
    out.insert(std::lround(s.occurrences[std::size_t(i)].start_s * 1000.0));
  return out;
}

// The class holding the occurrence that starts at `start_ms` (within 2 ms), or -1.
int class_at(const kp::DanceStructure& s, long start_ms) {
  for (const kp::PrimitiveOccurrence& o : s.occurrences)
    if (std::abs(std::lround(o.start_s * 1000.0) - start_ms) <= 2) return o.class_index;
  return -1;
}

int class_named(const kp::DanceStructure& s, const std::string& name) {
  for (std::size_t c = 0; c < s.classes.size(); ++c)
    if (s.classes[c].name == name) return int(c);
  return -1;
}

// Picks the menu entry whose text begins with `title` ("B", "A 手拍子", "A new class").
bool trigger_entry(QMenu* menu, const QString& title) {
  emit menu->aboutToShow();
  for (QAction* a : menu->actions())
    if (a->text() == title) {
      a->trigger();
      return true;
    }
  return false;
}

}  // namespace

class StructureEditsTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  kp::synth::WrittenFiles files_;

  std::unique_ptr<MainWindow> window() {
    auto w = std::make_unique<MainWindow>();
    w->setProperty("noDialogs", true);
    w->recovery()->autosave()->setRecoveryDirectory(dir_.filePath(QStringLiteral("rec")));
    w->resize(1500, 950);
    w->show();
    return w;
  }
  static const kp::DanceStructure& shown(MainWindow& w) {
    w.structure()->resolveNow();
    return *w.structure()->structure();
  }

private slots:
  void initTestCase() {
    const kp::synth::SynthSettings s =
        kp::synth::phrase_set(1, 507, kp::synth::PhraseSetKind::Steady, 30.0).front();
    files_ = kp::synth::write_performance(kp::synth::synthesize_performance(s),
                                          dir_.path().toStdString(), kp::synth::MotionFormat::C3d);
  }

  void classEditsSurviveUndoSaveReopenReRunAndDeletion() {
    const QString session = dir_.filePath(QStringLiteral("structure.json"));
    std::set<long> merged, moved_alone;
    long moved_start = 0;
    {
      auto w = window();
      QSignalSpy finished(w.get(), &MainWindow::analysisFinished);
      w->openFromCommandLine({}, QString::fromStdString(files_.music),
                             QString::fromStdString(files_.c3d));
      QVERIFY(finished.wait(kAnalysisTimeoutMs));
      const kp::DanceStructure before = shown(*w);
      QVERIFY(before.classes.size() >= 4);
      // With no decision the dock shows the detection's classes for the master's key poses.
      QCOMPARE(before.text, w->snapshot()->result->structure.text);
      PrimitivesPanel* panel = w->primitivesPanel();
      QTreeWidget* tree = panel->tree();
      const int base = w->session()->undoStack()->count();  // the files opened
      QCOMPARE(tree->topLevelItemCount(), int(before.classes.size()));

      // 1. Merge class B into class A from the dock's menu: one undo step.
      tree->setCurrentItem(tree->topLevelItem(1));
      QVERIFY(trigger_entry(panel->mergeMenu(), QStringLiteral("A")));
      merged = starts_of(before, 0);
      for (long t : starts_of(before, 1)) merged.insert(t);
      const kp::DanceStructure after_merge = shown(*w);
      QCOMPARE(after_merge.classes.size(), before.classes.size() - 1);
      QCOMPARE(starts_of(after_merge, 0), merged);
      QCOMPARE(w->session()->undoStack()->count(), base + 1);
      QVERIFY(w->session()->isDirty());

      // 2. Name it (the dock's Name… asks in a dialog; the resolver does what it would).
      w->structure()->nameClass(0, QStringLiteral("手拍子"));
      shown(*w);  // what the event loop does next
      QCOMPARE(tree->topLevelItem(0)->text(0), QStringLiteral("A 手拍子"));
      QCOMPARE(w->session()->undoStack()->count(), base + 2);

      // 3. Move the second occurrence of the merged class into a class of its own.
      const kp::DanceStructure named = shown(*w);
      QTreeWidgetItem* second = tree->topLevelItem(0)->child(1);
      tree->setCurrentItem(second);
      moved_start = std::lround(
          named.occurrences[std::size_t(named.classes[0].occurrences[1])].start_s * 1000.0);
      QVERIFY(trigger_entry(panel->moveMenu(), QStringLiteral("A new class")));
      merged.erase(moved_start);
      const kp::DanceStructure after_move = shown(*w);
      QCOMPARE(starts_of(after_move, 0), merged);
      QCOMPARE(
          after_move.classes[std::size_t(class_at(after_move, moved_start))].occurrences.size(),
          std::size_t(1));
      QCOMPARE(w->session()->undoStack()->count(), base + 3);

      // 4. Undo the move, and redo it: the structure follows.
      w->session()->undoStack()->undo();
      QCOMPARE(class_at(shown(*w), moved_start), 0);
      w->session()->undoStack()->redo();
      QVERIFY(class_at(shown(*w), moved_start) != 0);

      // 5. Split all but one occurrence of the most repeated other class off, selected together.
      const kp::DanceStructure s5 = shown(*w);
      int repeated = -1;
      for (std::size_t c = 1; c < s5.classes.size(); ++c)
        if (s5.classes[c].occurrences.size() >= 2 &&
            (repeated < 0 || s5.classes[c].occurrences.size() >
                                 s5.classes[std::size_t(repeated)].occurrences.size()))
          repeated = int(c);
      QVERIFY(repeated > 0);
      {
        QTreeWidgetItem* row = tree->topLevelItem(repeated);
        tree->clearSelection();
        const int chosen = row->childCount() - 1;
        for (int i = 0; i < chosen; ++i) row->child(i)->setSelected(true);
        tree->setCurrentItem(row->child(chosen - 1), 0, QItemSelectionModel::Select);
        QVERIFY(panel->splitAction()->isEnabled());
        panel->splitAction()->trigger();
        const kp::DanceStructure s6 = shown(*w);
        QCOMPARE(s6.classes.size(), s5.classes.size() + 1);
        QCOMPARE(w->session()->undoStack()->count(), base + 4);
      }
      moved_alone = {moved_start};

      // The Structure lane draws what the dock lists.
      QCOMPARE(w->timeline()->structureLane()->barCount(), int(shown(*w).occurrences.size()));
      w->session()->save(session);
      QVERIFY(!w->session()->isDirty());
    }
    {
      // 6. Reopened: the same classes, the name, the lone occurrence; nothing to undo, clean.
      auto w = window();
      QSignalSpy finished(w.get(), &MainWindow::analysisFinished);
      w->openFromCommandLine(session, {}, {});
      QVERIFY(finished.wait(kAnalysisTimeoutMs));
      const kp::DanceStructure s = shown(*w);
      const int named = class_named(s, "手拍子");
      QVERIFY(named >= 0);
      QCOMPARE(starts_of(s, named), merged);
      QCOMPARE(s.classes[std::size_t(class_at(s, moved_start))].occurrences.size(), std::size_t(1));
      QCOMPARE(w->session()->undoStack()->count(), 0);
      QVERIFY(!w->session()->isDirty());

      // 7. A threshold that changes how classes are found: the master's classes stay theirs.
      kp::Parameters p = w->session()->parameters();
      p.set("structure.class_distance", p.get("structure.class_distance") * 0.5);
      w->session()->setParameters(p, w->session()->preset());
      QVERIFY(finished.wait(kAnalysisTimeoutMs));
      const kp::DanceStructure rerun = shown(*w);
      QCOMPARE(starts_of(rerun, class_named(rerun, "手拍子")), merged);

      // 8. Delete the key pose between an occurrence of the named class and a shorter
      //    neighbour: the joined primitive keeps the class of the longer one, the named class.
      const int named_rerun = class_named(rerun, "手拍子");
      const auto length = [&](std::size_t i) {
        return rerun.occurrences[i].end_s - rerun.occurrences[i].start_s;
      };
      double boundary = -1.0, joined_start = 0.0;
      for (int i : rerun.classes[std::size_t(named_rerun)].occurrences) {
        const std::size_t k = std::size_t(i);
        if (k + 1 < rerun.occurrences.size() && length(k) > length(k + 1)) {
          boundary = rerun.occurrences[k].end_s, joined_start = rerun.occurrences[k].start_s;
          break;
        }
        if (k > 0 && length(k) > length(k - 1)) {
          boundary = rerun.occurrences[k].start_s, joined_start = rerun.occurrences[k - 1].start_s;
          break;
        }
      }
      QVERIFY(boundary > 0);
      int id = -1;
      for (const kp::KeyPose& k : w->review()->document().key_poses())
        if (k.active() && std::abs(k.time_s - boundary) < 1e-6) id = k.id;
      QVERIFY(id > 0);
      QVERIFY(w->review()->deleteKeyPose(id));
      const kp::DanceStructure joined = shown(*w);
      QCOMPARE(joined.occurrences.size(), rerun.occurrences.size() - 1);
      const int c = class_at(joined, std::lround(joined_start * 1000.0));
      QVERIFY(c >= 0);
      QCOMPARE(joined.classes[std::size_t(c)].name, std::string("手拍子"));

      // 9. The exports carry the structure as shown, the name with it.
      const kp::AnnotationDocument& d = w->review()->document();
      QCOMPARE(d.structure.size(), joined.occurrences.size());
      const std::string json = kp::key_poses_json(d, {});
      QVERIFY(json.find("\"name\": \"手拍子\"") != std::string::npos);
      QVERIFY(kp::key_poses_csv(d).find(",手拍子") != std::string::npos);
      QVERIFY(kp::elan_eaf(d, {}).find("TIER_ID=\"structure\"") != std::string::npos);
    }
  }
};

QTEST_MAIN(StructureEditsTest)
#include "test_structure_edits.moc"
