// The body mapping dialog, walked as a user does on the Phoenix dance (40 markers named
// Channel101...): it opens with the geometry's suggestion, the 3D view rings the chosen
// landmark's markers, unticking a landmark's markers says what is then missing (and OK stays off
// while nothing could be analysed), the mapping saves to a JSON file and loads back, is
// remembered for the marker set, and an analysis run with it measures every speed curve.
// Data: c3d.org sample 13 (see its SOURCE.md).
#include <QDir>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "motion/body_mapping.h"
#include "motion/motion_file.h"
#include "motion/rule_inputs.h"
#include "runner/analysis_runner.h"
#include "skeleton/skeleton_view.h"
#include "workspace/body_mapping_dialog.h"
#include "workspace/remembered_mappings.h"

using namespace kp::ui;

namespace {
const char* const kDance = KP_SHARED_DATA_DIR "/c3d/c3d_org_sample13_phoenix_dance/Dance1.c3d";

void tick_only(QListWidget* markers, const QStringList& labels) {
  for (int i = 0; i < markers->count(); ++i)
    markers->item(i)->setCheckState(labels.contains(markers->item(i)->text()) ? Qt::Checked
                                                                              : Qt::Unchecked);
}
}  // namespace

class BodyMappingDialogTest : public QObject {
  Q_OBJECT

private slots:
  void initTestCase() {
    // The real files of ../shared/data: a clone standing on its own skips these (ctest counts it).
    if (!QDir(QStringLiteral(KP_SHARED_DATA_DIR)).exists())
      QSKIP("needs the real files of " KP_SHARED_DATA_DIR ", which is not there");
  }
  void chooseSaveLoadRememberAndAnalyse() {
    QTemporaryDir dir;
    auto clip = std::make_shared<const kp::MotionClip>(kp::load_motion(kDance));
    BodyMappingDialog dialog(clip, std::nullopt);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    // Pre-filled from the geometry: every landmark has markers.
    QVERIFY2(dialog.mapping().missing_required().empty(), qPrintable(dialog.validationText()));
    QVERIFY(dialog.canAccept());
    QCOMPARE(dialog.markerList()->count(), 40);

    // The head: the user picks two markers; the view rings exactly those.
    dialog.landmarkList()->setCurrentRow(int(kp::Landmark::Head));
    tick_only(dialog.markerList(), {"Channel101", "Channel102"});
    QCOMPARE(dialog.mapping().labels[std::size_t(kp::Landmark::Head)],
             (std::vector<std::string>{"Channel101", "Channel102"}));
    QCOMPARE(int(dialog.view()->overlay().highlights.size()), 2);
    // Unticking the left hand: a partial body, and the dialog says what that costs.
    dialog.landmarkList()->setCurrentRow(int(kp::Landmark::LeftHand));
    const auto left_hand = dialog.mapping().labels[std::size_t(kp::Landmark::LeftHand)];
    tick_only(dialog.markerList(), {});
    QVERIFY(dialog.validationText().contains("left_hand"));
    QVERIFY(dialog.canAccept());  // the other curves can still be measured
    QStringList back;
    for (const std::string& s : left_hand) back << QString::fromStdString(s);
    tick_only(dialog.markerList(), back);
    QVERIFY(dialog.mapping().missing_required().empty());

    // Save, then load into a fresh dialog: the same mapping.
    const QString file = dir.filePath("dance1_mapping.json");
    QVERIFY(dialog.saveTo(file));
    const kp::BodyMapping chosen = dialog.mapping();
    QCOMPARE(kp::read_body_mapping(file.toStdString()), chosen);
    BodyMappingDialog again(clip, std::nullopt);
    QVERIFY(again.loadFrom(file));
    QCOMPARE(again.mapping(), chosen);
    QVERIFY(!again.loadFrom(dir.filePath("missing.json")));  // a clear message, no change
    QCOMPARE(again.mapping(), chosen);

    // Remembered for the marker set: Dance.c3d has the same labels.
    RememberedMappings remembered(dir.filePath("settings.ini"));
    QVERIFY(!remembered.find(*clip));
    remembered.remember(*clip, chosen);
    const auto other =
        kp::load_motion(KP_SHARED_DATA_DIR "/c3d/c3d_org_sample13_phoenix_dance/Dance.c3d");
    const auto found = remembered.find(other);
    QVERIFY(found.has_value());
    QCOMPARE(found->labels, chosen.labels);

    // The analysis with it: every speed curve measured.
    AnalysisRunner runner;
    QSignalSpy finished(&runner, &AnalysisRunner::finished);
    AnalysisJob job;
    job.motion_path = QString::fromUtf8(kDance);
    job.body_mapping = chosen;
    runner.request(job);
    QVERIFY(finished.wait(180000));
    const auto snapshot =
        finished.takeFirst().at(0).value<std::shared_ptr<const AnalysisSnapshot>>();
    QVERIFY(snapshot->body && snapshot->speeds);
    QVERIFY(snapshot->body_problem.empty());
    QCOMPARE(
        QString::fromStdString(kp::missing_rule_inputs_text(snapshot->result->missing_rule_inputs)),
        QString());
    // Without the mapping: the markers, not analysed, and why.
    job.body_mapping.reset();
    runner.request(job);
    QVERIFY(finished.wait(180000));
    const auto raw = finished.takeFirst().at(0).value<std::shared_ptr<const AnalysisSnapshot>>();
    QVERIFY(raw->motion && !raw->body && !raw->speeds);
    QVERIFY(QString::fromStdString(raw->body_problem).contains("left_hand"));
  }
};

QTEST_MAIN(BodyMappingDialogTest)
#include "test_body_mapping_dialog.moc"
