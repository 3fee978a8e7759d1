// A driver that offers only OpenGL 3.0 (Mesa told so by MESA_GL_VERSION_OVERRIDE; real old
// drivers and remote desktops do the same): the view names the version it got and the one it
// needs, in place of the 3D surface. And the version check itself, on formats made by hand.
#include <QApplication>
#include <QLabel>
#include <QtTest>

#include "skeleton/skeleton_view.h"

class SkeletonOldGlTest : public QObject {
  Q_OBJECT
private slots:
  void formatCheck() {
    QSurfaceFormat f;
    f.setVersion(3, 3);
    f.setProfile(QSurfaceFormat::CoreProfile);
    QVERIFY(kp::ui::SkeletonView::formatProblem(f).isEmpty());
    f.setVersion(4, 5);
    QVERIFY(kp::ui::SkeletonView::formatProblem(f).isEmpty());
    f.setVersion(3, 2);
    QVERIFY(kp::ui::SkeletonView::formatProblem(f).contains(QStringLiteral("3.2")));
    f.setVersion(2, 1);
    QVERIFY(kp::ui::SkeletonView::formatProblem(f).contains(QStringLiteral("3.3")));
    f.setVersion(3, 3);
    f.setRenderableType(QSurfaceFormat::OpenGLES);
    QVERIFY(!kp::ui::SkeletonView::formatProblem(f).isEmpty());
  }

  void oldDriverSaysSo() {
    kp::ui::SkeletonView view;
    view.resize(400, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QCoreApplication::processEvents();
    QVERIFY2(view.openGLProblem().contains(QStringLiteral("3.0")),
             qPrintable(view.openGLProblem()));
    const auto labels = view.findChildren<QLabel*>();
    QVERIFY(std::any_of(labels.begin(), labels.end(), [&](QLabel* l) {
      return l->isVisible() && l->text().contains(view.openGLProblem());
    }));
    view.grabView().save("skeleton_view_old_gl.png");
  }
};

int main(int argc, char** argv) {
  qputenv("MESA_GL_VERSION_OVERRIDE", "3.0");  // before any context exists
  QApplication app(argc, argv);
  SkeletonOldGlTest test;
  return QTest::qExec(&test, argc, argv);
}
#include "test_skeleton_old_gl.moc"
