// `keypose compare` as a subprocess, on one generated choreography danced by two bodies (the
// second late or early at each key pose by the timing errors truth.json records): the README.md
// contract (exit codes 0/1/2, one clear line on stderr) and a session side read with its motion
// import answers and body mapping, as the application saved them.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "keypose_process.h"
#include "shared_data.h"

namespace kp {
namespace {

namespace fs = std::filesystem;

class CompareCommand : public test::CommandTest {
protected:
  // A 20 s performance analysed from its music and motion: the analysis file's path.
  std::string analysed(const std::string& name, bool second_dancer,
                       const std::vector<std::string>& extra = {}) {
    const fs::path folder = dir_ / name;
    std::vector<std::string> synth = {"synth",      "--out", folder.string(), "--seed", "3",
                                      "--duration", "20",    "--quiet"};
    if (second_dancer) synth.push_back("--second-dancer");
    EXPECT_EQ(run(synth).exit_code, 0);
    const std::string out = (folder / "analysis.json").string();
    const auto r = run({"analyze", "--audio", (folder / "music.wav").string(), "--motion",
                        (folder / "motion.c3d").string(), "--out", out});
    if (!extra.empty()) {  // again, with the options given
      std::vector<std::string> again = {"analyze",
                                        "--audio",
                                        (folder / "music.wav").string(),
                                        "--motion",
                                        (folder / "motion.c3d").string(),
                                        "--out",
                                        out};
      again.insert(again.end(), extra.begin(), extra.end());
      EXPECT_EQ(run(again).exit_code, 0);
    }
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  }
};

TEST_F(CompareCommand, TwoDancersOfOneChoreographyAreMatchedKeyPoseByKeyPose) {
  const std::string a = analysed("first", false), b = analysed("second", true);
  const std::string out = (dir_ / "c.json").string();
  const auto r = run({"compare", "--a", a, "--b", b, "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("key poses of A hit by B"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(std::ifstream(out));
  ASSERT_TRUE(j["key_poses"].is_array());
  const auto& poses = j["key_poses"];
  ASSERT_GE(poses.size(), 8u);
  // The second dancer's timing errors are a few tens of ms: most key poses are hit, and the
  // mean lag is of that size, not of a beat.
  EXPECT_GE(j["summary"]["hits"].get<double>(), 0.8 * double(poses.size()));
  EXPECT_LT(j["summary"]["mean_abs_lag_ms"].get<double>(), 100.0);
  // The usage contract: both sides are needed.
  const auto usage = run({"compare", "--a", a});
  EXPECT_EQ(usage.exit_code, 2);
}

// An analysis made with a typed tempo is compared at that tempo: compare analyses it again with
// the rhythm its inputs record. At twice the music's tempo, B's beat period is twice A's.
TEST_F(CompareCommand, AnAnalysisIsComparedWithTheTempoItWasGiven) {
  const std::string b = analysed("second", true);
  const double bpm = nlohmann::json::parse(std::ifstream(b))["tempo"]["bpm"].get<double>();
  const std::string a = analysed("first", false, {"--tempo", std::to_string(2.0 * bpm)});
  ASSERT_NEAR(nlohmann::json::parse(std::ifstream(a))["inputs"]["tempo_bpm"].get<double>(),
              2.0 * bpm, 1e-3);
  const auto r = run({"compare", "--a", a, "--b", b});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["alignment"]["tempo_ratio"].get<double>(), 2.0, 0.1);
}

// An analysis records what it was given beside the capture (the ASF of an AMC kept elsewhere, a
// body mapping): compare runs it again with them, and names the member that is wrong.
TEST_F(CompareCommand, AnAnalysisIsComparedWithItsSkeletonAndBodyMapping) {
  KP_REQUIRE_SHARED_DATA();
  const fs::path data = fs::path(KP_SHARED_DATA_DIR) / "asf_amc" / "cmu_dance";
  fs::create_directories(dir_ / "motion");
  fs::create_directories(dir_ / "skeleton");
  fs::copy_file(data / "143_35.amc", dir_ / "motion" / "143_35.amc");
  fs::copy_file(data / "143.asf", dir_ / "skeleton" / "143.asf");
  const std::string amc = (dir_ / "amc.json").string();
  const auto analysed_amc =
      run({"analyze", "--motion", (dir_ / "motion" / "143_35.amc").string(), "--skeleton",
           (dir_ / "skeleton" / "143.asf").string(), "--out", amc});
  ASSERT_EQ(analysed_amc.exit_code, 0) << analysed_amc.err;
  const auto same = run({"compare", "--a", amc, "--b", amc});
  EXPECT_EQ(same.exit_code, 0) << same.err;

  analysed("first", false);
  const fs::path folder = dir_ / "first";
  const std::string map = (dir_ / "map.json").string(), mapped = (dir_ / "mapped.json").string();
  ASSERT_EQ(run({"mapping", "--motion", (folder / "motion.c3d").string(), "--out", map}).exit_code,
            0);
  ASSERT_EQ(run({"analyze", "--audio", (folder / "music.wav").string(), "--motion",
                 (folder / "motion.c3d").string(), "--mapping", map, "--out", mapped})
                .exit_code,
            0);
  nlohmann::json j = nlohmann::json::parse(std::ifstream(mapped));
  ASSERT_TRUE(j["inputs"]["body_mapping"].is_object()) << j["inputs"];
  EXPECT_EQ(j["inputs"]["body_mapping"]["landmarks"]["left_hand"], "LFIN");
  EXPECT_EQ(run({"compare", "--a", mapped, "--b", mapped}).exit_code, 0);
  j["inputs"]["body_mapping"]["landmarks"]["left_hand"] = "NO_SUCH_MARKER";
  std::ofstream(mapped) << j;
  const auto bad = CommandTest::expect_failure({"compare", "--a", mapped, "--b", mapped}, 1,
                                               "inputs.body_mapping");
  EXPECT_NE(bad.err.find("NO_SUCH_MARKER"), std::string::npos) << bad.err;
}

TEST_F(CompareCommand, ASessionIsReadWithItsBodyMapping) {
  const std::string a = analysed("first", false);
  const fs::path folder = dir_ / "first";
  const std::string session = (dir_ / "s.json").string();
  // The session the application would save after Motion > Body mapping named a marker this
  // capture does not have: compare reads the mapping (and says what is wrong with it) instead
  // of finding the body by itself.
  std::ofstream(session) << nlohmann::json{
      {"schema", "keypose.session/5"},
      {"inputs",
       {{"music", (folder / "music.wav").string()}, {"motion", (folder / "motion.c3d").string()}}},
      {"motion_import", {{"body_mapping", {{"left_hand", "NO_SUCH_MARKER"}}}}}};
  const auto bad = CommandTest::expect_failure({"compare", "--a", a, "--b", session}, 1,
                                               "motion_import.body_mapping");
  EXPECT_NE(bad.err.find("NO_SUCH_MARKER"), std::string::npos) << bad.err;
  // Without the mapping, the same session compares.
  std::ofstream(session) << nlohmann::json{
      {"schema", "keypose.session/5"},
      {"inputs",
       {{"music", (folder / "music.wav").string()}, {"motion", (folder / "motion.c3d").string()}}}};
  const auto good = run({"compare", "--a", a, "--b", session});
  ASSERT_EQ(good.exit_code, 0) << good.err;
  EXPECT_GE(nlohmann::json::parse(good.out)["summary"]["hits"].get<int>(), 8);
}

}  // namespace
}  // namespace kp
