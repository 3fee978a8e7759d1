// Tempo and phase from taps (analysis/tap_tempo.h).
#include "analysis/tap_tempo.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/file_error.h"

namespace kp {
namespace {

TEST(TapTempo, SloppyTapsWithASkippedAndAnExtraOneGiveTheGrid) {
  // 96 BPM from 2.0 s, taps +-15 ms off, beat 4 not tapped, an accidental tap at 5.3 s.
  const double p = 60.0 / 96.0;
  std::vector<double> taps;
  const double error[] = {0.01, -0.015, 0.005, 0, -0.01, 0.012, -0.004, 0.008, -0.012, 0.0};
  for (int k = 0; k < 10; ++k)
    if (k != 4) taps.push_back(2.0 + k * p + error[k]);
  taps.push_back(5.3);
  const auto t = tempo_from_taps(taps);
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->bpm, 96.0, 0.5);
  EXPECT_NEAR(t->first_beat_s, 2.0, 0.015);
  EXPECT_EQ(t->taps_used, 9);
}

TEST(TapTempo, TooFewOrAbsurdTapsGiveNothing) {
  EXPECT_FALSE(tempo_from_taps({1.0, 1.5}));
  EXPECT_FALSE(tempo_from_taps({1.0, 1.01, 1.02, 1.03}));  // a key held down
  EXPECT_FALSE(tempo_from_taps({1.0, 4.0, 7.0, 10.0}));    // 20 BPM
}

TEST(TapTempo, TapFileReadsTimesAndAudacityLabelsAndNamesABadLine) {
  const auto dir = std::filesystem::temp_directory_path() / "kp_tap_tempo_test";
  std::filesystem::create_directories(dir);
  const std::string good = (dir / "taps.txt").string();
  std::ofstream(good) << "# taps\n1.0\n1.5\t1.5\tbeat\n\n2.0 # third\n";
  EXPECT_EQ(read_tap_times(good), (std::vector<double>{1.0, 1.5, 2.0}));
  const std::string bad = (dir / "bad.txt").string();
  std::ofstream(bad) << "1.0\nabc\n";
  try {
    read_tap_times(bad);
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_EQ(e.position(), "line 2");
  }
  EXPECT_THROW(read_tap_times((dir / "missing.txt").string()), FileError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kp
