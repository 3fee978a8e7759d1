// The primitive classes on generated phrase performances (tuning seeds, never the held-out
// ones): repeated movements share a class, mirrored repeats are marked, and the structure does
// not change when the whole capture is moved and turned on the stage; the features' mirror is an
// involution and the thresholds come from the parameter table.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include <Eigen/Geometry>

#include "analysis/analysis_json.h"
#include "analysis/pipeline.h"
#include "analysis/primitive_classes.h"
#include "eval/structure_metrics.h"
#include "motion/body_model.h"
#include "synth/structure_set.h"

namespace kp {
namespace {

struct Case {
  synth::Performance truth;
  AnalysisResult result;
};

Case analysed(const synth::SynthSettings& s, const MotionClip* moved = nullptr) {
  Case c{synth::synthesize_performance(s), {}};
  AnalysisInputs in;
  in.audio = std::make_shared<AudioBuffer>(c.truth.music);
  in.motion = std::make_shared<MotionClip>(moved ? *moved : c.truth.markers);
  c.result = analyze(in, Parameters());
  return c;
}

StructureScore score(const Case& c) {
  std::vector<LabelledPrimitive> truth, found;
  for (const auto& q : c.truth.primitives)
    truth.push_back({c.truth.motion_time(q.start_s), q.label[0] - 'A', q.mirrored});
  for (const auto& o : c.result.structure.occurrences)
    found.push_back({o.start_s, o.class_index, o.mirrored});
  const double period =
      (c.truth.beats_s.back() - c.truth.beats_s.front()) / double(c.truth.beats_s.size() - 1);
  return score_structure(truth, found, 0.25 * period);
}

TEST(PrimitiveClasses, RepeatedPhrasesAreFoundWithTheirMirrors) {
  const Case c = analysed(synth::phrase_set(1, 504, synth::PhraseSetKind::Steady, 45.0).front());
  const StructureScore s = score(c);
  EXPECT_GE(s.matched, s.true_primitives - 1);
  EXPECT_GT(s.ari, 0.85) << synth::structure_string(c.truth.primitives) << "\n"
                         << c.result.structure.text;
  EXPECT_GT(s.mirrored_true, 0);
  EXPECT_GE(s.mirrored_found, s.mirrored_true - 1);
  // The structure string has one label a primitive, primes where mirrored.
  const DanceStructure& st = c.result.structure;
  ASSERT_EQ(st.occurrences.size(), c.result.segments.size());
  int words = 1;
  for (char ch : st.text) words += ch == ' ';
  EXPECT_EQ(words, int(st.occurrences.size()));
  for (const PrimitiveClass& k : st.classes) {
    EXPECT_FALSE(st.occurrences[std::size_t(k.occurrences.front())].mirrored) << k.label;
    EXPECT_GE(k.spread_m, 0.0);
  }
  // ... and it is in the analysis JSON.
  const nlohmann::json j = analysis_to_json(c.result, {});
  EXPECT_EQ(j["structure"]["text"], st.text);
  EXPECT_EQ(j["structure"]["primitives"].size(), st.occurrences.size());
}

TEST(PrimitiveClasses, MovingAndTurningTheWholeCaptureChangesNothing) {
  const synth::SynthSettings s =
      synth::phrase_set(1, 505, synth::PhraseSetKind::Steady, 30.0).front();
  const Case plain = analysed(s);
  MotionClip moved = plain.truth.markers;
  const Eigen::Matrix3f turn =
      Eigen::AngleAxisf(float(0.7 * std::numbers::pi), Eigen::Vector3f::UnitZ()).toRotationMatrix();
  for (std::size_t i = 0; i + 2 < moved.xyz.size(); i += 3) {
    Eigen::Vector3f p(moved.xyz[i], moved.xyz[i + 1], moved.xyz[i + 2]);
    p = turn * p + Eigen::Vector3f(2.5f, -1.0f, 0.0f);
    for (int a = 0; a < 3; ++a) moved.xyz[i + std::size_t(a)] = p[a];
  }
  const Case other = analysed(s, &moved);
  ASSERT_EQ(other.result.keyposes.size(), plain.result.keyposes.size());
  EXPECT_EQ(other.result.structure.text, plain.result.structure.text);
}

TEST(PrimitiveClasses, MirrorIsAnInvolutionAndTheThresholdDecides) {
  PrimitiveFeatures f;
  f.beats = 2;
  for (int i = 0; i < kStructureSamples * kStructureChannels; ++i)
    f.values.push_back(float(std::sin(0.37 * i)));
  const PrimitiveFeatures back = mirrored_features(mirrored_features(f));
  EXPECT_EQ(back.values, f.values);
  EXPECT_GT(primitive_distance(f, mirrored_features(f), 1.35), 0.1);
  EXPECT_DOUBLE_EQ(primitive_distance(f, f, 1.35), 0.0);
  PrimitiveFeatures longer = f;
  longer.beats = 4;
  EXPECT_TRUE(std::isinf(primitive_distance(f, longer, 1.35)));
  // Three primitives: two alike (0.05 m apart), one far: one class of two at 0.12 m, all apart
  // at 0.01 m.
  PrimitiveFeatures near = f, far = f;
  for (float& v : near.values) v += 0.05f;
  for (float& v : far.values) v = -v * 3.0f;
  const std::vector<Segment> segments = {{0, 1}, {1, 2}, {2, 3}};
  Parameters p;
  EXPECT_EQ(classify_features({f, near, far}, segments, p).text, "A A B");
  p.set("structure.class_distance", 0.01);
  EXPECT_EQ(classify_features({f, near, far}, segments, p).text, "A B C");
  p.set("structure.class_distance", 0.12);
  EXPECT_EQ(classify_features({f, mirrored_features(f), far}, segments, p).text, "A A' B");
  p.set("structure.mirrors", 0);
  EXPECT_EQ(classify_features({f, mirrored_features(f), far}, segments, p).text, "A B C");
}

TEST(StructureMetrics, AdjustedRandIndexOfKnownPartitions) {
  EXPECT_DOUBLE_EQ(adjusted_rand_index({0, 0, 1, 1}, {5, 5, 7, 7}), 1.0);
  EXPECT_NEAR(adjusted_rand_index({0, 0, 0, 1, 1, 1}, {0, 0, 1, 1, 2, 2}), 0.2424, 1e-3);
  EXPECT_LT(adjusted_rand_index({0, 0, 1, 1}, {0, 1, 0, 1}), 0.0);
  const std::vector<LabelledPrimitive> truth = {{0.0, 0, false}, {1.0, 0, true}, {2.0, 1, false}};
  const std::vector<LabelledPrimitive> found = {{0.02, 3, false}, {1.05, 3, true}, {3.0, 4, false}};
  const StructureScore s = score_structure(truth, found, 0.1);
  EXPECT_EQ(s.matched, 2);
  EXPECT_EQ(s.mirrored_true, 1);
  EXPECT_EQ(s.mirrored_found, 1);
}

}  // namespace
}  // namespace kp
