// `keypose synth` as a subprocess: exit codes 0/1/2 with one stderr line, the files it writes,
// byte-identical output for one seed, the demo session the application opens, and --set.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "annotation/session_file.h"
#include "keypose_process.h"
#include "synth/truth_file.h"

namespace kp {
namespace {

namespace fs = std::filesystem;
using test::read_text;

class SynthCommand : public test::CommandTest {
protected:
  // The contract's failure, naming the command.
  void expect_failure(const std::vector<std::string>& args, int status, const std::string& needle) {
    const auto r = CommandTest::expect_failure(args, status, needle);
    EXPECT_NE(r.err.find("keypose synth"), std::string::npos) << r.err;
  }
};

TEST_F(SynthCommand, BadArgumentsExitTwoWithOneLine) {
  const std::string out = (dir_ / "o").string();
  expect_failure({"synth"}, 2, "--out");
  expect_failure({"synth", "--out", out, "--frobnicate"}, 2, "--frobnicate");
  expect_failure({"synth", "--out", out, "--fps", "fast"}, 2, "--fps");
  expect_failure({"synth", "--out", out, "--bpm", "1000"}, 2, "BPM");
  expect_failure({"synth", "--out", out, "--format", "fbx"}, 2, "--format");
  expect_failure({"synth", "--out", out, "--seed"}, 2, "--seed");
  expect_failure({"synth", "--out", out, "--tempo-map", "10:90,5:100"}, 2, "tempo map");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(SynthCommand, PhrasesAndASecondDancerWriteTheirTruth) {
  const fs::path a = dir_ / "phrases", b = dir_ / "second";
  const std::vector<std::string> common = {
      "--seed", "505",      "--duration", "20",       "--phrases", "3",      "--phrase-moves",
      "2:2",    "--mirror", "0.5",        "--format", "c3d",       "--quiet"};
  std::vector<std::string> first = {"synth", "--out", a.string()};
  first.insert(first.end(), common.begin(), common.end());
  ASSERT_EQ(run(first).exit_code, 0);
  const nlohmann::json ta = nlohmann::json::parse(read_text(a / "truth.json"));
  ASSERT_TRUE(ta.contains("primitives"));
  ASSERT_GE(ta["primitives"].size(), 4u);
  const std::string structure = ta["structure"].get<std::string>();
  // Three phrases of two movements: at most six classes, each written once per primitive.
  EXPECT_EQ(std::count(structure.begin(), structure.end(), ' ') + 1, long(ta["primitives"].size()));
  EXPECT_FALSE(ta.contains("timing_errors_s"));
  std::vector<std::string> second = {"synth",           "--out",         b.string(),
                                     "--second-dancer", "--proportions", "1.1:1.2:1.0",
                                     "--timing-error",  "0.02"};
  second.insert(second.end(), common.begin(), common.end());
  ASSERT_EQ(run(second).exit_code, 0);
  const nlohmann::json tb = nlohmann::json::parse(read_text(b / "truth.json"));
  // The same choreography (classes), danced with an error at every key pose, none beyond 2 s.d.
  EXPECT_EQ(tb["structure"], ta["structure"]);
  ASSERT_EQ(tb["timing_errors_s"].size(), tb["keyposes"].size());
  for (const auto& e : tb["timing_errors_s"]) EXPECT_LE(std::abs(e.get<double>()), 0.04 + 1e-9);
  expect_failure({"synth", "--out", (dir_ / "x").string(), "--phrases", "0"}, 2, "--phrases");
  expect_failure({"synth", "--out", (dir_ / "x").string(), "--timing-error", "0.1"}, 2,
                 "--second-dancer");
  expect_failure(
      {"synth", "--out", (dir_ / "x").string(), "--second-dancer", "--proportions", "1:2"}, 2,
      "--proportions");
}

TEST_F(SynthCommand, UnwritableFolderExitsOneWithOneLine) {
  expect_failure({"synth", "--out", "/proc/kp_synth_cannot_be_here", "--duration", "4"}, 1,
                 "/proc/kp_synth_cannot_be_here");
}

TEST_F(SynthCommand, WritesADemoSessionTheApplicationCanOpen) {
  const fs::path out = dir_ / "demo";
  const auto r = run({"synth", "--out", out.string(), "--seed", "7", "--duration", "8", "--demo",
                      "--noise", "0.5", "--gaps", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("key poses"), std::string::npos);
  for (const char* name :
       {"music.wav", "motion.c3d", "motion.bvh", "truth.json", "demo-session.json"})
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
  const Session session = read_session((out / "demo-session.json").string());
  EXPECT_TRUE(fs::is_regular_file(session.music_path)) << session.music_path;
  EXPECT_TRUE(fs::is_regular_file(session.motion_path)) << session.motion_path;
  EXPECT_EQ(fs::path(session.motion_path).filename(), "motion.c3d");
  // Paths are stored relative to the session file, so the folder can move.
  const auto j = nlohmann::json::parse(read_text(out / "demo-session.json"));
  EXPECT_EQ(j["inputs"]["music"], "music.wav");
  // The true key poses come along as the reference annotation.
  const synth::SynthTruth truth = synth::read_synth_truth((out / "truth.json").string());
  ASSERT_TRUE(session.annotations.reference.has_value());
  ASSERT_EQ(session.annotations.reference->times_s.size(), truth.key_poses.size());
  for (std::size_t i = 0; i < truth.key_poses.size(); ++i)
    EXPECT_DOUBLE_EQ(session.annotations.reference->times_s[i], truth.key_poses[i].time_s);
}

TEST_F(SynthCommand, SameSeedWritesIdenticalFiles) {
  const std::vector<std::string> common = {"--seed",       "12",  "--duration", "6",
                                           "--noise",      "1",   "--gaps",     "3",
                                           "--accelerate", "120", "--format",   "c3d"};
  std::vector<std::string> a = {"synth", "--out", (dir_ / "a").string()};
  std::vector<std::string> b = {"synth", "--out", (dir_ / "b").string()};
  a.insert(a.end(), common.begin(), common.end());
  b.insert(b.end(), common.begin(), common.end());
  ASSERT_EQ(run(a).exit_code, 0);
  ASSERT_EQ(run(b).exit_code, 0);
  for (const char* name : {"music.wav", "motion.c3d", "truth.json"})
    EXPECT_EQ(read_text(dir_ / "a" / name), read_text(dir_ / "b" / name)) << name;
  EXPECT_FALSE(fs::exists(dir_ / "a" / "motion.bvh"));  // --format c3d
}

TEST_F(SynthCommand, SetWritesNumberedPerformancesAndAnIndex) {
  const auto r =
      run({"synth", "--out", (dir_ / "set").string(), "--set", "2", "--duration", "6", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const auto index = nlohmann::json::parse(read_text(dir_ / "set" / "index.json"));
  ASSERT_EQ(index.size(), 2u);
  for (const auto& entry : index) {
    const fs::path folder = dir_ / "set" / entry["folder"].get<std::string>();
    EXPECT_TRUE(fs::is_regular_file(folder / "truth.json"));
    EXPECT_GE(entry["settings"]["seed"].get<int>(), 1000);
    EXPECT_EQ(entry["settings"]["duration_s"], 6.0);
  }
  // Without --duration the set has the documented 45 s performances.
  ASSERT_EQ(run({"synth", "--out", (dir_ / "default").string(), "--set", "1", "--quiet"}).exit_code,
            0);
  const auto single = nlohmann::json::parse(read_text(dir_ / "default" / "index.json"));
  EXPECT_EQ(single[0]["settings"]["duration_s"], 45.0);
}

}  // namespace
}  // namespace kp
