// Two performances compared: one choreography danced by two bodies (tuning seeds, never the
// held-out ones). The beats align by index when the tempos match and by DTW when they differ;
// A's key poses are found in B; the measured lag is the truth's timing error; the limb
// differences are small where the second dancer is on time and the comparison exports.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "analysis/performance_comparison.h"
#include "analysis/pipeline.h"
#include "synth/structure_set.h"

namespace kp {
namespace {

struct Analysed {
  synth::Performance truth;
  std::shared_ptr<AnalysisPipeline> pipeline = std::make_shared<AnalysisPipeline>();
  std::shared_ptr<BodyModel> body;

  PerformanceView view() const {
    PerformanceView v;
    v.motion = pipeline->processed_motion();
    v.body = body.get();
    v.beats = &pipeline->result().beats;
    for (const auto& k : pipeline->result().keyposes) v.key_poses_s.push_back(k.time_s);
    return v;
  }
};

Analysed analysed(const synth::SynthSettings& s) {
  Analysed a;
  a.truth = synth::synthesize_performance(s);
  AnalysisInputs in;
  in.audio = std::make_shared<AudioBuffer>(a.truth.music);
  auto clip = std::make_shared<MotionClip>(a.truth.markers);
  a.body = std::make_shared<BodyModel>(BodyModel::detect(*clip));
  in.motion = clip;
  in.body = a.body;
  a.pipeline->set_inputs(in);
  a.pipeline->run();
  return a;
}

TEST(PerformanceComparison, TheSecondDancersKeyPosesAndTimingErrorsAreFound) {
  const auto [sa, sb] = synth::comparison_set(1, 602, 40.0).front();
  const Analysed a = analysed(sa), b = analysed(sb);
  const PerformanceComparison c = compare_performances(a.view(), b.view());
  EXPECT_EQ(c.alignment.method, "index");
  EXPECT_EQ(c.alignment.shift, 0);
  EXPECT_NEAR(c.b_scale, 1.0 / 1.08, 0.03);
  const double frame = 1.0 / sa.fps;
  int truths = 0, hits = 0, timed = 0;
  for (std::size_t k = 0; k < a.truth.dance.key_poses.size(); ++k) {
    const double t = a.truth.motion_time(a.truth.dance.key_poses[k].time_s);
    ++truths;
    for (const KeyPoseMatch& m : c.key_poses) {
      if (std::abs(m.a_time_s - t) > 0.1) continue;
      if (m.b_time_s && std::abs(*m.b_time_s - t) < 0.1) ++hits;
      if (m.lag_s && std::abs(*m.lag_s - b.truth.timing_errors_s[k]) <= 1.5 * frame) ++timed;
      if (m.lag_s && m.lag_beats) {
        EXPECT_NEAR(*m.lag_beats * 60.0 / sa.bpm, *m.lag_s, 1e-3);
      }
    }
  }
  EXPECT_GE(hits, truths - 2);
  EXPECT_GE(timed, hits - 1);
  ASSERT_FALSE(c.differences.empty());
  EXPECT_EQ(c.b_time(c.differences.front().a_time_s), c.differences.front().b_time_s);
  // The exports: one CSV row a key pose (and a header), JSON with every part.
  const std::string csv = key_pose_matches_csv(c);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), std::ptrdiff_t(c.key_poses.size() + 1));
  const std::string diff = limb_differences_csv(c);
  EXPECT_EQ(std::count(diff.begin(), diff.end(), '\n'), std::ptrdiff_t(c.differences.size() + 1));
  const nlohmann::json j = comparison_to_json(c);
  EXPECT_EQ(j["schema"], kComparisonSchema);
  EXPECT_EQ(j["summary"]["hits"], c.hits);
  EXPECT_EQ(j["differences_m"]["left_hand"].size(), c.differences.size());
}

TEST(PerformanceComparison, TheSameDancerAgainstHerselfDiffersNowhere) {
  const auto [sa, sb] = synth::comparison_set(1, 603, 20.0).front();
  const Analysed a = analysed(sa);
  const PerformanceComparison c = compare_performances(a.view(), a.view());
  EXPECT_EQ(c.hits, int(c.key_poses.size()));
  for (const KeyPoseMatch& m : c.key_poses) {
    if (m.lag_s) {
      EXPECT_NEAR(*m.lag_s, 0.0, 1e-9);
    }
  }
  for (const LimbDifferenceSample& s : c.differences) {
    for (float v : s.metres) {
      if (!std::isnan(v)) {
        EXPECT_LT(v, 1e-4);
      }
    }
  }
}

TEST(PerformanceComparison, DifferentTemposAlignByDynamicTimeWarping) {
  synth::SynthSettings sa = synth::phrase_set(1, 604, synth::PhraseSetKind::Steady, 40.0).front();
  sa.bpm = 96.0;
  synth::SynthSettings sb = sa;
  sb.bpm = 110.0;  // the same phrases danced faster (the library is drawn first)
  const Analysed a = analysed(sa), b = analysed(sb);
  const PerformanceComparison c = compare_performances(a.view(), b.view());
  EXPECT_EQ(c.alignment.method, "dtw");
  EXPECT_NEAR(c.alignment.tempo_ratio, 96.0 / 110.0, 0.02);
  // Beat i of A dances what beat i of B does (until the two orders of phrases part at the end).
  int same = 0, total = 0;
  for (const auto& [i, j] : c.alignment.pairs)
    if (i < 30)
      ++total, same += (i - a.truth.dance.key_poses.front().beat_index ==
                        j - b.truth.dance.key_poses.front().beat_index);
  EXPECT_GE(same, total * 8 / 10);
}

TEST(PerformanceComparison, NeedsMotionAndBeats) {
  EXPECT_THROW(compare_performances({}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace kp
