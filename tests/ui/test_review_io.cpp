// The review's files in the workspace window, on a generated performance: File > Import reference
// loads a CSV reference into the model (undoably) and the status bar shows the score that
// score_keyposes computes on its own; File > Export > CSV writes one row per key pose of the model
// (the rejected ones marked, or left out); an autosave recovers the review after it is lost.
#include <qcustomplot.h>
#include <QFile>
#include <QImage>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "analysed_window.h"
#include "annotation/reference_import.h"
#include "core/annotation/pdf_tools.h"
#include "eval/key_pose_matching.h"
#include "main_window.h"
#include "motion/motion_file.h"
#include "review/key_pose_model.h"
#include "skeleton/pixel_census.h"
#include "synthetic_performance.h"
#include "time_cursor.h"
#include "timeline/timeline_widget.h"
#include "workspace/message_banner.h"
#include "workspace/session_recovery.h"
#include "workspace/status_summary.h"

using namespace kp::ui;

namespace {
std::vector<double> active_times(const kp::AnnotationDocument& d) {
  return d.active_key_pose_times();
}

double tolerance_of(const kp::AnnotationDocument& d) {
  return d.beat_period_s > 0 ? kp::default_keypose_tolerance(d.beat_period_s) : 0.1;
}
}  // namespace

class ReviewIoTest : public QObject {
  Q_OBJECT
  SyntheticPerformance* perf_ = nullptr;
  MainWindow* window_ = nullptr;
  QTemporaryDir dir_;

private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("KeyposeTests"));
    perf_ = new SyntheticPerformance(20.0, 100.0);
    window_ = new MainWindow;
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
    QVERIFY2(open_analysed(*window_, *perf_, dir_.filePath(QStringLiteral("recovery"))),
             "the analysis never finished");
    QVERIFY(window_->review()->keyPoseCount() >= 6);
  }
  void cleanupTestCase() {
    delete window_;
    delete perf_;
  }

  void importedReferenceIsScoredInTheStatusBar() {
    const kp::AnnotationDocument& doc = window_->review()->document();
    const std::vector<double> detected = active_times(doc);
    // A reference that differs from the detection in known ways: every third key pose missing,
    // the others 30 ms late, and two key poses far from any detection.
    std::vector<double> reference;
    for (std::size_t i = 0; i < detected.size(); ++i)
      if (i % 3 != 0) reference.push_back(detected[i] + 0.030);
    reference.push_back(detected.back() + 5.0);
    reference.push_back(detected.back() + 7.0);
    const QString path = dir_.filePath(QStringLiteral("reference.csv"));
    {
      QFile file(path);
      QVERIFY(file.open(QIODevice::WriteOnly));
      file.write("time_s\n");
      for (double t : reference) file.write(QByteArray::number(t, 'f', 6) + "\n");
    }
    const kp::KeyPoseScore expected = kp::score_keyposes(detected, reference, tolerance_of(doc));
    QVERIFY(expected.f1 > 0.0 && expected.f1 < 1.0);
    QVERIFY(expected.false_detections > 0);

    QSignalSpy changed(window_->review(), &KeyPoseModel::referenceChanged);
    QVERIFY(window_->importReference(path));
    QCOMPARE(changed.count(), 1);
    QVERIFY(doc.reference.has_value());
    QCOMPARE(int(doc.reference->times_s.size()), int(reference.size()));
    const QString text = window_->statusSummary()->scoreText();
    QVERIFY2(text.contains(QString::number(expected.f1, 'f', 3)), qPrintable(text));
    QVERIFY2(text.contains(QString::number(100.0 * expected.detection_rate, 'f', 1) + "%"),
             qPrintable(text));
    QVERIFY2(text.contains(QString::number(expected.false_detections)), qPrintable(text));

    // Undoable: the score goes with the reference, and comes back with it.
    window_->review()->undoStack()->undo();
    QVERIFY(!doc.reference.has_value());
    QVERIFY(window_->statusSummary()->scoreText().isEmpty());
    window_->review()->undoStack()->redo();
    QVERIFY(window_->statusSummary()->scoreText().contains(QString::number(expected.f1, 'f', 3)));
  }

  void badReferenceGoesToTheBanner() {
    const QString path = dir_.filePath(QStringLiteral("broken.csv"));
    {
      QFile file(path);
      QVERIFY(file.open(QIODevice::WriteOnly));
      file.write("time_s\nnot a number\n");
    }
    QVERIFY(!window_->importReference(path));
    QCOMPARE(window_->banner()->kind(), MessageBanner::Kind::Error);
    QVERIFY(window_->banner()->text().contains(QStringLiteral("broken.csv")));
  }

  // The rows of a CSV export: its header's columns and each row's cells.
  static QList<QList<QByteArray>> csvRows(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return {};
    QList<QList<QByteArray>> rows;
    for (const QByteArray& line : file.readAll().split('\n'))
      if (!line.isEmpty() && !line.startsWith('#')) rows.push_back(line.split(','));
    return rows;
  }

  // Every key pose, the rejected one marked; File > Export > Include rejected key poses unchecked,
  // only the active ones.
  void csvExportHasTheModelsKeyPoses() {
    KeyPoseModel* model = window_->review();
    model->rejectKeyPose(model->idAtRow(0));
    QAction* include_rejected =
        window_->findChild<QAction*>(QStringLiteral("exportIncludesRejected"));
    QVERIFY(include_rejected && include_rejected->isChecked());
    for (bool with_rejected : {true, false}) {
      if (!with_rejected) include_rejected->trigger();  // as the user unticks it in the menu
      QCOMPARE(include_rejected->isChecked(), with_rejected);
      const QString path = dir_.filePath(QStringLiteral("out_%1.csv").arg(int(with_rejected)));
      QVERIFY(window_->exportReview(ReviewExport::Csv, path));
      QList<QList<QByteArray>> rows = csvRows(path);
      QVERIFY(!rows.isEmpty());
      const QList<QByteArray> header = rows.takeFirst();
      const int id_column = header.indexOf("id"), time_column = header.indexOf("time_s");
      const int status_column = header.indexOf("status");
      QVERIFY(id_column >= 0 && time_column >= 0 && status_column >= 0);
      std::vector<const kp::KeyPose*> expected;
      for (const kp::KeyPose& k : model->document().key_poses())
        if (with_rejected || k.status != kp::KeyPoseStatus::Rejected) expected.push_back(&k);
      QCOMPARE(rows.size(), qsizetype(expected.size()));
      int rejected_rows = 0;
      for (qsizetype i = 0; i < rows.size(); ++i) {
        QCOMPARE(rows[i].value(id_column).toInt(), expected[i]->id);
        QVERIFY(std::abs(rows[i].value(time_column).toDouble() - expected[i]->time_s) < 1e-6);
        QCOMPARE(rows[i].value(status_column),
                 QByteArray(kp::key_pose_status_key(expected[i]->status).data()));
        rejected_rows += rows[i].value(status_column) == "rejected";
      }
      QCOMPARE(rejected_rows, with_rejected ? 1 : 0);
    }
    include_rejected->trigger();
  }

  void picturesSheetAndC3dAreWritten() {
    const auto pdf_header = [](const QString& path) {
      QFile file(path);
      return file.open(QIODevice::ReadOnly) ? file.read(5) : QByteArray();
    };
    // The play cursor in the middle of the view: on screen, not in the pictures.
    TimelineWidget* timeline = window_->timeline();
    window_->cursor()->setTime(0.5 * (timeline->timeAt(0) + timeline->timeAt(timeline->width())));
    const QColor cursor_colour(230, 0, 120);  // ui/timeline/timeline_widget.cpp
    QTRY_VERIFY(kp::test::count_colour(timeline->grab().toImage(), cursor_colour) > 50);
    const QString png = dir_.filePath(QStringLiteral("timeline.png"));
    QVERIFY(window_->exportReview(ReviewExport::TimelinePng, png, {700, 400, 192}));
    const QImage image(png);
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), QSize(1400, 800));  // 700 x 400 at 192 dpi
    QCOMPARE(qRound(image.dotsPerMeterX() * 0.0254), 192);
    QCOMPARE(kp::test::count_colour(image, cursor_colour), 0);
    // The default: the size on screen.
    QVERIFY(window_->exportReview(ReviewExport::TimelinePng, png));
    QCOMPARE(QImage(png).size(), timeline->plot()->size());
    const QString svg = dir_.filePath(QStringLiteral("timeline.svg"));
    QVERIFY(window_->exportReview(ReviewExport::TimelineSvg, svg, {900, 500, 96}));
    QFile svg_file(svg);
    QVERIFY(svg_file.open(QIODevice::ReadOnly));
    const QByteArray svg_text = svg_file.readAll();
    QVERIFY(svg_text.contains("viewBox=\"0 0 900 500\""));
    QVERIFY(!svg_text.contains("#e60078"));  // the cursor's colour
    // The timeline PDF, like the key pose sheet, embeds its fonts and prints the same with only
    // DejaVu installed.
    const QString timeline_pdf = dir_.filePath(QStringLiteral("timeline.pdf"));
    QVERIFY(window_->exportReview(ReviewExport::TimelinePdf, timeline_pdf, {900, 500, 96}));
    QCOMPARE(pdf_header(timeline_pdf), QByteArray("%PDF-"));
    if (kp::test::has_poppler()) {
      const std::filesystem::path pdf = timeline_pdf.toStdString();
      const auto fonts = kp::test::pdf_fonts(pdf);
      QVERIFY(!fonts.empty());
      for (const kp::test::PdfFont& f : fonts) QVERIFY2(f.embedded, f.name.c_str());
      const std::string normal = kp::test::render_first_page(pdf, 72, false);
      QVERIFY(!normal.empty());
      QVERIFY(normal == kp::test::render_first_page(pdf, 72, true));
    } else {
      qWarning("poppler-utils is not installed: the timeline PDF's fonts are not checked");
    }
    const QString sheet = dir_.filePath(QStringLiteral("sheet.pdf"));
    QVERIFY(window_->exportReview(ReviewExport::KeyPoseSheet, sheet));
    QCOMPARE(pdf_header(sheet), QByteArray("%PDF-"));
    // The C3D carries one event per active key pose.
    const QString c3d = dir_.filePath(QStringLiteral("events.c3d"));
    QVERIFY(window_->exportReview(ReviewExport::C3dEvents, c3d));
    const kp::MotionClip clip = kp::load_motion(c3d.toStdString());
    QCOMPARE(clip.events.size(), window_->review()->document().active_key_pose_times().size());
  }

  void exportToAMissingFolderGoesToTheBanner() {
    QVERIFY(
        !window_->exportReview(ReviewExport::Csv, dir_.filePath(QStringLiteral("no/such/x.csv"))));
    QCOMPARE(window_->banner()->kind(), MessageBanner::Kind::Error);
  }

  void autosaveRecoversTheReview() {
    SessionAutosave* autosave = window_->recovery()->autosave();
    const kp::AnnotationDocument before = window_->review()->document();
    autosave->noteEdit();
    QVERIFY(autosave->saveNow());
    // A crash leaves the autosave on disk (a clean reset in this process would remove its own
    // file, so the test keeps a copy of what the crash would leave).
    const QString recovery = dir_.filePath(QStringLiteral("crashed.keypose-recovery"));
    QVERIFY(QFile::copy(autosave->recoveryPath(), recovery));
    window_->review()->resetDocument({});  // the review is lost
    QCOMPARE(window_->review()->keyPoseCount(), 0);
    QVERIFY2(window_->restoreRecovery(recovery), qPrintable(window_->banner()->text()));
    QVERIFY(window_->review()->document().key_poses() == before.key_poses());
    QVERIFY(window_->review()->document().reference == before.reference);
  }
};

QTEST_MAIN(ReviewIoTest)
#include "test_review_io.moc"
