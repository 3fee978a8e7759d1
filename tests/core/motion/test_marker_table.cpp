// CSV/TSV marker tables: the MoCap Toolbox dance recordings and hand-written tables in the
// Qualisys and Vicon header styles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "common/file_error.h"
#include "motion/motion_file.h"
#include "motion_test_data.h"

#include "shared_data.h"

namespace kp {
namespace {

using test::shared;

// Period of the head's vertical bounce: the lag, between 0.3 and 0.8 s, of the largest
// autocorrelation of the head's mean-removed height (mean of the four head markers), refined
// between frames by a parabola through the peak and its neighbours.
double head_vertical_period(const MotionClip& clip) {
  const int ids[4] = {clip.find_point("Head_FL"), clip.find_point("Head_FR"),
                      clip.find_point("Head_BL"), clip.find_point("Head_BR")};
  const int n = clip.frame_count;
  std::vector<double> z(std::size_t(n), 0.0);
  for (int f = 0; f < n; ++f)
    for (int id : ids) z[std::size_t(f)] += clip.position(f, id).z() / 4.0;
  double mean = 0;
  for (double v : z) mean += v / n;
  for (double& v : z) v -= mean;
  auto r = [&](int lag) {
    double s = 0;
    for (std::size_t i = 0; i + std::size_t(lag) < z.size(); ++i)
      s += z[i] * z[i + std::size_t(lag)];
    return s;
  };
  int best = int(0.3 * clip.frame_rate);
  for (int lag = best; lag <= int(0.8 * clip.frame_rate); ++lag)
    if (r(lag) > r(best)) best = lag;
  const double a = r(best - 1), b = r(best), c = r(best + 1);
  return (best + 0.5 * (a - c) / (a - 2 * b + c)) / clip.frame_rate;
}

TEST(MarkerTable, MocapToolboxDancesReadWithStatedRateAndUnits) {
  KP_REQUIRE_SHARED_DATA();
  for (const char* name : {"dance1_markers_mm.csv", "dance2_markers_mm.csv"}) {
    SCOPED_TRACE(name);
    MotionFileInfo info;
    const MotionClip clip = load_motion(shared(std::string("markers_csv/") + name), {}, &info);
    EXPECT_EQ(clip.point_count(), 28);
    EXPECT_EQ(clip.frame_count, 1500);
    EXPECT_DOUBLE_EQ(clip.frame_rate, 60.0);
    EXPECT_TRUE(info.frame_rate_stated);
    EXPECT_TRUE(info.units_stated);
    EXPECT_EQ(info.units_label, "mm");
    EXPECT_EQ(info.up_axis, "z");
    EXPECT_EQ(clip.point_names.front(), "Head_FL");
    EXPECT_EQ(clip.point_names.back(), "BigToe_R");
    // SOURCE.md: MoCap Toolbox's demo states 0.51 s for dance2; autocorrelation gives 0.500 s
    // (dance1) and 0.517 s (dance2).
    const double period = head_vertical_period(clip);
    RecordProperty(std::string(name) + "_period_s", std::to_string(period));
    std::printf("%s head vertical period %.3f s\n", name, period);
    EXPECT_GE(period, 0.49);
    EXPECT_LE(period, 0.53);
  }
}

TEST(MarkerTable, QualisysStyleTsvWithTimeColumnAndGaps) {
  const std::string path = test::temp_path("qualisys.tsv");
  test::write_text(path,
                   "Frame\tTime\tLFHD X\tLFHD Y\tLFHD Z\tLTOE X\tLTOE Y\tLTOE Z\n"
                   "1\t0.000\t10\t20\t1700\t110\t20\t50\n"
                   "2\t0.010\t11\t20\t1701\t\t\t\n"
                   "3\t0.020\t12\t20\t1702\tNaN\tNaN\tNaN\n"
                   "4\t0.030\t13\t20\t1703\t113\t20\t50\n");
  MotionFileInfo info;
  const MotionClip clip = load_motion(path, {}, &info);
  ASSERT_EQ(clip.point_count(), 2);
  EXPECT_EQ(clip.point_names[1], "LTOE");
  EXPECT_EQ(clip.frame_count, 4);
  EXPECT_DOUBLE_EQ(clip.frame_rate, 100.0);  // from the time column
  EXPECT_FALSE(clip.valid(1, 1));
  EXPECT_FALSE(clip.valid(2, 1));
  EXPECT_TRUE(clip.valid(3, 1));
  EXPECT_NEAR(clip.position(3, 0).z(), 1.703, 1e-6);  // mm guessed from a 1.7 m extent
  EXPECT_FALSE(info.units_stated);
}

TEST(MarkerTable, QualisysHeaderBlockAndViconTrajectoryBlock) {
  const std::string q = test::temp_path("block.tsv");
  test::write_text(q,
                   "NO_OF_FRAMES\t2\nFREQUENCY\t200\nMARKER_NAMES\tA\tB\n"
                   "1\t2\t1500\t4\t5\t100\n1\t2\t1501\t4\t5\t101\n");
  const MotionClip a = load_motion(q);
  ASSERT_EQ(a.point_count(), 2);
  EXPECT_DOUBLE_EQ(a.frame_rate, 200.0);
  EXPECT_EQ(a.frame_count, 2);
  EXPECT_NEAR(a.position(1, 0).z(), 1.501, 1e-6);

  const std::string v = test::temp_path("vicon.csv");
  test::write_text(v,
                   "Trajectories\n100\n,,Sub:LFHD,,,Sub:LANK,,\nFrame,Sub Frame,X,Y,Z,X,Y,Z\n"
                   ",,mm,mm,mm,mm,mm,mm\n1,0,1,2,1600,3,4,80\n2,0,1,2,1601,,,\n\nModel Outputs\n");
  MotionFileInfo info;
  const MotionClip b = load_motion(v, {}, &info);
  ASSERT_EQ(b.point_count(), 2);
  EXPECT_EQ(b.point_names[0], "Sub:LFHD");
  EXPECT_EQ(b.frame_count, 2);
  EXPECT_DOUBLE_EQ(b.frame_rate, 100.0);
  EXPECT_FALSE(b.valid(1, 1));
}

TEST(MarkerTable, OverridesReplaceWhatWasDetected) {
  KP_REQUIRE_SHARED_DATA();
  MotionLoadOptions options;
  options.frame_rate = 50.0;
  options.units_to_metres = 0.01;
  options.up_axis = "y";
  MotionFileInfo info;
  const MotionClip clip = load_motion(shared("markers_csv/dance1_markers_mm.csv"), options, &info);
  EXPECT_DOUBLE_EQ(clip.frame_rate, 50.0);
  EXPECT_TRUE(info.frame_rate_overridden && info.units_overridden && info.up_axis_overridden);
  const MotionClip plain = load_motion(shared("markers_csv/dance1_markers_mm.csv"));
  // y-up: file (x, y, z) -> (x, -z, y); cm instead of mm: 10x larger.
  EXPECT_NEAR(clip.position(0, 0).y(), -plain.position(0, 0).z() * 10, 1e-3);
}

TEST(MarkerTable, BadInputGivesOneClearError) {
  const std::string path = test::temp_path("bad.csv");
  const std::string cases[] = {"",
                               "just,some,words\n1,2,3\n",
                               "a_x,a_y,a_z\n",
                               "# 60 Hz\na_x,a_y,a_z\n1,2,abc\n",
                               "# 60 Hz\na_x,a_y,a_z\n1,inf,3\n",
                               "# 60 Hz\na_x,a_y,a_z\n1,2\n"};  // short row
  for (const std::string& text : cases)
    test::expect_file_error(path, text, [](const std::string& p) { load_motion(p); });
  test::write_text(path, "a_x,a_y,a_z\n1,2,1500\n");  // no rate anywhere
  EXPECT_THROW(load_motion(path), FileError);
  MotionLoadOptions with_rate;
  with_rate.frame_rate = 60;
  EXPECT_EQ(load_motion(path, with_rate).frame_count, 1);
}

}  // namespace
}  // namespace kp
