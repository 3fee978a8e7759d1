// The orbit camera's math, shared by the GL view and the thumbnails: presets put the world (or
// the dancer) the right way round, +Z always points up the screen whatever the orbit, framing
// keeps a box inside the image, pan moves the scene with the mouse, zoom moves closer.
#include <QtTest>
#include <cmath>

#include <Eigen/Geometry>

#include "skeleton/orbit_camera.h"

using kp::ui::Bounds;
using kp::ui::CameraPreset;
using kp::ui::OrbitCamera;

namespace {
Eigen::Vector2f px(const OrbitCamera& c, Eigen::Vector3f p, int w = 800, int h = 600) {
  const auto s = c.project(p, w, h);
  return s ? *s : Eigen::Vector2f(NAN, NAN);
}
}  // namespace

class OrbitCameraTest : public QObject {
  Q_OBJECT
private slots:
  void targetProjectsToTheCentre() {
    OrbitCamera c;
    c.setTarget({1, 2, 3});
    c.setAngles(0.7f, 0.3f);
    const Eigen::Vector2f s = px(c, {1, 2, 3});
    QVERIFY(std::abs(s.x() - 400) < 0.01f && std::abs(s.y() - 300) < 0.01f);
    QVERIFY(!c.project(c.eye() - c.viewDirection(), 800, 600));  // behind the eye
    QVERIFY(!c.project(Eigen::Vector3f(NAN, 0, 0), 800, 600));
  }

  void worldPresets() {
    OrbitCamera c;
    c.setTarget({0, 0, 1});
    c.setPreset(CameraPreset::Front);
    QVERIFY(px(c, {1, 0, 1}).x() > 400);  // +X to the right
    QVERIFY(px(c, {0, 0, 2}).y() < 300);  // +Z up
    QVERIFY(c.eye().y() < -1.0f);         // from -Y
    c.setPreset(CameraPreset::Side);
    QVERIFY(px(c, {0, 1, 1}).x() > 400);  // +Y to the right, seen from +X
    QVERIFY(c.eye().x() > 1.0f);
    c.setPreset(CameraPreset::Top);
    QVERIFY(px(c, {1, 0, 1}).x() > 400);  // +X right
    QVERIFY(px(c, {0, 1, 1}).y() < 300);  // +Y up the screen
    QVERIFY(c.eye().z() > 4.0f);
  }

  void frontFacesTheDancer() {
    for (float turn : {0.0f, 1.0f, 2.5f, -2.0f}) {
      // A dancer facing `forward` has their left at up x forward.
      const Eigen::Vector3f forward(std::cos(turn), std::sin(turn), 0);
      const Eigen::Vector3f left = Eigen::Vector3f::UnitZ().cross(forward);
      OrbitCamera c;
      c.setTarget({0, 0, 1});
      c.setPreset(CameraPreset::Front, forward);
      QVERIFY((c.eye() - c.target()).dot(forward) > 0);           // in front of them
      QVERIFY(px(c, Eigen::Vector3f(0, 0, 1) + left).x() > 400);  // their left on our right
      c.setPreset(CameraPreset::Side, forward);
      QVERIFY((c.eye() - c.target()).dot(left) > 0);  // from their left
    }
  }

  void orbitKeepsZUp() {
    OrbitCamera c;
    for (int i = 0; i < 50; ++i) {
      c.orbit(37.0f, (i % 7 - 3) * 60.0f);
      QVERIFY(c.screenUp().z() > 0.0f);
      QVERIFY(std::abs(c.screenRight().z()) < 1e-5f);  // no roll, ever
      QVERIFY(std::abs(c.elevation()) < 1.5708f);
    }
    const float az = c.azimuth(), el = c.elevation();
    c.orbit(100, 0);
    QVERIFY(std::abs(std::remainder(c.azimuth() - az + 0.8f, 2 * float(M_PI))) < 1e-4f);
    QCOMPARE(c.elevation(), el);
  }

  void frameKeepsTheBoxInView() {
    Bounds b;
    b.add({-2, 1, 0});
    b.add({3, 2, 1.8f});
    b.add(Eigen::Vector3f(NAN, 0, 0));  // ignored
    for (auto [w, h] : {std::pair{800, 600}, std::pair{300, 900}}) {
      OrbitCamera c;
      c.setPreset(CameraPreset::Front);
      c.frame(b, float(w) / h);
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3f p((corner & 1) ? b.max.x() : b.min.x(),
                                (corner & 2) ? b.max.y() : b.min.y(),
                                (corner & 4) ? b.max.z() : b.min.z());
        const Eigen::Vector2f s = px(c, p, w, h);
        QVERIFY(s.x() >= 0 && s.x() <= w && s.y() >= 0 && s.y() <= h);
      }
    }
  }

  void panFollowsTheMouse() {
    OrbitCamera c;
    c.setAngles(0.4f, 0.2f);
    const Eigen::Vector3f p = c.target();
    const Eigen::Vector2f before = px(c, p);
    c.pan(40, -25, 600);
    const Eigen::Vector2f after = px(c, p);
    QVERIFY(std::abs(after.x() - before.x() - 40) < 0.5f);
    QVERIFY(std::abs(after.y() - before.y() + 25) < 0.5f);
  }

  void zoomMovesCloser() {
    OrbitCamera c;
    const float d = c.distance();
    c.zoom(2);
    QVERIFY(c.distance() < d);
    c.zoom(-2);
    QVERIFY(std::abs(c.distance() - d) < 1e-4f);
    c.zoom(-1000);
    QVERIFY(std::isfinite(c.distance()) && c.distance() <= 500.0f);
  }
};

QTEST_MAIN(OrbitCameraTest)
#include "test_orbit_camera.moc"
