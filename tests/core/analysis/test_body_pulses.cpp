// The body's pulses besides its stops (analysis/body_pulses.h): the bounce of real dancers with a
// known vertical period, an arms-only dance that must not count as one, and the beats of a
// generated dancer who seldom stops, read with and without them.
#include "analysis/body_pulses.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "analysis/motion_rhythm.h"
#include "motion/body_model.h"
#include "motion/motion_file.h"
#include "shared_data.h"
#include "synth/harder_sets.h"
#include "synth/performance_synth.h"

namespace kp {
namespace {

ProcessedMotion processed(const std::string& relative) {
  const MotionClip clip = load_motion(std::string(KP_SHARED_DATA_DIR) + "/" + relative);
  return process_motion(clip, BodyModel::detect(clip), {});
}

const BodyPulse* find(const std::vector<BodyPulse>& pulses, BodyRhythm rhythm) {
  for (const BodyPulse& p : pulses)
    if (p.rhythm == rhythm) return &p;
  return nullptr;
}

// MoCap Toolbox dance1 and dance2 (markers_csv/SOURCE.md): the toolbox's own demo gives dance2's
// head a vertical period of 0.51 s; an autocorrelation of dance1's gives 0.500 s. The CoM bounces
// with the head.
TEST(BodyPulses, TheBounceOfRealDancersHasTheirKnownPeriod) {
  KP_REQUIRE_SHARED_DATA();
  for (auto [file, period] : {std::pair{"markers_csv/dance1_markers_mm.csv", 0.500},
                              std::pair{"markers_csv/dance2_markers_mm.csv", 0.51}}) {
    const ProcessedMotion m = processed(file);
    const std::vector<BodyPulse> pulses = body_pulses(m, 60, 200);
    const BodyPulse* bounce = find(pulses, BodyRhythm::Bounce);
    ASSERT_NE(bounce, nullptr) << file;
    EXPECT_GE(bounce->periodicity, 0.6) << file;
    EXPECT_EQ(body_pulse_weight(bounce->periodicity), 1.0) << file;
    EXPECT_NEAR(60.0 / bounce->bpm, period, 0.05 * period) << file << ": " << bounce->bpm;
    ASSERT_EQ(bounce->values.size(),
              stillness_curve(m.speeds, speed_scale(m.speeds, 95)).values.size());
  }
}

// CMU 143_35, the Macarena: danced in place with the arms; the body hardly bounces, so its height
// must add nothing to the rhythm.
TEST(BodyPulses, AnArmsOnlyDanceHasNoBounce) {
  KP_REQUIRE_SHARED_DATA();
  const std::vector<BodyPulse> pulses =
      body_pulses(processed("asf_amc/cmu_dance/143_35.amc"), 60, 200);
  const BodyPulse* bounce = find(pulses, BodyRhythm::Bounce);
  ASSERT_NE(bounce, nullptr);
  EXPECT_EQ(body_pulse_weight(bounce->periodicity), 0.0) << bounce->periodicity;
}

// A generated dancer who stops once in 32 beats (synth::seldom_stopping_set, development seeds):
// the bounce's tempo is the truth's, and the beats read from the motion with the body's pulses
// find more of the true beats than from the stops alone.
TEST(BodyPulses, CarryTheBeatsOfADancerWhoSeldomStops) {
  const auto set = synth::seldom_stopping_set(4, synth::kSeldomStopDevSeed, 40.0);
  int more = 0;
  for (const synth::SynthSettings& s : set) {
    const synth::Performance p = synth::synthesize_performance(s);
    const ProcessedMotion m = process_motion(p.markers, BodyModel::detect(p.markers), {});
    const SpeedScale scale = speed_scale(m.speeds, 95);
    const std::vector<BodyPulse> pulses = body_pulses(m, 60, 200);
    const BodyPulse* bounce = find(pulses, BodyRhythm::Bounce);
    ASSERT_NE(bounce, nullptr) << s.seed;
    EXPECT_GT(body_pulse_weight(bounce->periodicity), 0.0) << s.seed;
    EXPECT_NEAR(bounce->bpm / s.bpm, 1.0, 0.04) << s.seed;
    // Share of the true beats (beats_s: motion clock) after the intro with a beat within a tenth of
    // the period.
    const auto found = [&](const BeatTrack& beats) {
      int n = 0, hit = 0;
      for (double t : p.beats_s) {
        if (t < 4.0 || t > s.duration_s - 2.0) continue;
        ++n;
        for (double e : beats.times_s)
          if (std::fabs(e - t) <= 0.1 * 60.0 / s.bpm) {
            ++hit;
            break;
          }
      }
      return n ? double(hit) / n : 0.0;
    };
    const double with = found(beats_from_motion(m.speeds, scale, 60, 200, pulses));
    const double without = found(beats_from_motion(m.speeds, scale, 60, 200));
    EXPECT_GE(with, 0.95) << s.seed;
    more += with > without;
    EXPECT_GE(with, without - 0.02) << s.seed;
  }
  EXPECT_GE(more, 2);
}

}  // namespace
}  // namespace kp
