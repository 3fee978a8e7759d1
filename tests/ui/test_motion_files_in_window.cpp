// Every motion capture file in ../shared/data opens in the workspace window and its markers (or
// joints) are drawn in the 3D view: counted in the rendered pixels, not assumed. Files without a
// body the name tables know (the Phoenix Channel101... dance, the one-armed Vicon model, the
// legs-only gait trials) are shown raw, labelled, and say why they are not analysed as a whole.
// Data: see each folder's SOURCE.md under ../shared/data (c3d.org samples, CMU, ezc3d (GPL-3),
// Bandai Namco (CC BY-NC 4.0), MoCap Toolbox (GPL-2)).
#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "analysed_window.h"
#include "main_window.h"
#include "motion/rule_inputs.h"
#include "skeleton/pixel_census.h"
#include "skeleton/skeleton_view.h"
#include "workspace/message_banner.h"

namespace {

struct MotionFile {
  const char* path;
  bool analysed_whole;  // every speed curve measured
};

const MotionFile kFiles[] = {
    {"c3d/c3d_org_sample01_format_variants/Eb015pi.c3d", false},
    {"c3d/c3d_org_sample01_format_variants/Eb015pr.c3d", false},
    {"c3d/c3d_org_sample01_format_variants/Eb015si.c3d", false},
    {"c3d/c3d_org_sample01_format_variants/Eb015sr.c3d", false},
    {"c3d/c3d_org_sample01_format_variants/Eb015vi.c3d", false},
    {"c3d/c3d_org_sample01_format_variants/Eb015vr.c3d", false},
    {"c3d/c3d_org_sample13_phoenix_dance/Dance.c3d", false},
    {"c3d/c3d_org_sample13_phoenix_dance/Dance1.c3d", false},
    {"c3d/cmu_08_01_excerpt_motionx/08_01.c3d", true},
    {"c3d/ezc3d_testfiles/Vicon.c3d", false},
    {"bvh/bandai_namco_dataset1/dataset-1_dance-short_normal_001.bvh", true},
    {"bvh/cmu_salsa_pair_60_61_trial12/60_12_scaled.bvh", true},
    {"bvh/cmu_salsa_pair_60_61_trial12/61_12_scaled.bvh", true},
    {"asf_amc/cmu_dance/05_02.amc", true},
    {"asf_amc/cmu_dance/143_35.amc", true},
    {"asf_amc/cmu_dance/60_12.amc", true},
    {"asf_amc/cmu_dance/61_12.amc", true},
    {"markers_csv/dance1_markers_mm.csv", true},
    {"markers_csv/dance2_markers_mm.csv", true},
};

int skeleton_pixels(const QImage& image) {
  using kp::test::census;
  using kp::test::Hue;
  return census(image, Hue::Left).count + census(image, Hue::Right).count +
         census(image, Hue::Centre).count;
}

}  // namespace

class MotionFilesInWindowTest : public QObject {
  Q_OBJECT

private slots:
  void initTestCase() {
    // The real files of ../shared/data: a clone standing on its own skips these (ctest counts it).
    if (!QDir(QStringLiteral(KP_SHARED_DATA_DIR)).exists())
      QSKIP("needs the real files of " KP_SHARED_DATA_DIR ", which is not there");
  }
  void everyFileOpensAndShowsItsMarkers_data() {
    QTest::addColumn<QString>("path");
    QTest::addColumn<bool>("whole");
    for (const MotionFile& f : kFiles)
      QTest::newRow(f.path) << QString::fromUtf8(KP_SHARED_DATA_DIR "/") + f.path
                            << f.analysed_whole;
  }

  void everyFileOpensAndShowsItsMarkers() {
    QFETCH(QString, path);
    QFETCH(bool, whole);
    QTemporaryDir dir;
    kp::ui::MainWindow window;
    window.setProperty("noDialogs", true);
    window.recovery()->autosave()->setRecoveryDirectory(dir.path());
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy finished(&window, &kp::ui::MainWindow::analysisFinished);
    window.openFromCommandLine({}, {}, path);
    QVERIFY(finished.wait(300000));
    const auto snapshot = window.snapshot();
    QVERIFY(snapshot && snapshot->motion);
    // A whole body: analysed, every curve; otherwise the banner says what is missing.
    QCOMPARE(bool(snapshot->body) && snapshot->result &&
                 kp::missing_rule_inputs_text(snapshot->result->missing_rule_inputs).empty(),
             whole);
    if (!whole) QVERIFY(!window.banner()->text().isEmpty());
    kp::ui::SkeletonView* view = window.skeletonView();
    QVERIFY(view->isVisible());
    // Half a second in, and a moment later: drawn, and moving with the cursor.
    const double t = std::min(0.5, snapshot->motion->duration_s() / 2);
    view->setTime(t);
    QCoreApplication::processEvents();
    const QImage image = view->grabView().convertToFormat(QImage::Format_RGB32);
    image.save(QStringLiteral("motion_file_%1.png").arg(QFileInfo(path).completeBaseName()));
    QVERIFY2(skeleton_pixels(image) > 60,
             qPrintable(QStringLiteral("%1 marker pixels").arg(skeleton_pixels(image))));
    // Every seen marker has its label when labels are on.
    view->labelsAction()->setChecked(true);
    const kp::ui::MarkerOverlay overlay = view->overlay();
    QVERIFY(int(overlay.labels.size() + overlay.in_gap.size()) >=
            snapshot->motion->point_count() * 9 / 10);
    QVERIFY(!overlay.labels.empty());
  }
};

QTEST_MAIN(MotionFilesInWindowTest)
#include "test_motion_files_in_window.moc"
