// A display without OpenGL (Qt's "minimal" platform has none): the 3D view says so in place of
// the 3D surface instead of crashing, keeps accepting clips and times, and the gallery (QPainter
// only) still draws its thumbnails.
#include <QApplication>
#include <QLabel>
#include <QtTest>

#include "pixel_census.h"
#include "skeleton/key_pose_gallery.h"
#include "skeleton/key_pose_thumbnail.h"
#include "skeleton/skeleton_view.h"
#include "skeleton_test_poses.h"

class SkeletonNoGlTest : public QObject {
  Q_OBJECT
private slots:
  void viewSaysSoInPlace() {
    QCOMPARE(QGuiApplication::platformName(), QStringLiteral("minimal"));
    kp::ui::SkeletonView view;
    QVERIFY(!view.openGLProblem().isEmpty());
    const auto dancer = kp::test::t_pose(true);
    view.setClip(dancer.clip, dancer.body);  // still fine, just not drawn
    view.setTime(0.3);
    view.showFront();
    view.resize(400, 300);
    view.show();
    QCoreApplication::processEvents();
    const auto labels = view.findChildren<QLabel*>();
    const auto shown =
        std::find_if(labels.begin(), labels.end(), [](QLabel* l) { return l->isVisible(); });
    QVERIFY(shown != labels.end());
    QVERIFY((*shown)->text().contains(view.openGLProblem()));
    QVERIFY((*shown)->text().contains(QStringLiteral("OpenGL")));
    for (QAction* a : view.cameraActions()) QVERIFY(!a->isEnabled());
    QCOMPARE(view.framesDrawn(), 0LL);
    QVERIFY(!view.grabView().isNull());
  }

  void galleryStillDraws() {
    const auto dancer = kp::test::t_pose(true);
    kp::ui::KeyPoseGallery gallery;
    gallery.setClip(dancer.clip, dancer.body);
    kp::KeyPose k;
    k.time_s = 0.4;
    k.status = kp::KeyPoseStatus::Accepted;
    gallery.setKeyPoses({k});
    gallery.resize(300, 200);
    gallery.show();
    QCoreApplication::processEvents();
    const QImage image = gallery.keyPoseThumbnails().front()->grab().toImage();
    QVERIFY(kp::test::census(image, kp::test::Hue::Left).count > 20);
  }
};

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "minimal");  // before the application picks its platform
  QApplication app(argc, argv);
  SkeletonNoGlTest test;
  return QTest::qExec(&test, argc, argv);
}
#include "test_skeleton_no_gl.moc"
