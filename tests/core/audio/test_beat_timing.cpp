// Absolute beat timing on synthesized tracks with known beats, at the four rates the project
// meets (22.05, 32, 44.1, 48 kHz), in both modes.
#include <gtest/gtest.h>

#include <cmath>

#include "audio/audio_analysis.h"
#include "synthetic_music.h"

namespace {

using kp::BeatTrackerParams;
using kp::testing::PieceSpec;

struct Match {
  int matched = 0;
  double mean_error_s = 0.0;
  double max_abs_error_s = 0.0;
};

// Pairs every true beat with the nearest estimate within 70 ms.
Match match(const std::vector<double>& truth, const std::vector<double>& estimate) {
  Match m;
  for (double b : truth) {
    double best = 1e9;
    for (double e : estimate)
      if (std::abs(e - b) < std::abs(best)) best = e - b;
    if (std::abs(best) > 0.07) continue;
    ++m.matched;
    m.mean_error_s += best;
    m.max_abs_error_s = std::max(m.max_abs_error_s, std::abs(best));
  }
  if (m.matched) m.mean_error_s /= m.matched;
  return m;
}

class BeatTiming : public ::testing::TestWithParam<double> {};

TEST_P(BeatTiming, ClicksAreFoundWhereTheyAreInBothModes) {
  PieceSpec s = kp::testing::piece_spec(GetParam(), 97.0, 97.0, false, 0.0, 1.013, 1, 20.0);
  s.clicks_only = true;
  const auto piece = kp::testing::make_piece(s);
  for (auto mode : {BeatTrackerParams::Mode::Paper, BeatTrackerParams::Mode::Default}) {
    BeatTrackerParams p;
    p.mode = mode;
    const kp::AudioAnalysis a = kp::analyze_audio(piece.audio, p);
    const Match m = match(piece.beats, a.beats.times_s);
    EXPECT_EQ(m.matched, int(piece.beats.size())) << "mode " << int(mode);
    // Paper mode has only the onset function's resolution: a hop is 11.6 ms at 22.05 kHz, and
    // a click's D(t) peak lands 0.5 to 1 hop early before the fixed 3/8-hop correction. The
    // default mode places beats on the waveform.
    const double limit = mode == BeatTrackerParams::Mode::Paper ? 0.008 : 0.0015;
    EXPECT_LT(m.max_abs_error_s, limit) << "mode " << int(mode);
    EXPECT_NEAR(a.beats.bpm, 97.0, 0.97) << "mode " << int(mode);
  }
}

TEST_P(BeatTiming, PluckedNotesWithAndWithoutDrumsAreOnTime) {
  for (bool drums : {false, true}) {
    const PieceSpec s = kp::testing::piece_spec(GetParam(), 112.0, 112.0, drums, 0.0, 0.0, 7, 20.0);
    const auto piece = kp::testing::make_piece(s);
    const kp::AudioAnalysis a = kp::analyze_audio(piece.audio, {});
    const Match m = match(piece.beats, a.beats.times_s);
    EXPECT_EQ(m.matched, int(piece.beats.size())) << "drums " << drums;
    EXPECT_EQ(a.beats.times_s.size(), piece.beats.size()) << "drums " << drums;
    EXPECT_LT(std::abs(m.mean_error_s), 0.002) << "drums " << drums;
    EXPECT_LT(m.max_abs_error_s, 0.005) << "drums " << drums;
    ASSERT_EQ(a.beats.confidence.size(), a.beats.times_s.size());
    ASSERT_EQ(a.beats.local_period_s.size(), a.beats.times_s.size());
  }
}

INSTANTIATE_TEST_SUITE_P(Rates, BeatTiming, ::testing::Values(22050.0, 32000.0, 44100.0, 48000.0));

}  // namespace
