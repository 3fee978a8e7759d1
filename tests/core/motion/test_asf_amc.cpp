// ASF/AMC reader on CMU originals, cross-checked against the same take as BVH.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>

#include "common/file_error.h"
#include "motion/motion_file.h"
#include "motion_test_data.h"

#include "shared_data.h"

namespace kp {
namespace {

using test::shared;

TEST(AsfAmc, FindsItsSkeletonByCmuNamingAndStandsUp) {
  KP_REQUIRE_SHARED_DATA();
  MotionFileInfo info;
  const MotionClip clip = load_motion(shared("asf_amc/cmu_dance/143_35.amc"), {}, &info);
  EXPECT_EQ(info.skeleton_path, shared("asf_amc/cmu_dance/143.asf"));
  EXPECT_EQ(clip.frame_count, 1279);
  EXPECT_EQ(clip.point_count(), 31);  // root + 30 bones
  EXPECT_FALSE(info.frame_rate_stated);
  EXPECT_DOUBLE_EQ(clip.frame_rate, 120.0);
  EXPECT_TRUE(info.units_stated);
  // Head top 1.4-1.9 m above the toes, bones rigid.
  const int head = clip.find_point("head"), toe = clip.find_point("ltoes");
  const int knee = clip.find_point("lfemur"), ankle = clip.find_point("ltibia");
  EXPECT_NEAR(clip.position(0, head).z() - clip.position(0, toe).z(), 1.6, 0.25);
  const float shin = (clip.position(0, knee) - clip.position(0, ankle)).norm();
  EXPECT_NEAR(shin, 6.91601 * 0.0254 / 0.45, 0.001);  // 143.asf's ltibia length
  for (int f = 0; f < clip.frame_count; f += 101)
    EXPECT_NEAR((clip.position(f, knee) - clip.position(f, ankle)).norm(), shin, 1e-4f);
}

TEST(AsfAmc, SkeletonOptionAndMissingSkeleton) {
  KP_REQUIRE_SHARED_DATA();
  MotionLoadOptions options;
  options.skeleton_path = shared("asf_amc/cmu_dance/60.asf");
  MotionFileInfo info;
  load_motion(shared("asf_amc/cmu_dance/60_12.amc"), options, &info);
  EXPECT_EQ(info.skeleton_path, options.skeleton_path);
  const std::string lonely = test::temp_path("99_01.amc");
  std::ofstream(lonely) << ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 0 0 0 0\n";
  EXPECT_THROW(load_motion(lonely), FileError);
  std::remove(lonely.c_str());
}

// Angle between segments a->b and c->d over the take, in degrees: independent of the world frame
// and of the bone lengths (the BVH conversion retargeted the take to other proportions), but
// dependent on every joint rotation between the two segments.
std::vector<double> segment_angle(const MotionClip& clip, const char* const names[4]) {
  int id[4];
  for (int n = 0; n < 4; ++n) {
    id[n] = clip.find_point(names[n]);
    EXPECT_GE(id[n], 0) << names[n];
    if (id[n] < 0) return {};
  }
  std::vector<double> out;
  for (int f = 0; f < clip.frame_count; ++f) {
    const Eigen::Vector3f u = (clip.position(f, id[1]) - clip.position(f, id[0])).normalized();
    const Eigen::Vector3f v = (clip.position(f, id[3]) - clip.position(f, id[2])).normalized();
    out.push_back(std::acos(std::clamp(double(u.dot(v)), -1.0, 1.0)) * 180.0 / M_PI);
  }
  return out;
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (std::size_t f = 0; f < a.size(); ++f) sum += (a[f] - b[f]) * (a[f] - b[f]);
  return std::sqrt(sum / double(a.size()));
}

double spread(const std::vector<double>& a) {
  return *std::max_element(a.begin(), a.end()) - *std::min_element(a.begin(), a.end());
}

TEST(AsfAmc, Salsa60_12MatchesTheBvhConversionUpToNamingUnitsAndRate) {
  KP_REQUIRE_SHARED_DATA();
  const MotionClip amc = load_motion(shared("asf_amc/cmu_dance/60_12.amc"));
  const MotionClip bvh = load_motion(shared("bvh/cmu_salsa_pair_60_61_trial12/60_12_scaled.bvh"));
  ASSERT_EQ(amc.frame_count, bvh.frame_count);
  EXPECT_DOUBLE_EQ(amc.frame_rate, bvh.frame_rate);
  // ASF bone ends vs BVH joints: lclavicle end = shoulder = lShldr, lhumerus end = elbow =
  // lForeArm, lradius end = wrist = lHand, lhipjoint end = hip = lThigh, lfemur end = knee =
  // lShin, ltibia end = ankle = lFoot.
  struct Pair {
    const char* asf[4];
    const char* bvh[4];
  };
  const Pair angles[] = {
      {{"lhipjoint", "lfemur", "lclavicle", "lhumerus"}, {"lThigh", "lShin", "lShldr", "lForeArm"}},
      {{"rhipjoint", "rfemur", "lhumerus", "lradius"}, {"rThigh", "rShin", "lForeArm", "lHand"}},
      {{"lfemur", "ltibia", "rclavicle", "rhumerus"}, {"lShin", "lFoot", "rShldr", "rForeArm"}},
      {{"lclavicle", "lhumerus", "rclavicle", "rhumerus"},
       {"lShldr", "lForeArm", "rShldr", "rForeArm"}}};
  for (const Pair& p : angles) {
    SCOPED_TRACE(p.asf[1] + std::string(" / ") + p.asf[3]);
    const std::vector<double> a = segment_angle(amc, p.asf);
    const std::vector<double> b = segment_angle(bvh, p.bvh);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_GT(spread(a), 100.0);  // the limbs really move relative to each other
    // The retargeted skeleton's rest pose differs by a near-constant angle; beyond it the two
    // readers agree frame by frame (3-7 degrees). Composing the rotations in the wrong order in
    // either reader makes this ~30 degrees (checked by hand when writing the test).
    const double offset =
        (std::accumulate(a.begin(), a.end(), 0.0) - std::accumulate(b.begin(), b.end(), 0.0)) /
        double(a.size());
    std::vector<double> shifted = b;
    for (double& v : shifted) v += offset;
    EXPECT_LT(std::fabs(offset), 15.0);
    EXPECT_LT(rms_difference(a, shifted), 10.0) << "degrees";
  }
  // The pelvis path: its height and its horizontal speed agree after one scale factor.
  std::vector<double> height_amc, height_bvh, speed_amc, speed_bvh;
  const int root_amc = amc.find_point("root"), root_bvh = bvh.find_point("hip");
  for (int f = 1; f < amc.frame_count; ++f) {
    height_amc.push_back(amc.position(f, root_amc).z());
    height_bvh.push_back(bvh.position(f, root_bvh).z());
    speed_amc.push_back(
        (amc.position(f, root_amc) - amc.position(f - 1, root_amc)).head<2>().norm());
    speed_bvh.push_back(
        (bvh.position(f, root_bvh) - bvh.position(f - 1, root_bvh)).head<2>().norm());
  }
  double num = 0, den = 0;
  for (std::size_t f = 0; f < speed_amc.size(); ++f)
    num += speed_amc[f] * speed_bvh[f], den += speed_bvh[f] * speed_bvh[f];
  const double scale = num / den;
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(scale, 2.0);
  for (double& v : speed_bvh) v *= scale;
  EXPECT_LT(rms_difference(speed_amc, speed_bvh), 0.1 * spread(speed_amc));
  const double mean_amc =
      std::accumulate(height_amc.begin(), height_amc.end(), 0.0) / double(height_amc.size());
  const double mean_bvh =
      std::accumulate(height_bvh.begin(), height_bvh.end(), 0.0) / double(height_bvh.size());
  for (double& v : height_amc) v -= mean_amc;
  for (double& v : height_bvh) v = (v - mean_bvh) * scale;
  EXPECT_LT(rms_difference(height_amc, height_bvh), 0.15 * spread(height_amc));
}

TEST(AsfAmc, BadInputGivesOneClearError) {
  const std::string asf = test::temp_path("77.asf"), amc = test::temp_path("77_01.amc");
  const std::string skeleton =
      ":units\n  length 0.45\n  angle deg\n:root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n"
      "  position 0 0 0\n  orientation 0 0 0\n:bonedata\n  begin\n    id 1\n    name a\n"
      "    direction 0 1 0\n    length 2\n    axis 0 0 0 XYZ\n    dof rx\n  end\n"
      ":hierarchy\n  begin\n    root a\n  end\n";
  std::ofstream(asf) << skeleton;
  std::ofstream(amc) << ":DEGREES\n1\nroot 0 0 0 0 0 0\na 90\n";
  const MotionClip ok = load_motion(amc);
  EXPECT_EQ(ok.frame_count, 1);
  const std::string bad_motion[] = {":DEGREES\n1\nroot 0 0 0 0 0 0\nb 90\n",
                                    ":DEGREES\n1\nroot 0 0 0 0 nan 0\n", ":DEGREES\n1\nroot 0 0\n",
                                    ":DEGREES\n", "root 0 0 0 0 0 0\n",
                                    // bare frame numbers: more frames than values could fit
                                    ":DEGREES\n" + [] {
                                      std::string many;
                                      for (int f = 1; f < 3000; ++f) many += "1\n";
                                      return many;
                                    }()};
  for (const std::string& text : bad_motion) {
    std::ofstream(amc) << text;
    EXPECT_THROW(load_motion(amc), FileError) << text;
  }
  std::ofstream(amc) << ":DEGREES\n1\nroot 0 0 0 0 0 0\na 90\n";
  std::string cyclic = skeleton;
  cyclic.replace(cyclic.find("root a"), 6, "a a");
  std::ofstream(asf) << cyclic;
  EXPECT_THROW(load_motion(amc), FileError);
  std::remove(asf.c_str());
  std::remove(amc.c_str());
}

}  // namespace
}  // namespace kp
