// The per-frame geometry of the 3D view without GL: what a frame holds (one marker per known
// point, two vertices per bone, L/R labels at hands and feet, trails fading from the cursor, the
// centre of mass and its shadow on the floor), and that building frames during playback
// allocates no memory once warm.
#include <QtTest>
#include <atomic>
#include <cstdlib>
#include <new>

#include "skeleton/skeleton_scene.h"
#include "skeleton_test_poses.h"

namespace {
std::atomic<long long> g_allocations{0};
}

// Counting every allocation of this test program.
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

using namespace kp::ui;

class SkeletonSceneTest : public QObject {
  Q_OBJECT
private slots:
  void frameContents() {
    auto dancer = kp::test::t_pose(true, 50, 20.0);
    dancer.clip->xyz[(10 * 16 + 3) * 3 + 2] = NAN;  // the head missing at frame 10
    SkeletonScene scene;
    scene.setClip(dancer.clip, dancer.body);
    FrameGeometry g;
    scene.build(1.0, g);
    QCOMPARE(g.markers.count, 16);
    QCOMPARE(g.bones.count, 2 * 15);
    QCOMPARE(g.labels.count, 4);
    QCOMPARE(g.com_drop.count, 0);  // no CoM given
    // Four trails of +-0.5 s at 20 Hz: 20 or 21 samples each, one segment fewer.
    QVERIFY(g.trails.count >= 4 * 2 * 19 && g.trails.count <= 4 * 2 * 21);
    float brightest = 0;
    for (int i = g.trails.first; i < g.trails.first + g.trails.count; ++i)
      brightest = std::max(brightest, g.vertices[i].a);
    QVERIFY(brightest > 0.8f);                     // at the cursor
    QVERIFY(g.vertices[g.trails.first].a < 0.1f);  // half a second before

    scene.build(0.5, g);  // frame 10: the head and its bone are not drawn
    QCOMPARE(g.markers.count, 15);
    QCOMPARE(g.bones.count, 2 * 14);

    scene.setCentreOfMass(std::vector<Eigen::Vector3f>(50, Eigen::Vector3f(0.1f, 0.2f, 0.95f)));
    scene.build(1.0, g);
    QCOMPARE(g.markers.count, 16 + 2);
    QCOMPARE(g.com_drop.count, 2);
    const SceneVertex& shadow = g.vertices[g.com_drop.first + 1];
    QCOMPARE(shadow.z, 0.0f);
    QCOMPARE(shadow.x, 0.1f);
    // Labels: L at the left hand (+X, as the dancer faces -Y), shifted outwards on the screen.
    const SceneVertex& l = g.vertices[g.labels.first];
    QCOMPARE(l.shape, float(int(PointShape::GlyphL)));
    QCOMPARE(l.x, 0.8f);
    QVERIFY(l.offset_x > 0);
  }

  void noAllocationWhilePlaying() {
    const auto dancer = kp::test::t_pose(false, 2000, 200.0);  // 200 Hz: long trails
    SkeletonScene scene;
    scene.setClip(dancer.clip, dancer.body);
    scene.setCentreOfMass(std::vector<Eigen::Vector3f>(2000, Eigen::Vector3f(0, 0, 1)));
    FrameGeometry g;
    for (int i = 0; i < 10; ++i) scene.build(1.0 + 0.01 * i, g);  // warm: buffers at size
    const long long before = g_allocations.load();
    for (int i = 0; i < 500; ++i) scene.build(2.0 + i / 60.0, g);
    QCOMPARE(g_allocations.load() - before, 0LL);
    scene.build(5.0, g);  // mid-clip: four full trails of +-0.5 s at 200 Hz
    QVERIFY(g.trails.count > 4 * 2 * 190);
  }

  void noClipNoGeometry() {
    SkeletonScene scene;
    FrameGeometry g;
    scene.build(0.0, g);
    QVERIFY(g.vertices.empty());
    QVERIFY(!scene.floorGrid().empty());
  }
};

QTEST_MAIN(SkeletonSceneTest)
#include "test_skeleton_scene.moc"
