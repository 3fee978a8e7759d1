// Beat metrics against mir_eval's own expected scores (shared/data/beat_annotations/
// mir_eval_beat: mir_eval's tests/data/beat, MIT licence, see its SOURCE.md).
#include <gtest/gtest.h>

#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "eval/beat_metrics.h"

#include "shared_data.h"

namespace {

const std::string kDir = std::string(KP_SHARED_DATA_DIR) + "/beat_annotations/mir_eval_beat/";

std::vector<double> read_times(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<double> times;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') times.push_back(std::stod(line));  // mir_eval's comments
  return times;
}

class MirEvalGolden : public ::testing::TestWithParam<int> {};

TEST_P(MirEvalGolden, AllScoresMatchToOneMillionth) {
  KP_REQUIRE_SHARED_DATA();
  std::ostringstream id;
  id << std::setw(2) << std::setfill('0') << GetParam();
  const auto ref = read_times(kDir + "ref" + id.str() + ".txt");
  const auto est = read_times(kDir + "est" + id.str() + ".txt");
  ASSERT_GT(ref.size(), 10u);
  ASSERT_GT(est.size(), 10u);
  std::ifstream in(kDir + "output" + id.str() + ".json");
  const nlohmann::json expected = nlohmann::json::parse(in);
  const kp::BeatScores s = kp::evaluate_beats(ref, est);
  EXPECT_NEAR(s.f_measure, expected["F-measure"].get<double>(), 1e-6);
  EXPECT_NEAR(s.cemgil, expected["Cemgil"].get<double>(), 1e-6);
  EXPECT_NEAR(s.cemgil_best, expected["Cemgil Best Metric Level"].get<double>(), 1e-6);
  EXPECT_NEAR(s.goto_score, expected["Goto"].get<double>(), 1e-6);
  EXPECT_NEAR(s.p_score, expected["P-score"].get<double>(), 1e-6);
  EXPECT_NEAR(s.continuity.cmlc, expected["Correct Metric Level Continuous"].get<double>(), 1e-6);
  EXPECT_NEAR(s.continuity.cmlt, expected["Correct Metric Level Total"].get<double>(), 1e-6);
  EXPECT_NEAR(s.continuity.amlc, expected["Any Metric Level Continuous"].get<double>(), 1e-6);
  EXPECT_NEAR(s.continuity.amlt, expected["Any Metric Level Total"].get<double>(), 1e-6);
  EXPECT_NEAR(s.information_gain, expected["Information gain"].get<double>(), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Pairs, MirEvalGolden, ::testing::Range(0, 10));

TEST(BeatMetrics, PerfectEstimateScoresOneEverywhere) {
  std::vector<double> beats;
  for (int k = 0; k < 40; ++k) beats.push_back(5.0 + 0.5 * k);
  const kp::BeatScores s = kp::evaluate_beats(beats, beats);
  EXPECT_DOUBLE_EQ(s.f_measure, 1.0);
  EXPECT_DOUBLE_EQ(s.cemgil, 1.0);
  EXPECT_DOUBLE_EQ(s.continuity.cmlt, 1.0);
  EXPECT_DOUBLE_EQ(s.continuity.amlc, 1.0);
  EXPECT_DOUBLE_EQ(s.p_score, 1.0);
  EXPECT_NEAR(s.information_gain, 1.0, 1e-12);
}

TEST(BeatMetrics, OffBeatEstimateIsWrongAtTheCorrectLevelButRightAtAnyLevel) {
  KP_REQUIRE_SHARED_DATA();
  std::vector<double> ref, off;
  for (int k = 0; k < 40; ++k) ref.push_back(5.0 + 0.5 * k), off.push_back(5.25 + 0.5 * k);
  const kp::BeatScores s = kp::evaluate_beats(ref, off);
  EXPECT_DOUBLE_EQ(s.f_measure, 0.0);
  EXPECT_DOUBLE_EQ(s.continuity.cmlt, 0.0);
  EXPECT_GT(s.continuity.amlt, 0.95);
}

TEST(BeatMetrics, TrimmingDropsTheFirstFiveSeconds) {
  EXPECT_EQ(kp::trim_beats({1.0, 4.999, 5.0, 7.0}), (std::vector<double>{5.0, 7.0}));
}

TEST(BeatMetrics, EmptyOrSingleSequencesScoreZeroAndBadTimesThrow) {
  const kp::BeatScores s = kp::evaluate_beats({}, {6.0, 7.0});
  EXPECT_EQ(s.f_measure, 0.0);
  EXPECT_EQ(s.continuity.amlt, 0.0);
  EXPECT_EQ(kp::beat_p_score({6.0}, {6.0}), 0.0);
  EXPECT_THROW(kp::beat_f_measure({6.0, 5.5}, {6.0}), std::invalid_argument);
  EXPECT_THROW(kp::beat_f_measure({6.0, NAN}, {6.0}), std::invalid_argument);
}

TEST(BeatMetrics, FMeasureIsAOneToOneMatching) {
  // Two estimates near one reference count once.
  EXPECT_NEAR(kp::beat_f_measure({1.0, 2.0}, {1.0, 1.05}), 0.5, 1e-12);
  EXPECT_NEAR(kp::beat_f_measure({1.0}, {1.07}), 1.0, 1e-12);
  EXPECT_NEAR(kp::beat_f_measure({1.0}, {1.08}), 0.0, 1e-12);
}

}  // namespace
