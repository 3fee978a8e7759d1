// `keypose analyze` as a subprocess: the README.md contract (JSON shape, exit codes 0/1/2, one
// clear line on stderr, --out written atomically). Real file: CMU 143_35 Macarena (motion only;
// /work/shared/data/asf_amc/cmu_dance/SOURCE.md).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "audio/audio_file.h"
#include "keypose_process.h"

#include "shared_data.h"

namespace kp {
namespace {

namespace fs = std::filesystem;

const std::string kData = KP_SHARED_DATA_DIR;
const std::string kMacarena = kData + "/asf_amc/cmu_dance/143_35.amc";

class AnalyzeCommand : public test::CommandTest {
protected:
  // The contract's failure, and nothing on stdout.
  void expect_failure(const std::vector<std::string>& args, int status, const std::string& needle) {
    EXPECT_TRUE(CommandTest::expect_failure(args, status, needle).out.empty());
  }
  std::string clicks_wav(double period, double first, double duration) {
    AudioBuffer a;
    a.sample_rate = 22050;
    a.source_channels = 1;
    a.samples.assign(std::size_t(duration * a.sample_rate), 0.0f);
    for (double t = first; t < duration; t += period)
      for (int i = 0; i < 300; ++i)
        if (std::size_t(t * a.sample_rate) + i < a.samples.size())
          a.samples[std::size_t(t * a.sample_rate) + i] =
              0.7f * std::exp(-i / 60.0f) * ((i * 7919) % 13 < 6 ? 1.0f : -1.0f);
    const std::string path = (dir_ / "clicks.wav").string();
    write_wav(path, a);
    return path;
  }
};

TEST_F(AnalyzeCommand, MotionOnlyGivesTheContractJson) {
  KP_REQUIRE_SHARED_DATA();
  const auto r = run({"analyze", "--motion", kMacarena});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // 10 s: no progress lines
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "keypose.analysis/1");
  EXPECT_TRUE(j["inputs"]["audio"].is_null());
  EXPECT_EQ(j["inputs"]["motion"], kMacarena);
  EXPECT_EQ(j["inputs"]["offset_s"], 0.0);
  EXPECT_EQ(j["inputs"]["method"], "music");
  EXPECT_EQ(j["beat_source"], "motion");
  ASSERT_TRUE(j["tempo"].is_object());
  EXPECT_NEAR(j["tempo"]["bpm"].get<double>(), 60.0 / j["tempo"]["period_s"].get<double>(), 1e-9);
  EXPECT_GT(j["beats"].size(), 5u);
  for (const char* key : {"left_hand", "right_hand", "feet", "com"})
    EXPECT_TRUE(j["candidates"][key].is_array()) << key;
  ASSERT_GT(j["keyposes"].size(), 2u);
  for (const auto& k : j["keyposes"]) {
    const double t = k["time_s"];
    EXPECT_EQ(k["frame"].get<int>(), int(std::lround(t * 120.0)));  // CMU AMC: 120 fps
    EXPECT_GE(k["parts"].size(), 3u);                               // two limbs and the CoM
    // Music-aware key poses sit on beats.
    bool on_beat = false;
    for (const auto& b : j["beats"]) on_beat |= std::fabs(b.get<double>() - t) < 1e-9;
    EXPECT_TRUE(on_beat) << t;
  }
  EXPECT_EQ(j["segments"].size(), j["keyposes"].size() - 1);
  EXPECT_EQ(j["segments"][0]["start_s"], j["keyposes"][0]["time_s"]);
  EXPECT_EQ(j["parameters"]["variant"], "default");
}

TEST_F(AnalyzeCommand, MethodMotionIsTheBaseline) {
  KP_REQUIRE_SHARED_DATA();
  const auto r = run({"analyze", "--motion", kMacarena, "--method", "motion"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["inputs"]["method"], "motion");
  ASSERT_EQ(j["keyposes"].size(), j["methods"]["motion"].size());
  for (std::size_t i = 0; i < j["keyposes"].size(); ++i)
    EXPECT_EQ(j["keyposes"][i]["time_s"], j["methods"]["motion"][i]);
}

TEST_F(AnalyzeCommand, OutWritesTheFileAndNothingToStdout) {
  KP_REQUIRE_SHARED_DATA();
  const std::string out = (dir_ / "a.json").string();
  const auto r = run({"analyze", "--motion", kMacarena, "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(nlohmann::json::parse(test::read_text(out))["schema"], "keypose.analysis/1");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);  // no temporary left beside it
  expect_failure(
      {"analyze", "--motion", kMacarena, "--out", (dir_ / "no/such/dir/a.json").string()}, 1,
      "a.json");
}

TEST_F(AnalyzeCommand, ParamsFileAndTypedTempo) {
  KP_REQUIRE_SHARED_DATA();
  const std::string params = (dir_ / "p.json").string();
  std::ofstream(params) << R"({"preset": "paper", "values": {"hands.stop_ratio": 0.2}})";
  auto r = run({"analyze", "--motion", kMacarena, "--params", params, "--tempo", "103",
                "--first-beat", "0.4"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["parameters"]["variant"], "paper");
  EXPECT_EQ(j["parameters"]["values"]["hands.stop_ratio"], 0.2);
  EXPECT_EQ(j["beat_source"], "tempo");
  EXPECT_NEAR(j["beats"][0].get<double>(), 0.4, 1e-9);
  EXPECT_NEAR(j["tempo"]["bpm"].get<double>(), 103.0, 1e-9);
  std::ofstream(params) << R"({"hands.stop_ratio": 5})";
  expect_failure({"analyze", "--motion", kMacarena, "--params", params}, 1, "hands.stop_ratio");
}

// --downbeat: the bars run through the beat nearest the time given, every meter-th beat (4 on a
// typed tempo's grid); with --tempo and no --first-beat the grid goes through it too.
TEST_F(AnalyzeCommand, AMarkedDownbeatStartsTheBars) {
  KP_REQUIRE_SHARED_DATA();
  auto r = run({"analyze", "--motion", kMacarena, "--tempo", "103", "--downbeat", "1.3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["meter"], 4);
  const auto beats = j["beats"].get<std::vector<double>>();
  const auto bars = j["downbeats"].get<std::vector<double>>();
  ASSERT_GT(bars.size(), 2u);
  const auto at_the_mark = [](double t) { return std::abs(t - 1.3) < 1e-9; };
  EXPECT_TRUE(std::any_of(beats.begin(), beats.end(), at_the_mark));
  EXPECT_TRUE(std::any_of(bars.begin(), bars.end(), at_the_mark));
  EXPECT_NEAR(bars[1] - bars[0], 4 * 60.0 / 103.0, 1e-9);
  // The rhythm given is kept with the analysis, so that it can be run again as it was.
  EXPECT_EQ(j["inputs"]["tempo_bpm"], 103.0);
  EXPECT_EQ(j["inputs"]["downbeat_s"], 1.3);
  EXPECT_TRUE(j["inputs"]["first_beat_s"].is_null());
  expect_failure({"analyze", "--motion", kMacarena, "--downbeat", "nan"}, 2, "--downbeat");
}

// Taps a little off a 0.6 s beat (one missed, one doubled) give 100 BPM and the grid through the
// first tap, as --tempo 100 --first-beat would; an Audacity label track reads as taps too; too few
// taps fail naming the file.
TEST_F(AnalyzeCommand, TapTimesGiveTheTempoAndAPhase) {
  KP_REQUIRE_SHARED_DATA();
  const std::string taps = (dir_ / "taps.txt").string();
  std::ofstream(taps) << "# tapped along\n1.004\n1.598\n2.203\n3.398\n3.41\n4.001\n4.597\n";
  auto r = run({"analyze", "--motion", kMacarena, "--tap-times", taps});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["beat_source"], "tempo");
  EXPECT_NEAR(j["tempo"]["bpm"].get<double>(), 100.0, 0.5);
  bool near_first = false;
  for (const auto& b : j["beats"])
    near_first = near_first || std::abs(b.get<double>() - 1.0) < 0.02;
  EXPECT_TRUE(near_first);
  std::ofstream(taps) << "1.0\t1.0\ttap\n1.6\t1.6\ttap\n2.2\t2.2\ttap\n2.8\t2.8\ttap\n";
  r = run({"analyze", "--motion", kMacarena, "--tap-times", taps});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["tempo"]["bpm"].get<double>(), 100.0, 0.5);
  std::ofstream(taps) << "1.0\n";
  expect_failure({"analyze", "--motion", kMacarena, "--tap-times", taps}, 1, "taps.txt");
  expect_failure({"analyze", "--motion", kMacarena, "--tap-times", taps, "--tempo", "90"}, 2,
                 "--tap-times");
}

// --tempo without --first-beat on a generated dance (truth known): the grid is exactly the typed
// tempo and its phase is read from the stops, so it lands on the true beats and the key poses are
// found; with --first-beat the grid goes through the given time. Without --tempo the rhythm is
// read from the motion alone and finds the same tempo.
TEST_F(AnalyzeCommand, TypedTempoOnAGeneratedDance) {
  KP_REQUIRE_SHARED_DATA();
  const fs::path perf = dir_ / "perf";
  ASSERT_EQ(run({"synth", "--out", perf.string(), "--seed", "731", "--duration", "24", "--bpm",
                 "110", "--format", "c3d", "--quiet"})
                .exit_code,
            0);
  const auto truth = nlohmann::json::parse(std::ifstream(perf / "truth.json"));
  std::vector<double> beats, keyposes;
  for (const auto& b : truth["beats"]) beats.push_back(b.get<double>());
  for (const auto& k : truth["keyposes"]) keyposes.push_back(k["time_s"].get<double>());
  ASSERT_GT(beats.size(), 20u);
  ASSERT_GT(keyposes.size(), 5u);
  const double period = 60.0 / 110.0;
  const std::string motion = (perf / "motion.c3d").string();
  // Share of the true beats from the first key pose on with an analysed beat within period / 10,
  // and of the true key poses with a detected one within a quarter period.
  auto near_share = [](const std::vector<double>& truth_times, const nlohmann::json& found,
                       double tol, double from) {
    int n = 0, hit = 0;
    for (double t : truth_times) {
      if (t < from) continue;
      ++n;
      for (const auto& f : found)
        if (std::fabs((f.is_object() ? f["time_s"].get<double>() : f.get<double>()) - t) <= tol) {
          ++hit;
          break;
        }
    }
    return n ? double(hit) / n : 0.0;
  };
  auto r = run({"analyze", "--motion", motion, "--tempo", "110"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["beat_source"], "tempo");
  EXPECT_NEAR(j["tempo"]["bpm"].get<double>(), 110.0, 1e-9);
  ASSERT_GT(j["beats"].size(), 2u);
  EXPECT_NEAR(j["beats"][1].get<double>() - j["beats"][0].get<double>(), period, 1e-9);
  EXPECT_GE(near_share(beats, j["beats"], 0.1 * period, keyposes.front()), 0.95);
  EXPECT_GE(near_share(keyposes, j["keyposes"], 0.25 * period, 0.0), 0.9);

  r = run({"analyze", "--motion", motion, "--tempo", "110", "--first-beat", "2.0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  bool through = false;
  for (const auto& b : j["beats"]) through |= std::fabs(b.get<double>() - 2.0) < 1e-9;
  EXPECT_TRUE(through);

  r = run({"analyze", "--motion", motion});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["beat_source"], "motion");
  EXPECT_NEAR(j["tempo"]["bpm"].get<double>(), 110.0, 2.5);
  EXPECT_GE(near_share(keyposes, j["keyposes"], 0.25 * period, 0.0), 0.9);
}

TEST_F(AnalyzeCommand, MusicGivesBeatsOnTheMotionClock) {
  KP_REQUIRE_SHARED_DATA();
  const std::string wav = clicks_wav(0.5, 0.3, 10.0);
  auto r = run({"analyze", "--audio", wav});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["beat_source"], "music");
  EXPECT_NEAR(j["tempo"]["period_s"].get<double>(), 0.5, 0.01);
  EXPECT_TRUE(j["keyposes"].empty());
  EXPECT_TRUE(j["inputs"]["motion"].is_null());
  const double first = j["beats"][2];
  r = run({"analyze", "--audio", wav, "--motion", kMacarena, "--offset", "0.2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["beat_source"], "music");
  EXPECT_EQ(j["inputs"]["offset_s"], 0.2);
  // Every music beat moves by the offset (the half-tempo guard may add beats between them).
  bool moved = false;
  for (const auto& b : j["beats"]) moved |= std::fabs(b.get<double>() - (first - 0.2)) < 1e-6;
  EXPECT_TRUE(moved) << j["beats"].dump();
}

TEST_F(AnalyzeCommand, LongInputsReportProgressOnStderr) {
  KP_REQUIRE_SHARED_DATA();
  const auto r = run({"analyze", "--audio", clicks_wav(0.6, 0.2, 75.0)});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = r.err_lines();
  ASSERT_GE(lines.size(), 3u) << r.err;
  for (const auto& l : lines) EXPECT_EQ(l.rfind("keypose analyze: ", 0), 0u) << l;
  EXPECT_EQ(lines.back(), "keypose analyze: 100%");
  EXPECT_EQ(nlohmann::json::parse(r.out)["schema"], "keypose.analysis/1");  // stdout stays JSON
}

TEST_F(AnalyzeCommand, BadArgumentsExitTwoWithOneLine) {
  KP_REQUIRE_SHARED_DATA();
  expect_failure({"analyze"}, 2, "--motion");
  expect_failure({"analyze", "--motion"}, 2, "--motion");
  expect_failure({"analyze", "--motion", kMacarena, "--colour", "red"}, 2, "--colour");
  expect_failure({"analyze", "--motion", kMacarena, "--method", "best"}, 2, "--method");
  expect_failure({"analyze", "--motion", kMacarena, "--tempo", "fast"}, 2, "--tempo");
  expect_failure({"analyze", "--motion", kMacarena, "--tempo", "5000"}, 2, "--tempo");
  expect_failure({"analyze", "--motion", kMacarena, "--first-beat", "1"}, 2, "--tempo");
  expect_failure({"analyze", "--audio", "x.wav", "--method", "motion"}, 2, "--motion");
  expect_failure({"analyze", "--audio", "x.wav", "--skeleton", "143.asf"}, 2, "--skeleton");
  expect_failure({"analyze", "--motion", kMacarena, "stray"}, 2, "stray");
}

TEST_F(AnalyzeCommand, UnreadableInputExitsOneNamingTheFile) {
  KP_REQUIRE_SHARED_DATA();
  expect_failure({"analyze", "--motion", (dir_ / "none.c3d").string()}, 1, "none.c3d");
  expect_failure({"analyze", "--audio", (dir_ / "none.wav").string()}, 1, "none.wav");
  const std::string junk = (dir_ / "junk.c3d").string();
  std::ofstream(junk) << "this is not a C3D file at all, just text";
  expect_failure({"analyze", "--motion", junk}, 1, "junk.c3d");
  // With music beside it the capture is read while the music is analysed: the same one line,
  // with no progress before it, though music this long shows its progress (LongInputs... below).
  const std::string music = clicks_wav(0.5, 0.3, 70.0);
  expect_failure({"analyze", "--audio", music, "--motion", junk}, 1, "junk.c3d");
  expect_failure({"analyze", "--audio", music, "--motion", (dir_ / "none.c3d").string()}, 1,
                 "none.c3d");
  // An AMC without its ASF beside it: a clear error; --skeleton names it.
  const std::string amc = (dir_ / "143_35.amc").string();
  fs::copy_file(kMacarena, amc);
  expect_failure({"analyze", "--motion", amc}, 1, "143");
  const auto r =
      run({"analyze", "--motion", amc, "--skeleton", kData + "/asf_amc/cmu_dance/143.asf"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(AnalyzeCommand, DeliberatelyMalformedRealC3dNeverCrashes) {
  KP_REQUIRE_SHARED_DATA();
  const auto r =
      run({"analyze", "--motion", kData + "/c3d/c3d_org_sample13_phoenix_dance/Dance.c3d"});
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.exit_code;
  if (r.exit_code == 1)
    EXPECT_EQ(r.err_lines().size(), 1u) << r.err;
  else
    EXPECT_EQ(nlohmann::json::parse(r.out)["schema"], "keypose.analysis/1");
}

}  // namespace
}  // namespace kp
