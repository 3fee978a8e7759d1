// `keypose export` as a subprocess: every format from a session (Japanese file names, a real BVH
// capture) and from an analysis file, and the exit codes of the contract.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "annotation/session_file.h"
#include "core/annotation/export_fixture.h"
#include "keypose_process.h"
#include "motion/motion_file.h"

#include "shared_data.h"

namespace kp {
namespace {
namespace fs = std::filesystem;

const std::string kBvh = std::string(KP_SHARED_DATA_DIR) +
                         "/bvh/bandai_namco_dataset1/dataset-1_dance-short_normal_001.bvh";

class ExportCommand : public test::CommandTest {
protected:
  void SetUp() override {
    CommandTest::SetUp();
    KP_REQUIRE_SHARED_DATA();  // the session's motion is a real capture
    dir_ /= "会津磐梯山";      // a Japanese folder name on the way to every file
    fs::create_directories(dir_);
    session_.motion_path = kBvh;
    session_.music_path = (dir_ / "会津磐梯山.wav").string();
    session_.annotations = test::reviewed_document();
    session_.annotations.frame_rate = 30;
    session_path_ = (dir_ / "会津磐梯山.json").string();
    write_session(session_path_, session_);
  }
  test::ProcessResult run(const std::vector<std::string>& args) override {
    std::vector<std::string> all = {"export"};
    all.insert(all.end(), args.begin(), args.end());
    return test::run_keypose(all, dir_ / "io");
  }
  Session session_;
  std::string session_path_;
};

TEST_F(ExportCommand, TextFormatsMatchTheLibrary) {
  const AnnotationDocument& d = session_.annotations;
  const ExportSource source{session_.music_path, session_.motion_path, 0.0};
  const std::vector<std::pair<std::string, std::string>> formats = {
      {"csv", key_poses_csv(d)},
      {"json", key_poses_json(d, source)},
      {"audacity", audacity_labels(d)},
      {"eaf", elan_eaf(d, source, {}, (dir_ / "出力.eaf").string())}};
  for (const auto& [format, expected] : formats) {
    const fs::path out = dir_ / ("出力." + format);
    const auto r = run({"--session", session_path_, "--format", format, "--out", out.string()});
    ASSERT_EQ(r.exit_code, 0) << format << ": " << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_EQ(test::read_file(out), expected) << format;
  }
}

TEST_F(ExportCommand, MotionFormatsAndTheSheet) {
  const fs::path c3d = dir_ / "events.c3d";
  auto r = run({"--session", session_path_, "--format", "c3d-events", "--out", c3d.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const MotionClip back = load_motion(c3d.string());
  int keyposes = 0;
  for (const MotionEvent& e : back.events) keyposes += e.label == "Keypose";
  EXPECT_EQ(keyposes, 4);

  const fs::path clips = dir_ / "素片";
  r = run({"--session", session_path_, "--format", "clips", "--out", clips.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(clips)) ++files;
  EXPECT_EQ(files, 3);  // four active key poses, three primitives
  EXPECT_NE(r.out.find("_primitive_01_0.512-1.216.bvh"), std::string::npos) << r.out;

  const fs::path pdf = dir_ / "一覧.pdf";
  r = run({"--session", session_path_, "--format", "pdf", "--out", pdf.string(), "--lang", "ja"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string bytes = test::read_file(pdf);
  EXPECT_EQ(bytes.rfind("%PDF-", 0), 0u);  // what it shows: core/annotation/test_key_pose_sheet.cpp
  EXPECT_NE(bytes.find("%%EOF", bytes.size() - 8), std::string::npos);
}

TEST_F(ExportCommand, FromAnAnalysisFile) {
  KP_REQUIRE_SHARED_DATA();
  const fs::path analysis = dir_ / "analysis.json";
  std::ofstream(analysis) << nlohmann::json{
      {"schema", "keypose.analysis/1"},
      {"inputs", {{"audio", nullptr}, {"motion", kBvh}, {"offset_s", 0.0}, {"method", "motion"}}},
      {"tempo", {{"period_s", 0.6}, {"bpm", 100.0}}},
      {"beats", {0.3, 0.9, 1.5}},
      {"keyposes", {{{"time_s", 0.9}, {"frame", 27}, {"parts", {"left_hand", "com"}}}}},
      {"parameters",
       nlohmann::json::object()}}.dump();
  const fs::path out = dir_ / "a.csv";
  const auto r = run({"--analysis", analysis.string(), "--format", "csv", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(test::read_file(out).find("\n1,0.900000,27,detected,0.900000,left_hand;com,,,\n"),
            std::string::npos)
      << test::read_file(out);
}

// `keypose analyze --audio demo/music.wav` stores the path as given; the .eaf from that analysis
// links the music by its absolute file:/// URL and relative to the .eaf, from the analysis's
// folder and from another one.
TEST_F(ExportCommand, ElanLinksTheMusicFromRelativeInputs) {
  fs::create_directories(dir_ / "demo");
  fs::create_directories(dir_ / "elan");
  std::ofstream(dir_ / "demo" / "music.wav") << "RIFF";
  std::ofstream(dir_ / "analysis.json") << nlohmann::json{
      {"schema", "keypose.analysis/1"},
      {"inputs", {{"audio", "demo/music.wav"}, {"motion", nullptr}, {"method", "music"}}},
      {"tempo", {{"period_s", 0.6}, {"bpm", 100.0}}},
      {"beats", {0.3, 0.9}},
      {"keyposes", {{{"time_s", 0.9}}}}}.dump();
  const std::string keypose = test::shell_quote(std::string(KP_BIN_DIR) + "/keypose");
  for (const auto& [folder, analysis] : std::vector<std::pair<fs::path, std::string>>{
           {dir_, "analysis.json"}, {dir_ / "elan", "../analysis.json"}}) {
    const fs::path out = dir_ / "elan" / "out.eaf";
    fs::remove(out);
    const std::string command = "cd " + test::shell_quote(folder.string()) + " && " + keypose +
                                " export --analysis " + analysis + " --format eaf --out " +
                                test::shell_quote(out.string()) + " 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const std::string eaf = test::read_file(out);
    EXPECT_EQ(eaf.find("file://demo"), std::string::npos) << eaf;
    const std::size_t url = eaf.find("MEDIA_URL=\"file:///");
    ASSERT_NE(url, std::string::npos) << eaf;
    EXPECT_EQ(eaf.compare(eaf.find('"', url + 11) - 15, 15, "/demo/music.wav"), 0) << eaf;
    EXPECT_NE(eaf.find("RELATIVE_MEDIA_URL=\"../demo/music.wav\""), std::string::npos) << eaf;
  }
}

TEST_F(ExportCommand, BadArgumentsAndBadInput) {
  const std::string out = (dir_ / "x.csv").string();
  expect_failure({"--session", session_path_, "--format", "csv"}, 2, "--out is required");
  expect_failure({"--session", session_path_, "--format", "xls", "--out", out}, 2, "--format");
  expect_failure({"--format", "csv", "--out", out}, 2, "give one of --session and --analysis");
  expect_failure({"--session", session_path_, "--bogus", "1"}, 2, "--bogus");
  expect_failure({"--session", (dir_ / "none.json").string(), "--format", "csv", "--out", out}, 1,
                 "none.json: cannot open");
  std::ofstream(dir_ / "bad.json") << "{\"schema\": \"keypose.session/9\"}";
  expect_failure({"--session", (dir_ / "bad.json").string(), "--format", "csv", "--out", out}, 1,
                 "newer Keypose Studio");
  Session no_motion = session_;
  no_motion.motion_path.clear();
  write_session((dir_ / "nomotion.json").string(), no_motion);
  expect_failure({"--session", (dir_ / "nomotion.json").string(), "--format", "c3d-events", "--out",
                  (dir_ / "e.c3d").string()},
                 1, "needs the motion capture");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace kp
