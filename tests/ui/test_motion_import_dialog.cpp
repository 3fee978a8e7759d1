// The motion import dialog on a capture whose up axis is guessed to be x (c3d.org sample 13, the
// Phoenix dance: see its SOURCE.md): the dialog offers and selects the axis it guessed, its
// preview stands the dancer up at a person's height on that axis and not on the others, and
// its answer is the axis chosen.
#include <QComboBox>
#include <QDir>
#include <QtTest>

#include "motion/motion_file.h"
#include "workspace/motion_import_dialog.h"
#include "workspace/motion_preview.h"

using namespace kp::ui;

class MotionImportDialogTest : public QObject {
  Q_OBJECT

private slots:
  void theGuessedXAxisIsOfferedAndStandsTheDancerUp() {
    if (!QDir(QStringLiteral(KP_SHARED_DATA_DIR)).exists())
      QSKIP("needs the real files of " KP_SHARED_DATA_DIR);
    kp::MotionFileInfo info;
    auto clip = std::make_shared<const kp::MotionClip>(kp::load_motion(
        KP_SHARED_DATA_DIR "/c3d/c3d_org_sample13_phoenix_dance/Dance1.c3d", {}, &info));
    QCOMPARE(QString::fromStdString(info.up_axis), QStringLiteral("x"));
    QVERIFY(!info.up_axis_stated);
    MotionImportDialog dialog(clip, info);
    auto* axis = dialog.findChild<QComboBox*>();
    auto* preview = dialog.findChild<MotionPreview*>();
    QVERIFY(axis && preview);
    QCOMPARE(axis->accessibleName(), QStringLiteral("Up axis"));
    QCOMPARE(axis->currentData().toString(), QStringLiteral("x"));
    QCOMPARE(*dialog.options().up_axis, std::string("x"));
    const double standing = preview->figureHeight();
    QVERIFY2(standing > 1.2 && standing < 2.2, qPrintable(QString::number(standing)));
    for (const char* other : {"y", "z"}) {
      axis->setCurrentIndex(axis->findData(QString::fromLatin1(other)));
      QCOMPARE(*dialog.options().up_axis, std::string(other));
      QVERIFY2(preview->figureHeight() < 0.8 * standing,
               qPrintable(QString("%1: %2").arg(other).arg(preview->figureHeight())));
    }
    axis->setCurrentIndex(axis->findData(QStringLiteral("x")));
    QCOMPARE(preview->figureHeight(), standing);
  }
};

QTEST_MAIN(MotionImportDialogTest)
#include "test_motion_import_dialog.moc"
