// The 3D view renders known poses under Xvfb and the pixels say where things went: a T-pose's
// left hand (red) on the viewer's right in the front view and the right hand (green) on the left,
// whichever way the dancer faces; the view follows the shared cursor by time, interpolating
// between frames; the centre of mass shows; nothing but the floor without a clip.
#include <QApplication>
#include <QOpenGLContext>
#include <QtTest>

#include "pixel_census.h"
#include "skeleton/skeleton_gl_widget.h"
#include "skeleton/skeleton_view.h"
#include "skeleton_test_poses.h"
#include "time_cursor.h"

using kp::test::census;
using kp::test::Hue;

class SkeletonViewTest : public QObject {
  Q_OBJECT

  QImage render(kp::ui::SkeletonView& view) {
    if (!view.isVisible()) {
      view.resize(640, 480);
      view.show();
      if (!QTest::qWaitForWindowExposed(&view)) return {};
    }
    QCoreApplication::processEvents();
    return view.grabView();
  }

  void save(const QImage& image, const char* name) {
    // For a person to look at, in the working directory (build/tests under ctest).
    image.save(QStringLiteral("skeleton_view_%1.png").arg(name));
  }

private slots:
  void tPoseHandsOnTheirSidesFromTheFront_data() {
    QTest::addColumn<bool>("hierarchy");
    QTest::addColumn<float>("turn");
    QTest::newRow("skeleton facing -Y") << true << 0.0f;
    QTest::newRow("skeleton facing +X") << true << float(M_PI / 2);
    QTest::newRow("markers facing +Y") << false << float(M_PI);
    QTest::newRow("markers turned 30 deg") << false << float(M_PI / 6);
  }
  void tPoseHandsOnTheirSidesFromTheFront() {
    QFETCH(bool, hierarchy);
    QFETCH(float, turn);
    kp::ui::SkeletonView view;
    QVERIFY2(view.openGLProblem().isEmpty(), qPrintable(view.openGLProblem()));
    const auto dancer = kp::test::t_pose(hierarchy, 11, 10.0, turn, {1.0f, -2.0f, 0.0f});
    view.setClip(dancer.clip, dancer.body);
    view.setTime(0.5);
    view.showFront();
    const QImage image = render(view);
    save(image, hierarchy ? (turn == 0 ? "front_skeleton" : "front_skeleton_turned")
                          : (turn == float(M_PI) ? "front_markers" : "front_markers_turned"));
    const auto left = census(image, Hue::Left), right = census(image, Hue::Right);
    QVERIFY2(left.count > 200 && right.count > 200,
             qPrintable(QString("red %1, green %2 pixels").arg(left.count).arg(right.count)));
    const double mid = image.width() / 2.0;
    // Facing the viewer: the dancer's left is on the viewer's right, and the left hand (with its
    // label) is the red furthest from the middle.
    QVERIFY2(left.mean_x > mid + 0.03 * image.width(), qPrintable(QString::number(left.mean_x)));
    QVERIFY2(right.mean_x < mid - 0.03 * image.width(), qPrintable(QString::number(right.mean_x)));
    QVERIFY2(left.max_x > mid + 0.2 * image.width() && right.min_x < mid - 0.2 * image.width(),
             qPrintable(QString("%1 %2").arg(left.max_x).arg(right.min_x)));
    QVERIFY(left.min_x > mid - 0.05 * image.width() && right.max_x < mid + 0.05 * image.width());
    // The head (centre colour) above the hands, the feet (coloured) lowest of all.
    const auto centre = census(image, Hue::Centre);
    QVERIFY(centre.count > 50);
    QVERIFY(centre.min_y < left.min_y && centre.min_y < right.min_y);
    QVERIFY(std::max(left.max_y, right.max_y) > centre.max_y);
  }

  void sideViewLinesTheHandsUp() {
    kp::ui::SkeletonView view;
    const auto dancer = kp::test::t_pose(true);
    view.setClip(dancer.clip, dancer.body);
    view.showSide();
    const QImage image = render(view);
    save(image, "side");
    const auto left = census(image, Hue::Left), right = census(image, Hue::Right);
    QVERIFY(left.count > 50 && right.count > 50);
    // Arms point along the view direction: both hands near the middle, far narrower than from
    // the front.
    QVERIFY2(std::abs(left.mean_x - right.mean_x) < 0.08 * image.width(),
             qPrintable(QString("%1 vs %2").arg(left.mean_x).arg(right.mean_x)));
  }

  void topViewPutsTheFrontDown() {
    kp::ui::SkeletonView view;
    auto dancer = kp::test::t_pose(true);
    // Arms forward (towards -Y, where the dancer faces): from above they point down the screen.
    auto& xyz = dancer.clip->xyz;
    for (int f = 0; f < dancer.clip->frame_count; ++f)
      for (int j : {6, 9}) xyz[(f * 16 + j) * 3 + 1] = -0.6f, xyz[(f * 16 + j) * 3 + 0] *= 0.3f;
    view.setClip(dancer.clip, dancer.body);
    view.showTop();
    const QImage image = render(view);
    save(image, "top");
    const auto left = census(image, Hue::Left), right = census(image, Hue::Right),
               centre = census(image, Hue::Centre);
    QVERIFY(left.count > 30 && right.count > 30 && centre.count > 10);
    QVERIFY(left.mean_x > right.mean_x);
    QVERIFY2(left.max_y > centre.mean_y && right.max_y > centre.mean_y,
             qPrintable(QString("%1 %2 %3").arg(left.max_y).arg(right.max_y).arg(centre.mean_y)));
  }

  void followsTheCursorByTimeBetweenFrames() {
    // Two frames one second apart: the left hand goes from shoulder height down to the hip.
    auto dancer = kp::test::t_pose(true, 2, 1.0);
    auto& xyz = dancer.clip->xyz;
    xyz[(16 + 6) * 3 + 0] = 0.25f;
    xyz[(16 + 6) * 3 + 2] = 0.6f;
    xyz[(16 + 5) * 3 + 0] = 0.22f;
    xyz[(16 + 5) * 3 + 2] = 1.05f;
    kp::ui::SkeletonView view;
    kp::ui::TimeCursor cursor;
    cursor.setDuration(1.0);
    view.setClip(dancer.clip, dancer.body);
    view.setTimeCursor(&cursor);
    view.showFront();
    double reach[3];  // how far right the red (the left hand and its label) reaches
    for (int i = 0; i < 3; ++i) {
      cursor.setTime(0.5 * i);
      QCOMPARE(view.time(), 0.5 * i);
      const QImage image = render(view);
      if (i == 1) save(image, "cursor_half");
      reach[i] = census(image, Hue::Left).max_x;
    }
    // Halfway in time is between the two frames' poses, not at either of them.
    QVERIFY2(reach[0] > reach[1] + 10 && reach[1] > reach[2] + 10,
             qPrintable(QString("%1 %2 %3").arg(reach[0]).arg(reach[1]).arg(reach[2])));
    view.setTimeCursor(nullptr);
    cursor.setTime(0.0);
    QCOMPARE(view.time(), 1.0);  // no longer following
  }

  void drawsTheCentreOfMassAndItsShadow() {
    kp::ui::SkeletonView view;
    const auto dancer = kp::test::t_pose(true);
    view.setClip(dancer.clip, dancer.body);
    QCOMPARE(census(render(view), Hue::Com).count, 0);
    view.setCentreOfMass(std::vector<Eigen::Vector3f>(11, Eigen::Vector3f(0.0f, 0.0f, 1.0f)));
    const QImage image = render(view);
    save(image, "com");
    const auto com = census(image, Hue::Com);
    QVERIFY2(com.count > 40, qPrintable(QString::number(com.count)));
    // From the CoM at waist height (below the head, well above the feet) down to its shadow on
    // the floor, level with the feet.
    const auto left = census(image, Hue::Left), centre = census(image, Hue::Centre);
    QVERIFY2(
        com.min_y > centre.min_y + 20 && com.min_y < left.max_y - 0.4 * (left.max_y - centre.min_y),
        qPrintable(QString("%1 %2 %3").arg(com.min_y).arg(centre.min_y).arg(left.max_y)));
    QVERIFY2(com.max_y >= left.max_y - 5 && com.max_y < left.max_y + 25,
             qPrintable(QString("%1 %2").arg(com.max_y).arg(left.max_y)));
    QVERIFY(std::abs(com.mean_x - image.width() / 2.0) < 0.05 * image.width());
  }

  void withoutAClipOnlyTheFloor() {
    kp::ui::SkeletonView view;
    const QImage image = render(view);
    QVERIFY(!image.isNull());
    QCOMPARE(census(image, Hue::Left).count, 0);
    QCOMPARE(census(image, Hue::Right).count, 0);
    // The grid is there: many pixels differ from the background.
    int grid = 0;
    for (int y = 0; y < image.height(); y += 2)
      for (int x = 0; x < image.width(); x += 2) grid += qGray(image.pixel(x, y)) > 55;
    QVERIFY2(grid > 200, qPrintable(QString::number(grid)));
  }

  void mouseAndKeysMoveTheCamera() {
    kp::ui::SkeletonView view;
    const auto dancer = kp::test::t_pose(true);
    view.setClip(dancer.clip, dancer.body);
    render(view);
    QWidget* surface = view.findChild<kp::ui::SkeletonGlWidget*>();
    QVERIFY(surface);
    const float azimuth = view.camera().azimuth(), distance = view.camera().distance();
    const Eigen::Vector3f target = view.camera().target();
    // Drag: orbit round the up axis.
    QTest::mousePress(surface, Qt::LeftButton, {}, QPoint(100, 100));
    QMouseEvent move(QEvent::MouseMove, QPointF(160, 100), surface->mapToGlobal(QPointF(160, 100)),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(surface, &move);
    QTest::mouseRelease(surface, Qt::LeftButton, {}, QPoint(160, 100));
    QVERIFY(std::abs(view.camera().azimuth() - azimuth) > 0.2f);
    QVERIFY((view.camera().target() - target).norm() < 1e-6f);
    // Shift+drag: pan.
    QTest::mousePress(surface, Qt::LeftButton, Qt::ShiftModifier, QPoint(100, 100));
    QMouseEvent pan(QEvent::MouseMove, QPointF(100, 150), surface->mapToGlobal(QPointF(100, 150)),
                    Qt::NoButton, Qt::LeftButton, Qt::ShiftModifier);
    QApplication::sendEvent(surface, &pan);
    QTest::mouseRelease(surface, Qt::LeftButton, Qt::ShiftModifier, QPoint(100, 150));
    QVERIFY((view.camera().target() - target).norm() > 0.05f);
    // Wheel: zoom in.
    QWheelEvent wheel(QPointF(50, 50), surface->mapToGlobal(QPointF(50, 50)), {}, QPoint(0, 240),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(surface, &wheel);
    QVERIFY(view.camera().distance() < distance * 0.9f);
    // Key 1 (focus in the view): back to the front, framed.
    view.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&view));
    surface->setFocus();
    QTest::keyClick(surface, Qt::Key_1);
    QVERIFY(std::abs(view.camera().azimuth() - azimuth) < 1e-4f);
    QVERIFY(std::abs(view.camera().distance() - distance) < 1e-3f);
  }

  void showsTheFrameItRendered() {
    // The surface paints the very frame grabView() returns (rendered once, read back, drawn as an
    // image in the raster window): what a person sees is what the other tests measure.
    kp::ui::SkeletonView view;
    const auto dancer = kp::test::t_pose(true);
    view.setClip(dancer.clip, dancer.body);
    view.showFront();
    const QImage frame = render(view).convertToFormat(QImage::Format_RGB32);
    auto* surface = view.findChild<kp::ui::SkeletonGlWidget*>();
    QVERIFY(surface);
    QTRY_VERIFY(view.framesDrawn() > 0);  // the window showed it
    const long long drawn = view.framesDrawn();
    const QImage shown = surface->grab().toImage().convertToFormat(QImage::Format_RGB32);
    QCOMPARE(view.framesDrawn(), drawn);  // painting the same frame again is no new frame
    QCOMPARE(shown.size(), frame.size());
    const auto left = census(frame, Hue::Left), shown_left = census(shown, Hue::Left);
    QVERIFY(left.count > 200);
    QCOMPARE(shown_left.count, left.count);
    QCOMPARE(census(shown, Hue::Right).count, census(frame, Hue::Right).count);
    // A new time draws one new frame and shows it.
    view.setTime(0.25);
    QTRY_COMPARE(view.framesDrawn(), drawn + 1);
    QTest::qWait(50);
    QCOMPARE(view.framesDrawn(), drawn + 1);
  }

  void multisampledFramesShowTheSameDancer() {
    // Real GPUs get 4x multisampling (llvmpipe none, for speed): the multisampled frame is
    // resolved before it is read back, and shows the same dancer in the same place.
    const auto dancer = kp::test::t_pose(true);
    auto draw = [&](int samples) {
      kp::ui::SkeletonScene scene;
      scene.setClip(dancer.clip, dancer.body);
      kp::ui::OrbitCamera camera;
      camera.setPreset(kp::ui::CameraPreset::Front, scene.facingAt(0.0));
      camera.frame(scene.bounds(), 640.0f / 480.0f);
      auto context = std::make_unique<QOpenGLContext>();
      context->setFormat(kp::ui::SkeletonView::requestedFormat());
      if (!context->create()) return QImage();
      kp::ui::SkeletonGlWidget surface(&scene, &camera, std::move(context), samples);
      surface.resize(640, 480);
      surface.show();
      if (!QTest::qWaitForWindowExposed(&surface)) return QImage();
      return surface.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    };
    const QImage plain = draw(0), smooth = draw(4);
    QVERIFY(!plain.isNull() && !smooth.isNull());
    QCOMPARE(smooth.size(), plain.size());
    for (Hue hue : {Hue::Left, Hue::Right}) {
      const auto a = census(plain, hue), b = census(smooth, hue);
      QVERIFY2(a.count > 200 && b.count > 0.5 * a.count,
               qPrintable(QString("%1 vs %2 pixels").arg(a.count).arg(b.count)));
      QVERIFY(std::abs(a.mean_x - b.mean_x) < 4 && std::abs(a.mean_y - b.mean_y) < 4);
    }
    QVERIFY(smooth != plain);  // edges blended: really another frame, not the same one twice
  }

  void cameraActionsHaveShortcutsAndTips() {
    kp::ui::SkeletonView view;
    const auto actions = view.cameraActions();
    QCOMPARE(actions.size(), 4);
    for (QAction* a : actions) {
      QVERIFY(!a->shortcut().isEmpty());
      QVERIFY(a->toolTip().contains(a->shortcut().toString(QKeySequence::NativeText)));
    }
    QVERIFY(!view.accessibleName().isEmpty());
  }
};

QTEST_MAIN(SkeletonViewTest)
#include "test_skeleton_view.moc"
