#include "analysis/motion_rhythm.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "motion/body_model.h"
#include "motion/motion_processing.h"
#include "speed_curve_builder.h"
#include "synth/performance_synth.h"

namespace kp {
namespace {

using test::SpeedCurveBuilder;

// Every part stops on a 0.6 s pulse starting at 0.45 s; the hands also on half of the
// off-beats' neighbours, so the pulse is not the only periodicity.
SpeedCurveBuilder pulsed(double period, double first, double duration, double fps) {
  SpeedCurveBuilder b(duration, fps);
  std::vector<double> stops;
  for (double t = first; t < duration - 0.1; t += period) stops.push_back(t);
  b.stops(Part::LeftHand, stops, 0.4).stops(Part::RightHand, stops, 0.3);
  b.stops(Part::Com, stops, 0.08).stops(Part::LeftFoot, stops, 0.1);
  b.noise(0.005, 5);
  return b;
}

TEST(MotionRhythm, PeriodAndBeatsFromTheStops) {
  for (double fps : {100.0, 120.0, 200.0}) {
    const auto b = pulsed(0.6, 0.45, 30.0, fps);
    const SpeedScale scale = speed_scale(b.curves(), 95);
    const BeatTrack beats = beats_from_motion(b.curves(), scale, 60, 200);
    EXPECT_NEAR(beats.period_s, 0.6, 0.01) << fps;
    ASSERT_GT(beats.times_s.size(), 40u);
    int on_stop = 0;
    for (double t : beats.times_s) {
      const double k = std::round((t - 0.45) / 0.6);
      on_stop += std::fabs(t - (0.45 + 0.6 * k)) < 0.03;
    }
    EXPECT_GE(on_stop, int(beats.times_s.size()) - 2) << fps;
    EXPECT_EQ(beats.local_period_s.size(), beats.times_s.size());
    // The candidates the UI can offer: 100 BPM among them, every one within the range.
    ASSERT_FALSE(beats.tempo_candidates.empty()) << fps;
    bool found = false;
    for (const TempoCandidate& c : beats.tempo_candidates) {
      EXPECT_GE(c.bpm, 60.0);
      EXPECT_LE(c.bpm, 200.0);
      EXPECT_GT(c.support, 0.0);
      EXPECT_LE(c.support, 1.0);
      found = found || std::fabs(c.bpm - 100.0) < 2.0;
    }
    EXPECT_TRUE(found) << fps;
  }
}

TEST(MotionRhythm, NoPulseNoBeats) {
  SpeedCurveBuilder b(20.0, 120.0);
  b.constant(Part::LeftHand, 0.0, 20.0, 0.5).constant(Part::Com, 0.0, 20.0, 0.2);
  const BeatTrack beats = beats_from_motion(b.curves(), speed_scale(b.curves(), 95), 60, 200);
  EXPECT_TRUE(beats.times_s.empty());
}

TEST(MotionRhythm, TypedTempoTakesItsPhaseFromTheStillness) {
  const auto b = pulsed(0.6, 0.45, 20.0, 120.0);
  const SpeedScale scale = speed_scale(b.curves(), 95);
  const StillnessCurve still = stillness_curve(b.curves(), scale);
  const BeatTrack typed = beats_from_tempo(100.0, std::nullopt, 0.0, 20.0, &still);
  ASSERT_FALSE(typed.times_s.empty());
  EXPECT_NEAR(typed.period_s, 0.6, 1e-12);
  EXPECT_NEAR(std::remainder(typed.times_s[0] - 0.45, 0.6), 0.0, 0.03);
  EXPECT_GE(typed.times_s[0], 0.0);
  EXPECT_LT(typed.times_s[0], 0.6);
  const BeatTrack given = beats_from_tempo(100.0, 2.0, 0.0, 20.0, &still);
  EXPECT_NEAR(given.times_s[0], 0.2, 1e-9);  // the grid through 2.0 s, continued backwards
  EXPECT_TRUE(beats_from_tempo(0.0, std::nullopt, 0.0, 20.0).times_s.empty());
}

// What a session file can hold but no recording has: refused, or a grid like any other, never a
// loop that fills the memory.
TEST(MotionRhythm, TypedTempoOfNoRecordingIsRefused) {
  EXPECT_THROW(beats_from_tempo(1e300, std::nullopt, 0.0, 20.0), std::invalid_argument);
  EXPECT_THROW(beats_from_tempo(120.0, std::nullopt, 0.0, 1e12), std::invalid_argument);
  const BeatTrack far = beats_from_tempo(100.0, 1e300, 0.0, 20.0);
  ASSERT_GE(far.times_s.size(), 33u);
  EXPECT_GE(far.times_s[0], 0.0);
  EXPECT_LT(far.times_s[0], 0.6);
  EXPECT_NEAR(far.times_s[1] - far.times_s[0], 0.6, 1e-9);
  const BeatTrack slow = beats_from_tempo(1e-300, std::nullopt, 0.0, 20.0);
  EXPECT_EQ(slow.times_s.size(), 1u);
}

}  // namespace
}  // namespace kp

namespace kp {
namespace {

// A generated performance (`keypose synth`'s generator, seeds below 1000 as all tests use): key
// poses on every second to fourth beat, each part's stop within ±2.5 × 15 ms of its beat, sloppy
// arms, off-beat hand pauses, walking decoys, marker noise and gaps. Its speeds and true beats.
struct KnownDance {
  SpeedCurves speeds;
  std::vector<double> beats, keyposes;  // motion clock
};

KnownDance known_dance(uint64_t seed, double bpm, std::optional<double> accelerate_to, double fps,
                       const std::string& tempo_map = "", double duration = 40.0) {
  synth::SynthSettings s;
  s.seed = seed;
  s.duration_s = duration;
  s.tempo_map = tempo_map;
  s.bpm = bpm;
  s.accelerate_to_bpm = accelerate_to;
  s.fps = fps;
  s.intro_s = 1.5;
  s.noise_mm = 0.5;
  s.gaps = 3;
  s.dance.jitter_s = 0.015;
  s.dance.decoys = 2;
  const synth::Performance p = synth::synthesize_performance(s);
  KnownDance d;
  d.speeds = process_motion(p.markers, BodyModel::detect(p.markers), {}).speeds;
  d.beats = p.beats_s;
  for (const auto& k : p.dance.key_poses) d.keyposes.push_back(p.motion_time(k.time_s));
  return d;
}

double median_interval(const std::vector<double>& t) {
  std::vector<double> d;
  for (std::size_t i = 1; i < t.size(); ++i) d.push_back(t[i] - t[i - 1]);
  std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
  return d.empty() ? 0.0 : d[d.size() / 2];
}

// Share of the true beats from the first key pose to the last with an estimated beat within
// `tolerance` of their period (0.1: the rule's window).
double beats_found(const KnownDance& d, const std::vector<double>& estimated, double tolerance) {
  int n = 0, found = 0;
  for (std::size_t i = 0; i + 1 < d.beats.size(); ++i) {
    if (d.beats[i] < d.keyposes.front() - 1e-9 || d.beats[i] > d.keyposes.back() + 1e-9) continue;
    const double period = d.beats[i + 1] - d.beats[i];
    ++n;
    for (double e : estimated)
      if (std::fabs(e - d.beats[i]) <= tolerance * period) {
        ++found;
        break;
      }
  }
  return n ? double(found) / n : 0.0;
}

BeatTrack motion_beats(const KnownDance& d) {
  return beats_from_motion(d.speeds, speed_scale(d.speeds, 95), 60, 200);
}

TEST(MotionRhythm, TempoOfAGeneratedDanceAtConstantTempo) {
  const double fps[] = {100.0, 120.0, 150.0, 200.0};
  int i = 0;
  for (double bpm : {70.0, 84.0, 100.0, 118.0, 140.0}) {
    const double rate = fps[i % 4];
    const KnownDance d = known_dance(700 + uint64_t(i++), bpm, std::nullopt, rate);
    const BeatTrack beats = motion_beats(d);
    ASSERT_GT(beats.times_s.size(), 10u) << bpm;
    EXPECT_NEAR(beats.bpm / bpm, 1.0, 0.02) << bpm << " BPM at " << rate << " fps: " << beats.bpm;
    EXPECT_GE(beats_found(d, beats.times_s, 0.1), 0.9) << bpm << " BPM at " << rate << " fps";
  }
}

TEST(MotionRhythm, FollowsAnAccelerando) {
  int i = 0;
  for (auto [from, to] : {std::pair{70.0, 80.5}, std::pair{95.0, 109.0}, std::pair{120.0, 138.0}}) {
    const double rate = i == 1 ? 200.0 : 120.0;
    const KnownDance d = known_dance(720 + uint64_t(i++), from, to, rate);
    const BeatTrack beats = motion_beats(d);
    ASSERT_GT(beats.times_s.size(), 10u) << from;
    EXPECT_NEAR(beats.period_s / median_interval(d.beats), 1.0, 0.03) << from << " -> " << to;
    EXPECT_GE(beats_found(d, beats.times_s, 0.1), 0.85) << from << " -> " << to;
    // The local period follows: near the start and near the end within 5 % of the truth's.
    ASSERT_EQ(beats.local_period_s.size(), beats.times_s.size());
    for (double at : {8.0, 34.0}) {
      const auto e =
          std::lower_bound(beats.times_s.begin(), beats.times_s.end(), at) - beats.times_s.begin();
      const auto t = std::lower_bound(d.beats.begin(), d.beats.end(), at) - d.beats.begin();
      ASSERT_LT(std::size_t(e), beats.times_s.size());
      ASSERT_LT(std::size_t(t) + 1, d.beats.size());
      EXPECT_NEAR(beats.local_period_s[std::size_t(e)] /
                      (d.beats[std::size_t(t) + 1] - d.beats[std::size_t(t)]),
                  1.0, 0.05)
          << from << " -> " << to << " at " << at << " s";
    }
  }
}

// A tempo step (90 to 110 BPM within 2 s, `keypose synth --tempo-map`): the local period is each
// side's, away from the step, and the key poses' beats are found on both sides.
TEST(MotionRhythm, FollowsATempoStep) {
  const KnownDance d =
      known_dance(733, 90.0, std::nullopt, 150.0, "0:90,20:90,22:110,45:110", 45.0);
  const BeatTrack beats = motion_beats(d);
  ASSERT_GT(beats.times_s.size(), 20u);
  for (auto [at, bpm] : {std::pair{10.0, 90.0}, std::pair{32.0, 110.0}}) {
    const auto e =
        std::lower_bound(beats.times_s.begin(), beats.times_s.end(), at) - beats.times_s.begin();
    ASSERT_LT(std::size_t(e), beats.times_s.size());
    EXPECT_NEAR(beats.local_period_s[std::size_t(e)] * bpm / 60.0, 1.0, 0.04) << at << " s";
  }
  EXPECT_GE(beats_found(d, beats.times_s, 0.1), 0.85);
}

}  // namespace
}  // namespace kp
