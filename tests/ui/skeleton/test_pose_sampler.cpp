// Sampling by time: interpolation between frames, clamping outside the clip, gaps that stay gaps,
// landmarks as means, trails over +-0.5 s, the dancer's facing, bounds that ignore a ghost marker;
// and the figure: sides from the hierarchy whatever the names, sides from names for marker sets.
#include <QtTest>
#include <cmath>

#include "skeleton/pose_sampler.h"
#include "skeleton/skeleton_figure.h"
#include "skeleton_test_poses.h"

using namespace kp::ui;
using kp::Landmark;

namespace {
// One point moving along +X at 1 m/s, sampled at `rate`.
kp::MotionClip moving_point(int frames, double rate) {
  kp::MotionClip c;
  c.frame_rate = rate;
  c.frame_count = frames;
  c.start_time_s = 0.25;
  c.point_names = {"p"};
  for (int f = 0; f < frames; ++f) c.xyz.insert(c.xyz.end(), {float(f / rate), 0.0f, 1.0f});
  return c;
}
}  // namespace

class PoseSamplerTest : public QObject {
  Q_OBJECT
private slots:
  void interpolatesByTime() {
    const kp::MotionClip clip = moving_point(10, 4.0);
    kp::BodyModel body;
    body.points[int(Landmark::LeftHand)] = {0};
    const SkeletonFigure figure = SkeletonFigure::build(clip, body);
    std::vector<Eigen::Vector3f> pose;
    sample_pose(clip, figure, 0.25 + 0.6, pose);  // 2.4 frames in
    QCOMPARE(int(pose.size()), 1 + kp::kLandmarkCount);
    QVERIFY(std::abs(pose[0].x() - 0.6f) < 1e-5f);
    QVERIFY(std::abs(pose[figure.landmarkIndex(Landmark::LeftHand)].x() - 0.6f) < 1e-5f);
    QVERIFY(!pose[figure.landmarkIndex(Landmark::Head)].allFinite());  // not mapped
    sample_pose(clip, figure, -5.0, pose);
    QCOMPARE(pose[0].x(), 0.0f);  // before the start: first frame
    sample_pose(clip, figure, 100.0, pose);
    QCOMPARE(pose[0].x(), 9.0f / 4.0f);  // after the end: last frame
  }

  void gapsStayGaps() {
    kp::MotionClip clip = moving_point(10, 10.0);
    clip.xyz[5 * 3] = NAN;  // frame 5 missing
    kp::BodyModel body;
    const SkeletonFigure figure = SkeletonFigure::build(clip, body);
    std::vector<Eigen::Vector3f> pose;
    sample_pose(clip, figure, 0.25 + 0.42, pose);  // 4.2: nearer frame 4, which is known
    QVERIFY(std::abs(pose[0].x() - 0.4f) < 1e-5f);
    sample_pose(clip, figure, 0.25 + 0.47, pose);  // 4.7: nearer the gap
    QVERIFY(!pose[0].allFinite());
    QVERIFY(!sample_series({}, clip, 0.5).allFinite());
  }

  void trailsCoverHalfASecondEitherSide() {
    const kp::MotionClip clip = moving_point(100, 20.0);
    kp::BodyModel body;
    body.points[int(Landmark::RightFoot)] = {0};
    const SkeletonFigure figure = SkeletonFigure::build(clip, body);
    std::vector<TrailSample> trail;
    const double now = 0.25 + 2.025;  // between frames 40 and 41
    sample_trail(clip, figure, Landmark::RightFoot, now, 0.5, trail);
    QCOMPARE(int(trail.size()), 20 + 1);  // frames 31..50, plus the cursor itself
    for (std::size_t i = 1; i < trail.size(); ++i) QVERIFY(trail[i].dt > trail[i - 1].dt);
    QVERIFY(trail.front().dt >= -0.5f && trail.back().dt <= 0.5f);
    const auto at_cursor =
        std::find_if(trail.begin(), trail.end(), [](auto& s) { return s.dt == 0.0f; });
    QVERIFY(at_cursor != trail.end());
    QVERIFY(std::abs(at_cursor->position.x() - 2.025f) < 1e-5f);
    sample_trail(clip, figure, Landmark::LeftFoot, now, 0.5, trail);  // not mapped: no trail
    QVERIFY(trail.empty());
  }

  void facingFromTheShoulders() {
    for (float turn : {0.0f, 1.2f, -2.8f}) {
      const auto dancer = kp::test::t_pose(true, 2, 10.0, turn);
      const SkeletonFigure figure = SkeletonFigure::build(*dancer.clip, dancer.body);
      std::vector<Eigen::Vector3f> pose;
      sample_pose(*dancer.clip, figure, 0.0, pose);
      const auto facing = pose_facing(pose, figure);
      QVERIFY(facing.has_value());
      // The T-pose faces -Y before turning.
      const Eigen::Vector3f expected(std::sin(turn), -std::cos(turn), 0.0f);
      QVERIFY2((*facing - expected).norm() < 1e-4f, qPrintable(QString::number(turn)));
    }
  }

  void boundsIgnoreAGhostMarker() {
    auto dancer = kp::test::t_pose(false, 200, 100.0);
    dancer.clip->xyz[(57 * 16 + 3) * 3] = 250.0f;  // one frame's head 250 m away
    const Bounds b = clip_bounds(*dancer.clip);
    QVERIFY(!b.empty());
    QVERIFY(b.max.x() < 1.0f && b.min.x() > -1.0f);
    QVERIFY(b.max.z() > 1.6f && b.min.z() < 0.1f);
  }

  void sidesFromTheHierarchyWhateverTheNames() {
    const auto dancer = kp::test::t_pose(true);  // joints named j0..j15
    const SkeletonFigure f = SkeletonFigure::build(*dancer.clip, dancer.body);
    QVERIFY(f.from_hierarchy);
    const auto& joints = kp::test::t_pose_joints();
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const std::string role = joints[j].role;
      const BodySide expected = role.rfind("l_", 0) == 0   ? BodySide::Left
                                : role.rfind("r_", 0) == 0 ? BodySide::Right
                                                           : BodySide::Centre;
      QVERIFY2(f.side[j] == expected, role.c_str());
    }
    QCOMPARE(int(f.segments.size()), 15);  // every joint but the root
    for (const FigureSegment& s : f.segments)
      if (f.side[s.b] != BodySide::Centre) QVERIFY(s.side == f.side[s.b]);
  }

  void markerSetUsesTheLandmarkFigure() {
    const auto dancer = kp::test::t_pose(false);
    const SkeletonFigure f = SkeletonFigure::build(*dancer.clip, dancer.body);
    QVERIFY(!f.from_hierarchy);
    QCOMPARE(int(f.segments.size()), int(dancer.body.landmark_bones.size()));
    QVERIFY(f.side[4] == BodySide::Left);    // LSHO
    QVERIFY(f.side[9] == BodySide::Right);   // RFIN
    QVERIFY(f.side[1] == BodySide::Centre);  // T10
  }

  void cyclicHierarchyEnds() {
    kp::MotionClip clip = moving_point(2, 10.0);
    clip.point_names = {"a", "b", "c"};
    clip.parent = {2, 0, 1};
    clip.xyz.assign(2 * 3 * 3, 0.0f);
    kp::BodyModel body;
    body.points[int(Landmark::LeftHand)] = {0};
    body.points[int(Landmark::RightHand)] = {1};
    const SkeletonFigure f = SkeletonFigure::build(clip, body);  // must return
    QCOMPARE(int(f.segments.size()), 3);
  }

  void noBoneFromAFloorReferenceRoot() {
    kp::MotionClip clip = moving_point(2, 10.0);
    clip.point_names = {"joint_Root", "Hips", "Spine"};
    clip.parent = {-1, 0, 1};
    clip.xyz.assign(2 * 3 * 3, 0.0f);
    const kp::BodyModel body;
    SkeletonFigure f = SkeletonFigure::build(clip, body);
    QCOMPARE(int(f.segments.size()), 1);  // Hips-Spine only
    QCOMPARE(f.segments[0].a, 1);
    QVERIFY(f.hidden[0] && !f.hidden[1]);  // nor a marker
    clip.point_names[0] = "Pelvis";        // an ordinary root: its bone stays
    f = SkeletonFigure::build(clip, body);
    QCOMPARE(int(f.segments.size()), 2);
  }

  void sidesFromNames() {
    const std::pair<const char*, BodySide> cases[] = {
        {"LeftHand", BodySide::Left},    {"mixamorig:RightFoot", BodySide::Right},
        {"LFHD", BodySide::Left},        {"Dancer:RKNE", BodySide::Right},
        {"lhumerus", BodySide::Left},    {"rfemur", BodySide::Right},
        {"lowerback", BodySide::Centre}, {"Hand_L", BodySide::Left},
        {"knee.r", BodySide::Right},     {"l_wrist", BodySide::Left},
        {"Root", BodySide::Centre},      {"CLAV", BodySide::Centre},
        {"T10", BodySide::Centre},       {"", BodySide::Centre},
        {"Hips", BodySide::Centre},      {"RShoulder", BodySide::Right}};
    for (auto [name, side] : cases) QVERIFY2(side_from_name(name) == side, name);
  }
};

QTEST_MAIN(PoseSamplerTest)
#include "test_pose_sampler.moc"
