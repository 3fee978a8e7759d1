// The malformed-file corpus (tests/malformed/README.md): several hundred hostile inputs made
// from the real files of ../shared/data and from hand-written ones, each run through the real
// `keypose` binary as a user or a script runs it, checking the command-line contract of
// README.md, "Command line": exit status 1 and exactly one line on stderr for input it cannot read,
// 2 and one line for bad arguments, 0 for the (odd but valid) inputs that must work; never a crash,
// a hang or a signal.
//
//   malformed_corpus check  DIR KEYPOSE   generate the corpus into DIR, run every case, fail on
//                                         any broken contract (ctest)
//   malformed_corpus report DIR KEYPOSE   the same, printing a Markdown table with each case's
//                                         wall time and peak memory (bench/malformed_bench.sh)
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/path_json.h"

namespace fs = std::filesystem;

namespace {

enum class Expect {
  BadInput,         // 1, one line
  BadArguments,     // 2, one line
  Works,            // 0
  WorksOrBadInput,  // 0, or 1 with one line (a cut that may leave a valid shorter file)
};

struct Case {
  std::string name;
  std::string group;
  std::vector<std::string> args;
  Expect expect;
  std::string stdout_needle;  // Works: a text stdout must contain ("" = anything)
};

struct Outcome {
  int exit_code = -1;
  int signal = 0;
  bool timed_out = false;
  double seconds = 0;  // wall clock
  double cpu_seconds =
      0;  // user + system time of the process (what a busy machine does not inflate)
  double peak_mb = 0;
  std::string err;
  std::string out;
};

constexpr double kTimeoutSeconds = 60.0;  // generous: a hang shows as a failure, not a stall

std::string shared(const std::string& relative) {
  return std::string(KP_SHARED_DATA_DIR) + "/" + relative;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

std::string utf16le(const std::string& ascii) {
  std::string out = "\xFF\xFE";
  for (char c : ascii) out += c, out += '\0';
  return out;
}

std::string nested(const std::string& open, const std::string& close, int depth,
                   const std::string& inner = "") {
  std::string s;
  s.reserve((open.size() + close.size()) * std::size_t(depth) + inner.size());
  for (int i = 0; i < depth; ++i) s += open;
  s += inner;
  for (int i = 0; i < depth; ++i) s += close;
  return s;
}

void put16(std::string& b, std::size_t at, uint16_t v) {
  b[at] = char(v & 0xFF);
  b[at + 1] = char(v >> 8);
}
void put_float(std::string& b, std::size_t at, float v) {
  std::memcpy(&b[at], &v, 4);
}

// Everything the cases need, written into the corpus folder.
class Corpus {
public:
  explicit Corpus(fs::path dir) : dir_(std::move(dir)) {
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "folder.c3d");
    fs::create_directories(dir_ / "out");
    good_analysis_ = file("good.analysis.json", kGoodAnalysis);
    good_reference_ = file("good.reference.json", R"({"keyposes": [1.0, 2.0, 3.0]})");
    good_session_ = file("good.session.json", kGoodSession);
    good_amc_ = shared("asf_amc/cmu_dance/143_35.amc");
    good_asf_ = shared("asf_amc/cmu_dance/143.asf");
  }

  std::string file(const std::string& name, const std::string& bytes) {
    write_bytes(dir_ / name, bytes);
    return (dir_ / name).string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string out(const std::string& name) const { return (dir_ / "out" / name).string(); }

  std::vector<Case> cases;
  void add(std::string group, std::string name, std::vector<std::string> args, Expect expect,
           std::string needle = "") {
    cases.push_back(
        {std::move(name), std::move(group), std::move(args), expect, std::move(needle)});
  }

  // How each kind of file is given to `keypose`.
  std::vector<std::string> as_motion(const std::string& p) const {
    return {"analyze", "--motion", p};
  }
  std::vector<std::string> as_audio(const std::string& p) const {
    return {"analyze", "--audio", p};
  }
  std::vector<std::string> as_skeleton(const std::string& p) const {
    return {"analyze", "--motion", good_amc_, "--skeleton", p};
  }
  std::vector<std::string> as_amc(const std::string& p) const {
    return {"analyze", "--motion", p, "--skeleton", good_asf_};
  }
  std::vector<std::string> as_params(const std::string& p) const {
    return {"analyze", "--motion", good_amc_, "--params", p};
  }
  std::vector<std::string> as_analysis(const std::string& p) const {
    return {"evaluate", "--analysis", p, "--reference", good_reference_};
  }
  std::vector<std::string> as_reference(const std::string& p) const {
    return {"evaluate", "--analysis", good_analysis_, "--reference", p};
  }
  std::vector<std::string> as_session(const std::string& p) const {
    return {"export", "--session", p, "--format", "csv", "--out", out("session.csv")};
  }
  std::vector<std::string> as_analysis_export(const std::string& p) const {
    return {"export", "--analysis", p, "--format", "json", "--out", out("analysis.json")};
  }

  std::string good_analysis_, good_reference_, good_session_, good_amc_, good_asf_;

  static constexpr const char* kGoodAnalysis =
      R"({"schema": "keypose.analysis/1", "inputs": {"audio": null, "motion": null,
"offset_s": 0.0, "method": "music"}, "tempo": {"period_s": 0.5, "bpm": 120.0},
"beats": [0.5, 1.0, 1.5, 2.0, 2.5, 3.0], "keyposes": [{"time_s": 1.0, "frame": 120,
"parts": ["left_hand", "com"]}, {"time_s": 2.0, "frame": 240, "parts": ["feet", "com"]}],
"segments": [{"start_s": 1.0, "end_s": 2.0}], "methods": {"music": [1.0, 2.0], "motion": [1.5]},
"parameters": {}, "program_version": "0.1.0"})";
  static constexpr const char* kGoodSession =
      R"({"schema": "keypose.session/1", "inputs": {"music": "", "motion": "", "offset_s": 0.0,
"method": "music"}, "annotations": {"beat_period_s": 0.5, "frame_rate": 120.0,
"key_poses": [{"id": 1, "time_s": 1.0, "status": "accepted", "note": "", "parts": []},
{"id": 2, "time_s": 2.0, "status": "detected", "note": "", "parts": []}]}})";

private:
  fs::path dir_;
};

// ---- the cases ----

void truncations(Corpus& c) {
  struct Source {
    std::string file, ext;
    int cuts;
    std::function<std::vector<std::string>(const std::string&)> use;
  };
  const std::vector<Source> sources = {
      {shared("c3d/cmu_08_01_excerpt_motionx/08_01.c3d"), ".c3d", 14,
       [&](const std::string& p) { return c.as_motion(p); }},
      {shared("c3d/c3d_org_sample01_format_variants/Eb015vr.c3d"), ".c3d", 8,
       [&](const std::string& p) { return c.as_motion(p); }},
      {shared("c3d/c3d_org_sample01_format_variants/Eb015si.c3d"), ".c3d", 8,
       [&](const std::string& p) { return c.as_motion(p); }},
      {shared("c3d/c3d_org_sample13_phoenix_dance/Dance1.c3d"), ".c3d", 8,
       [&](const std::string& p) { return c.as_motion(p); }},
      {shared("bvh/cmu_salsa_pair_60_61_trial12/60_12_scaled.bvh"), ".bvh", 10,
       [&](const std::string& p) { return c.as_motion(p); }},
      {shared("markers_csv/dance1_markers_mm.csv"), ".csv", 10,
       [&](const std::string& p) { return c.as_motion(p); }},
      {shared("asf_amc/cmu_dance/143.asf"), ".asf", 8,
       [&](const std::string& p) { return c.as_skeleton(p); }},
      {shared("asf_amc/cmu_dance/143_35.amc"), ".amc", 8,
       [&](const std::string& p) { return c.as_amc(p); }},
      {shared("beat_audio/madmom_sample/sample.wav"), ".wav", 6,
       [&](const std::string& p) { return c.as_audio(p); }},
      {c.good_analysis_, ".json", 6, [&](const std::string& p) { return c.as_analysis(p); }},
      {c.good_session_, ".json", 6, [&](const std::string& p) { return c.as_session(p); }},
  };
  for (const Source& s : sources) {
    const std::string bytes = read_bytes(s.file);
    const std::string stem = fs::path(s.file).stem().string();
    // Cuts inside the first kilobyte (headers) and spread over the whole file.
    std::vector<std::size_t> lengths = {1, 7, 100, 511};
    for (int k = 1; k <= s.cuts; ++k)
      lengths.push_back(bytes.size() * std::size_t(k) / (s.cuts + 1));
    for (const std::size_t n : lengths) {
      if (n >= bytes.size()) continue;
      const std::string name = "cut_" + stem + "_" + std::to_string(n) + s.ext;
      const std::string p = c.file(name, bytes.substr(0, n));
      // A JSON cut anywhere is not JSON; a cut header is unreadable (C3D's is 512 bytes, WAV's
      // 44); a cut data section may leave a shorter valid recording.
      const bool must_fail =
          s.ext == ".json" || (s.ext == ".c3d" && n <= 511) || (s.ext == ".wav" && n <= 7);
      c.add("truncated", name, s.use(p), must_fail ? Expect::BadInput : Expect::WorksOrBadInput);
    }
  }
}

void empty_files(Corpus& c) {
  for (const std::string ext : {".c3d", ".bvh", ".csv", ".tsv", ".txt"})
    c.add("zero length", "empty" + ext, c.as_motion(c.file("empty" + ext, "")), Expect::BadInput);
  c.add("zero length", "empty.amc", c.as_amc(c.file("empty.amc", "")), Expect::BadInput);
  c.add("zero length", "empty.asf", c.as_skeleton(c.file("empty.asf", "")), Expect::BadInput);
  c.add("zero length", "empty.wav", c.as_audio(c.file("empty.wav", "")), Expect::BadInput);
  c.add("zero length", "empty params", c.as_params(c.file("empty.params.json", "")),
        Expect::BadInput);
  c.add("zero length", "empty analysis", c.as_analysis(c.file("empty.analysis.json", "")),
        Expect::BadInput);
  c.add("zero length", "empty session", c.as_session(c.file("empty.session.json", "")),
        Expect::BadInput);
  c.add("zero length", "empty reference.json", c.as_reference(c.file("empty.ref.json", "")),
        Expect::BadInput);
  c.add("zero length", "empty reference.csv", c.as_reference(c.file("empty.ref.csv", "")),
        Expect::WorksOrBadInput);
  c.add("zero length", "empty analysis (export)",
        c.as_analysis_export(c.path("empty.analysis.json")), Expect::BadInput);
}

void wrong_extensions(Corpus& c) {
  const std::string c3d = read_bytes(shared("c3d/cmu_08_01_excerpt_motionx/08_01.c3d"));
  const std::string bvh = read_bytes(shared("bvh/cmu_salsa_pair_60_61_trial12/60_12_scaled.bvh"));
  const std::string wav = read_bytes(shared("beat_audio/madmom_sample/sample.wav"));
  c.add("wrong extension", "c3d named .bvh", c.as_motion(c.file("c3d_as.bvh", c3d)),
        Expect::BadInput);
  c.add("wrong extension", "c3d named .csv", c.as_motion(c.file("c3d_as.csv", c3d)),
        Expect::BadInput);
  c.add("wrong extension", "bvh named .c3d", c.as_motion(c.file("bvh_as.c3d", bvh)),
        Expect::BadInput);
  c.add("wrong extension", "wav named .c3d", c.as_motion(c.file("wav_as.c3d", wav)),
        Expect::BadInput);
  c.add("wrong extension", "c3d as music", c.as_audio(c.file("c3d_as.wav", c3d)), Expect::BadInput);
  c.add("wrong extension", "unknown motion extension", c.as_motion(c.file("motion.xyz", bvh)),
        Expect::BadInput);
  c.add("wrong extension", "c3d as params", c.as_params(c.file("c3d_as_params.json", c3d)),
        Expect::BadInput);
  c.add("wrong extension", "c3d as analysis", c.as_analysis(c.file("c3d_as_analysis.json", c3d)),
        Expect::BadInput);
  c.add("wrong extension", "c3d as session", c.as_session(c.file("c3d_as_session.json", c3d)),
        Expect::BadInput);
  c.add("wrong extension", "wav as reference .txt", c.as_reference(c.file("wav_as_ref.txt", wav)),
        Expect::BadInput);
  c.add("wrong extension", "reference .xml", c.as_reference(c.file("ref.xml", "<a/>")),
        Expect::BadInput);
  c.add("wrong extension", "session as reference .csv",
        c.as_reference(c.file("session_as_ref.csv", Corpus::kGoodSession)), Expect::BadInput);
  c.add("wrong extension", "analysis as session", c.as_session(c.good_analysis_), Expect::BadInput);
  c.add("wrong extension", "session as analysis", c.as_analysis(c.good_session_), Expect::BadInput);
  c.add("wrong extension", "bvh as skeleton", c.as_skeleton(c.file("bvh_as.asf", bvh)),
        Expect::BadInput);
}

void huge_counts(Corpus& c) {
  const std::string c3d = read_bytes(shared("c3d/cmu_08_01_excerpt_motionx/08_01.c3d"));
  auto header = [&](const std::string& name, const std::function<void(std::string&)>& edit,
                    Expect expect = Expect::BadInput) {
    std::string b = c3d;
    edit(b);
    c.add("huge counts", name, c.as_motion(c.file(name + ".c3d", b)), expect);
  };
  header(
      "c3d_points_65535", [](std::string& b) { put16(b, 2, 65535); }, Expect::WorksOrBadInput);
  header(
      "c3d_last_frame_65535", [](std::string& b) { put16(b, 8, 65535); }, Expect::WorksOrBadInput);
  header(
      "c3d_first_after_last", [](std::string& b) { put16(b, 6, 60000); }, Expect::WorksOrBadInput);
  header(
      "c3d_analog_65535", [](std::string& b) { put16(b, 4, 65535); }, Expect::WorksOrBadInput);
  header(
      "c3d_data_block_65535", [](std::string& b) { put16(b, 16, 65535); }, Expect::WorksOrBadInput);
  header(
      "c3d_parameter_block_0", [](std::string& b) { b[0] = 0; }, Expect::BadInput);
  header(
      "c3d_parameter_block_255", [](std::string& b) { b[0] = char(255); }, Expect::BadInput);
  header(
      "c3d_rate_nan", [](std::string& b) { put_float(b, 20, NAN); }, Expect::WorksOrBadInput);
  header(
      "c3d_rate_huge", [](std::string& b) { put_float(b, 20, 3e38f); }, Expect::WorksOrBadInput);
  header(
      "c3d_scale_inf", [](std::string& b) { put_float(b, 12, INFINITY); }, Expect::WorksOrBadInput);
  header(
      "c3d_parameters_0xff",
      [](std::string& b) {
        for (std::size_t i = 516; i < std::min<std::size_t>(b.size(), 512 * 6); ++i)
          b[i] = char(0xFF);
      },
      Expect::WorksOrBadInput);
  std::mt19937 random(19);
  for (int k = 0; k < 6; ++k)
    header(
        "c3d_parameters_noise_" + std::to_string(k),
        [&](std::string& b) {
          for (int n = 0; n < 40; ++n) b[512 + random() % 1536] = char(random());
        },
        Expect::WorksOrBadInput);

  c.add("huge counts", "bvh frames 999999999",
        c.as_motion(c.file("frames.bvh",
                           "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 "
                           "Xposition Yposition Zposition Zrotation Xrotation "
                           "Yrotation\n End Site\n {\n OFFSET 0 1 0\n }\n}\n"
                           "MOTION\nFrames: 999999999\nFrame Time: 0.01\n"
                           "0 0 0 0 0 0\n")),
        Expect::BadInput);
  c.add("huge counts", "bvh channels 100000000",
        c.as_motion(c.file("channels.bvh",
                           "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS "
                           "100000000 Xposition\n}\nMOTION\nFrames: 1\n"
                           "Frame Time: 0.01\n0\n")),
        Expect::BadInput);
  c.add("huge counts", "bvh frame time 1e-300",
        c.as_motion(c.file("frametime.bvh",
                           "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 "
                           "Xposition Yposition Zposition\n}\nMOTION\nFrames: 2\n"
                           "Frame Time: 1e-300\n0 0 0\n1 1 1\n")),
        Expect::BadInput);
  c.add("huge counts", "amc frame 2147483647",
        c.as_amc(c.file("bigframe.amc", ":DEGREES\n2147483647\nroot 0 0 0 0 0 0\n")),
        Expect::BadInput);
  std::string wav = read_bytes(shared("beat_audio/madmom_sample/sample.wav"));
  std::string w = wav;
  std::memcpy(&w[4], "\xFF\xFF\xFF\xFF", 4);
  c.add("huge counts", "wav riff size 4 GB", c.as_audio(c.file("riff4g.wav", w)),
        Expect::WorksOrBadInput);
  w = wav;
  const std::size_t data = w.find("data");
  if (data != std::string::npos) std::memcpy(&w[data + 4], "\xF0\xFF\xFF\x7F", 4);
  c.add("huge counts", "wav data size 2 GB", c.as_audio(c.file("data2g.wav", w)),
        Expect::WorksOrBadInput);
  w = wav;
  std::memcpy(&w[22], "\xFF\x7F", 2);  // channels
  c.add("huge counts", "wav 32767 channels", c.as_audio(c.file("channels.wav", w)),
        Expect::BadInput);
  w = wav;
  std::memcpy(&w[24], "\x01\x00\x00\x00", 4);  // 1 Hz
  c.add("huge counts", "wav 1 Hz", c.as_audio(c.file("rate1.wav", w)), Expect::WorksOrBadInput);
  std::string wide = "A_x,A_y,A_z";
  for (int i = 0; i < 200000; ++i) wide += ",P" + std::to_string(i) + "_x";
  c.add("huge counts", "csv 200000 columns", c.as_motion(c.file("wide.csv", wide + "\n1,2,3\n")),
        Expect::BadInput);
  c.add("huge counts", "csv 10 MB line",
        c.as_motion(c.file("longline.csv", "A_x,A_y,A_z\n" + std::string(10 << 20, '1') + "\n")),
        Expect::BadInput);
}

void non_finite(Corpus& c) {
  c.add("nan/inf", "csv all inf rows",
        c.as_motion(c.file("inf.csv", "A_x,A_y,A_z\ninf,inf,inf\ninf,inf,inf\n")), Expect::BadInput,
        "");
  c.add("nan/inf", "csv all nan rows",
        c.as_motion(c.file("nan.csv", "A_x,A_y,A_z\nnan,nan,nan\nnan,nan,nan\n")),
        Expect::BadInput);
  c.add("nan/inf", "csv 1e39 (beyond float)",
        c.as_motion(c.file("e39.csv", "A_x,A_y,A_z\n1e39,0,0\n0,0,0\n")), Expect::BadInput);
  c.add("nan/inf", "bvh nan values",
        c.as_motion(c.file("nan.bvh",
                           "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 "
                           "Xposition Yposition Zposition\n}\nMOTION\nFrames: 2\n"
                           "Frame Time: 0.01\nnan 0 0\n0 inf 0\n")),
        Expect::BadInput);
  c.add("nan/inf", "amc nan", c.as_amc(c.file("nan.amc", ":DEGREES\n1\nroot 0 0 0 0 nan 0\n")),
        Expect::BadInput);
  for (const std::string v : {"1e400", "-1e400", "NaN", "Infinity", "1e-400"}) {
    const Expect e = v == "1e-400" ? Expect::Works : Expect::BadInput;
    c.add("nan/inf", "reference " + v,
          c.as_reference(c.file("ref_" + v + ".json", "{\"keyposes\": [" + v + "]}")),
          v == "1e-400" ? Expect::Works : Expect::BadInput);
    c.add("nan/inf", "analysis keyposes " + v,
          c.as_analysis(c.file("analysis_" + v + ".json",
                               "{\"schema\": \"keypose.analysis/1\", \"tempo\": {\"period_s\": "
                               "0.5}, \"keyposes\": [" +
                                   v + "]}")),
          e);
    c.add("nan/inf", "params " + v,
          c.as_params(c.file("params_" + v + ".json", "{\"values\": {\"x\": " + v + "}}")),
          Expect::BadInput);
    c.add("nan/inf", "session offset " + v,
          c.as_session(
              c.file("session_" + v + ".json",
                     "{\"schema\": \"keypose.session/1\", \"inputs\": {\"offset_s\": " + v + "}}")),
          e);
  }
  c.add("nan/inf", "reference csv inf", c.as_reference(c.file("inf_ref.csv", "time\ninf\n")),
        Expect::BadInput);
  c.add("nan/inf", "reference audacity nan", c.as_reference(c.file("nan_ref.txt", "nan\tnan\tx\n")),
        Expect::BadInput);
  c.add("nan/inf", "analysis tempo 1e400",
        c.as_analysis(c.file("tempo_e400.json",
                             "{\"schema\": \"keypose.analysis/1\", \"tempo\": {\"period_s\": "
                             "1e400}, \"keyposes\": []}")),
        Expect::BadInput);
  c.add("nan/inf", "export analysis 1e400", c.as_analysis_export(c.path("analysis_1e400.json")),
        Expect::BadInput);
}

void deep_nesting(Corpus& c) {
  const std::string json = nested("[", "]", 200000);
  const std::string object = nested("{\"a\":", "}", 200000, "1");
  c.add("deep nesting", "params [[[...]]] x200000", c.as_params(c.file("deep_params.json", json)),
        Expect::BadInput);
  c.add("deep nesting", "analysis {a:{a:...}} x200000",
        c.as_analysis(c.file("deep_analysis.json", object)), Expect::BadInput);
  c.add("deep nesting", "reference [[[...]]] x200000",
        c.as_reference(c.file("deep_ref.json", json)), Expect::BadInput);
  c.add("deep nesting", "session view nested x200000",
        c.as_session(c.file("deep_session.json",
                            "{\"schema\": \"keypose.session/1\", \"view\": " + object + "}")),
        Expect::BadInput);
  c.add("deep nesting", "session [[[...]]] x200000", c.as_session(c.file("deep_s2.json", json)),
        Expect::BadInput);
  c.add("deep nesting", "eaf <a><a>... x200000",
        c.as_reference(c.file("deep.eaf", nested("<a>", "</a>", 200000))), Expect::BadInput);
  std::string bvh =
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition "
      "Zposition\n";
  for (int i = 0; i < 100000; ++i) bvh += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  for (int i = 0; i < 100000; ++i) bvh += "}\n";
  bvh += "}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n";
  c.add("deep nesting", "bvh 100000 nested joints", c.as_motion(c.file("deep.bvh", bvh)),
        Expect::BadInput);
}

void utf16(Corpus& c) {
  c.add("UTF-16", "session UTF-16",
        c.as_session(c.file("u16_session.json", utf16le(Corpus::kGoodSession))), Expect::BadInput);
  c.add("UTF-16", "analysis UTF-16",
        c.as_analysis(c.file("u16_analysis.json", utf16le(Corpus::kGoodAnalysis))),
        Expect::BadInput);
  c.add("UTF-16", "params UTF-16", c.as_params(c.file("u16_params.json", utf16le("{}"))),
        Expect::BadInput);
  c.add("UTF-16", "reference json UTF-16",
        c.as_reference(c.file("u16_ref.json", utf16le("{\"keyposes\": [1]}"))), Expect::BadInput);
  c.add("UTF-16", "reference csv UTF-16",
        c.as_reference(c.file("u16_ref.csv", utf16le("time\n1.0\n"))), Expect::BadInput);
  c.add("UTF-16", "reference eaf UTF-16",
        c.as_reference(c.file("u16.eaf", utf16le("<ANNOTATION_DOCUMENT/>"))), Expect::BadInput);
  c.add("UTF-16", "csv UTF-16", c.as_motion(c.file("u16.csv", utf16le("A_x,A_y,A_z\n1,2,3\n"))),
        Expect::BadInput);
  c.add("UTF-16", "bvh UTF-16", c.as_motion(c.file("u16.bvh", utf16le("HIERARCHY\nROOT Hips\n"))),
        Expect::BadInput);
  c.add("UTF-16", "asf UTF-16", c.as_skeleton(c.file("u16.asf", utf16le(":version 1.10\n"))),
        Expect::BadInput);
}

void directories(Corpus& c) {
  const std::string dir = c.path("folder.c3d");
  c.add("directory", "--motion DIR", c.as_motion(dir), Expect::BadInput);
  c.add("directory", "--audio DIR", c.as_audio(dir), Expect::BadInput);
  c.add("directory", "--skeleton DIR", c.as_skeleton(dir), Expect::BadInput);
  c.add("directory", "--params DIR", c.as_params(dir), Expect::BadInput);
  c.add("directory", "--analysis DIR", c.as_analysis(dir), Expect::BadInput);
  c.add("directory", "--reference DIR", c.as_reference(dir), Expect::BadInput);
  c.add("directory", "--session DIR", c.as_session(dir), Expect::BadInput);
  c.add("directory", "export --analysis DIR", c.as_analysis_export(dir), Expect::BadInput);
  c.add("directory", "analyze --out DIR",
        {"analyze", "--motion", c.good_amc_, "--out", c.path("out")}, Expect::BadInput);
  c.add("directory", "export --out DIR/missing/x.csv",
        {"export", "--session", c.good_session_, "--format", "csv", "--out",
         c.path("no/such/folder/x.csv")},
        Expect::BadInput);
  c.add("directory", "--motion /dev/null", c.as_motion("/dev/null"), Expect::BadInput);
  c.add("directory", "--reference /dev/zero (no extension)", c.as_reference("/dev/zero"),
        Expect::BadInput);
  c.add("directory", "--session /dev/zero", c.as_session("/dev/zero"), Expect::BadInput);
  c.add("directory", "missing motion", c.as_motion(c.path("missing.c3d")), Expect::BadInput);
  c.add("directory", "missing session", c.as_session(c.path("missing.json")), Expect::BadInput);
}

void names(Corpus& c) {
  const std::string c3d = read_bytes(shared("c3d/cmu_08_01_excerpt_motionx/08_01.c3d"));
  const std::string latin1 = c.file("caf\xE9.c3d", c3d);
  c.add("file names", "latin-1 name caf\\xE9.c3d", c.as_motion(latin1), Expect::Works,
        "\"percent_encoded\": \"");
  c.add("file names", "latin-1 name, bad file", c.as_motion(c.file("d\xE9j\xE0.c3d", "C3D")),
        Expect::BadInput);
  c.add("file names", "line break in name, bad file",
        c.as_motion(c.file("two\nlines.c3d", "not a c3d")), Expect::BadInput);
  c.add("file names", "utf-8 name 会津磐梯山.c3d", c.as_motion(c.file("会津磐梯山.c3d", c3d)),
        Expect::Works, "会津磐梯山.c3d");
  c.add("file names", "latin-1 analysis name",
        c.as_analysis(c.file("an\xE1lisis.json", Corpus::kGoodAnalysis)), Expect::Works);
  c.add("file names", "latin-1 name --json",
        {"evaluate", "--analysis", c.path("an\xE1lisis.json"), "--reference", c.good_reference_,
         "--json"},
        Expect::Works, "percent_encoded");
  c.add("file names", "latin-1 session export",
        {"export", "--session",
         c.file("s\xE9"
                "ance.json",
                Corpus::kGoodSession),
         "--format", "json", "--out",
         c.out("s\xE9"
               "ance_out.json")},
        Expect::Works);
  c.add("file names", "latin-1 reference name",
        c.as_reference(c.file("r\xE9"
                              "f.csv",
                              "time\n1.0\n")),
        Expect::Works);
  c.add("file names", "name with a leading dash", c.as_motion(c.file("-x.c3d", "no")),
        Expect::BadInput);
}

void bad_arguments(Corpus& c) {
  const auto A = Expect::BadArguments;
  c.add("bad arguments", "no arguments", {}, A);
  c.add("bad arguments", "unknown command", {"analyse"}, A);
  c.add("bad arguments", "analyze without inputs", {"analyze"}, A);
  c.add("bad arguments", "unknown option", {"analyze", "--motion", c.good_amc_, "--bogus", "1"}, A);
  c.add("bad arguments", "missing value", {"analyze", "--motion"}, A);
  c.add("bad arguments", "--offset abc", {"analyze", "--motion", c.good_amc_, "--offset", "abc"},
        A);
  c.add("bad arguments", "--offset nan", {"analyze", "--motion", c.good_amc_, "--offset", "nan"},
        A);
  c.add("bad arguments", "--offset 1e400",
        {"analyze", "--motion", c.good_amc_, "--offset", "1e400"}, A);
  c.add("bad arguments", "--tempo 0", {"analyze", "--motion", c.good_amc_, "--tempo", "0"}, A);
  c.add("bad arguments", "--tempo inf", {"analyze", "--motion", c.good_amc_, "--tempo", "inf"}, A);
  c.add("bad arguments", "--method foo", {"analyze", "--motion", c.good_amc_, "--method", "foo"},
        A);
  c.add("bad arguments", "--first-beat without --tempo",
        {"analyze", "--motion", c.good_amc_, "--first-beat", "1"}, A);
  c.add("bad arguments", "--skeleton without --motion",
        {"analyze", "--audio", c.good_amc_, "--skeleton", c.good_asf_}, A);
  c.add("bad arguments", "evaluate without --reference",
        {"evaluate", "--analysis", c.good_analysis_}, A);
  c.add("bad arguments", "--tolerance -1",
        {"evaluate", "--analysis", c.good_analysis_, "--reference", c.good_reference_,
         "--tolerance", "-1"},
        A);
  c.add("bad arguments", "export --format bogus",
        {"export", "--session", c.good_session_, "--format", "bogus", "--out", c.out("x")}, A);
  c.add("bad arguments", "export without --out",
        {"export", "--session", c.good_session_, "--format", "csv"}, A);
  c.add("bad arguments", "export --session and --analysis",
        {"export", "--session", c.good_session_, "--analysis", c.good_analysis_, "--format", "csv",
         "--out", c.out("y.csv")},
        A);
  c.add("bad arguments", "synth --duration -5",
        {"synth", "--out", c.out("synth"), "--duration", "-5"}, A);
  c.add("bad arguments", "synth --fps 1e9", {"synth", "--out", c.out("synth"), "--fps", "1e9"}, A);
  c.add("bad arguments", "non-UTF-8 command", {"\xE9\xE9"}, A);
  c.add("bad arguments", "empty option value", {"analyze", "--motion", c.good_amc_, "--offset", ""},
        A);
}

void issue_cases(Corpus& c) {
  // The hostile files of the report this corpus answers, each at its exact bytes.
  c.add("reported", "csv of one space", c.as_motion(c.file("space.csv", " ")), Expect::BadInput);
  c.add("reported", "csv of blank lines", c.as_motion(c.file("blanks.csv", " \n\t\n  \n")),
        Expect::BadInput);
  c.add("reported", "csv header then blank line",
        c.as_motion(c.file("header_blank.csv", "A X A Y A Z\n \n")), Expect::BadInput);
  c.add("reported", "reference {\"keyposes\": [1e400]}",
        c.as_reference(c.file("e400.json", "{\"keyposes\": [1e400]}")), Expect::BadInput, "");
  const std::string eaf_head =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?><ANNOTATION_DOCUMENT><TIME_ORDER><TIME_SLOT "
      "TIME_SLOT_ID=\"ts1\" TIME_VALUE=\"1000\"/></TIME_ORDER><TIER TIER_ID=\"t\"><ANNOTATION>"
      "<ALIGNABLE_ANNOTATION TIME_SLOT_REF1=\"ts1\"><ANNOTATION_VALUE>";
  const std::string eaf_tail =
      "</ANNOTATION_VALUE></ALIGNABLE_ANNOTATION></ANNOTATION></TIER></ANNOTATION_DOCUMENT>";
  c.add("reported", "eaf label &#xD800;",
        c.as_reference(c.file("surrogate.eaf", eaf_head + "&#xD800;" + eaf_tail)),
        Expect::BadInput);
  c.add("reported", "eaf label Latin-1 byte",
        c.as_reference(c.file("latin1.eaf", eaf_head + "caf\xE9" + eaf_tail)), Expect::BadInput);
  c.add("reported", "session 1e400 key pose",
        c.as_session(c.file("kp_e400.json",
                            "{\"schema\": \"keypose.session/1\", \"annotations\": {\"key_poses\": "
                            "[{\"id\": 1, \"time_s\": 1e400, \"status\": \"detected\"}]}}")),
        Expect::BadInput);
}

void garbage(Corpus& c) {
  std::mt19937 random(1919);
  auto noise = [&](std::size_t n) {
    std::string s(n, '\0');
    for (char& ch : s) ch = char(random());
    return s;
  };
  int k = 0;
  for (const std::string ext : {".c3d", ".bvh", ".csv", ".tsv", ".txt"}) {
    c.add("garbage", "random bytes" + ext,
          c.as_motion(c.file("noise" + std::to_string(++k) + ext, noise(4096))), Expect::BadInput);
    c.add("garbage", "zeros" + ext,
          c.as_motion(c.file("zeros" + std::to_string(k) + ext, std::string(4096, '\0'))),
          Expect::BadInput);
  }
  c.add("garbage", "random bytes .wav", c.as_audio(c.file("noise.wav", noise(4096))),
        Expect::BadInput);
  c.add("garbage", "random bytes .amc", c.as_amc(c.file("noise.amc", noise(4096))),
        Expect::BadInput);
  c.add("garbage", "random bytes .asf", c.as_skeleton(c.file("noise.asf", noise(4096))),
        Expect::BadInput);
  c.add("garbage", "random bytes analysis", c.as_analysis(c.file("noise.json", noise(4096))),
        Expect::BadInput);
  c.add("garbage", "random bytes session", c.as_session(c.path("noise.json")), Expect::BadInput);
  c.add("garbage", "random bytes reference .eaf", c.as_reference(c.file("noise.eaf", noise(4096))),
        Expect::BadInput);
  c.add("garbage", "random bytes reference .csv",
        c.as_reference(c.file("noise_ref.csv", noise(4096))), Expect::BadInput);
  c.add("garbage", "NUL inside JSON",
        c.as_session(c.file("nul.json", std::string("{\"schema\"\0:1}", 14))), Expect::BadInput);
  c.add("garbage", "session wrong types",
        c.as_session(c.file("types.json",
                            "{\"schema\": \"keypose.session/1\", \"inputs\": [], "
                            "\"annotations\": 5}")),
        Expect::BadInput);
  c.add("garbage", "session schema 99",
        c.as_session(c.file("v99.json", "{\"schema\": \"keypose.session/99\"}")), Expect::BadInput);
  c.add("garbage", "session schema /999999999999",
        c.as_session(c.file("vbig.json", "{\"schema\": \"keypose.session/999999999999\"}")),
        Expect::BadInput);
  c.add("garbage", "session duplicate ids",
        c.as_session(c.file("dup.json",
                            "{\"schema\": \"keypose.session/1\", \"annotations\": {\"key_poses\": "
                            "[{\"id\": 1, \"time_s\": 1}, {\"id\": 1, \"time_s\": 2}]}}")),
        Expect::BadInput);
  c.add("garbage", "session id 2147483648",
        c.as_session(c.file("bigid.json",
                            "{\"schema\": \"keypose.session/1\", \"annotations\": {\"key_poses\": "
                            "[{\"id\": 2147483648, \"time_s\": 1}]}}")),
        Expect::BadInput);
  c.add("garbage", "session path {percent_encoded: %ZZ}",
        c.as_session(c.file("badpath.json",
                            "{\"schema\": \"keypose.session/1\", \"inputs\": {\"motion\": "
                            "{\"percent_encoded\": \"%ZZ\"}}}")),
        Expect::BadInput);
  c.add("garbage", "analysis motion path {percent_encoded: %}",
        c.as_analysis_export(c.file("badpath_analysis.json",
                                    "{\"schema\": \"keypose.analysis/1\", \"inputs\": {\"motion\": "
                                    "{\"percent_encoded\": \"%\"}}, \"keyposes\": []}")),
        Expect::BadInput);
  c.add("garbage", "analysis invalid UTF-8 string",
        c.as_analysis(
            c.file("badutf8.json", "{\"schema\": \"keypose.analysis/1\", \"x\": \"\xE9\"}")),
        Expect::BadInput);
  c.add("garbage", "params unknown key", c.as_params(c.file("unknown.json", "{\"nope\": 1}")),
        Expect::BadInput);
  c.add("garbage", "params preset bogus", c.as_params(c.file("preset.json", "{\"preset\": \"x\"}")),
        Expect::BadInput);
  c.add("garbage", "reference csv only a header",
        c.as_reference(c.file("header_only.csv", "time\n")), Expect::WorksOrBadInput);
  c.add("garbage", "reference audacity blank line cells",
        c.as_reference(c.file("tabs.txt", "\t\t\n")), Expect::BadInput);
  c.add("garbage", "eaf unknown slot",
        c.as_reference(c.file("slot.eaf",
                              "<ANNOTATION_DOCUMENT><TIME_ORDER/><TIER><ANNOTATION>"
                              "<ALIGNABLE_ANNOTATION TIME_SLOT_REF1=\"x\"/></ANNOTATION>"
                              "</TIER></ANNOTATION_DOCUMENT>")),
        Expect::BadInput);
  c.add("garbage", "eaf billion laughs",
        c.as_reference(c.file("laughs.eaf",
                              "<?xml version=\"1.0\"?><!DOCTYPE l [<!ENTITY a \"aaaaaaaaaa\">"
                              "<!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;\">]><l>&b;</l>")),
        Expect::BadInput);
  c.add("garbage", "session whose motion is garbage",
        {"export", "--session",
         c.file("garbage_motion.json",
                "{\"schema\": \"keypose.session/1\", \"inputs\": "
                "{\"motion\": \"noise1.c3d\"}, \"annotations\": {}}"),
         "--format", "c3d-events", "--out", c.out("events.c3d")},
        Expect::BadInput);
  c.add("garbage", "session whose motion is missing",
        {"export", "--session",
         c.file("missing_motion.json",
                "{\"schema\": \"keypose.session/1\", \"inputs\": "
                "{\"motion\": \"nowhere.c3d\"}, \"annotations\": {}}"),
         "--format", "clips", "--out", c.out("clips")},
        Expect::BadInput);
}

std::vector<Case> make_corpus(Corpus& c) {
  truncations(c);
  empty_files(c);
  wrong_extensions(c);
  huge_counts(c);
  non_finite(c);
  deep_nesting(c);
  utf16(c);
  directories(c);
  names(c);
  bad_arguments(c);
  issue_cases(c);
  garbage(c);
  return c.cases;
}

// ---- running ----

Outcome run(const std::string& keypose, const std::vector<std::string>& args,
            const fs::path& scratch) {
  const fs::path out_file = scratch / "stdout.txt", err_file = scratch / "stderr.txt";
  Outcome o;
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const int out = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = ::open("/dev/null", O_RDONLY);
    if (out < 0 || err < 0 || in < 0) _exit(125);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(keypose.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(keypose.c_str(), argv.data());
    _exit(126);
  }
  int status = 0;
  rusage usage{};
  for (;;) {
    const pid_t done = wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > kTimeoutSeconds && !o.timed_out) {
      kill(pid, SIGKILL);
      o.timed_out = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.peak_mb = double(usage.ru_maxrss) / 1024.0;
  o.cpu_seconds = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                  1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  if (WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  o.err = read_bytes(err_file.string());
  o.out = read_bytes(out_file.string());
  return o;
}

int line_count(const std::string& text) {
  int n = 0;
  for (char ch : text) n += ch == '\n';
  if (!text.empty() && text.back() != '\n') ++n;
  return n;
}

// "" when the outcome keeps the contract, else what is wrong.
std::string problem(const Case& c, const Outcome& o) {
  if (o.timed_out) return "did not finish within " + std::to_string(int(kTimeoutSeconds)) + " s";
  if (o.signal) return "killed by signal " + std::to_string(o.signal);
  const bool one_line = line_count(o.err) == 1 && o.err.size() > 2;
  switch (c.expect) {
    case Expect::BadInput:
      if (o.exit_code != 1) return "exit " + std::to_string(o.exit_code) + ", expected 1";
      if (!one_line) return "stderr is not one line";
      return "";
    case Expect::BadArguments:
      if (o.exit_code != 2) return "exit " + std::to_string(o.exit_code) + ", expected 2";
      if (!one_line && !(c.args.empty() && o.exit_code == 2)) return "stderr is not one line";
      return "";
    case Expect::Works:
      if (o.exit_code != 0) return "exit " + std::to_string(o.exit_code) + ", expected 0";
      if (!c.stdout_needle.empty() && o.out.find(c.stdout_needle) == std::string::npos)
        return "stdout lacks \"" + c.stdout_needle + "\"";
      return "";
    case Expect::WorksOrBadInput:
      if (o.exit_code == 0) return "";
      if (o.exit_code != 1) return "exit " + std::to_string(o.exit_code) + ", expected 0 or 1";
      if (!one_line) return "stderr is not one line";
      return "";
  }
  return "";
}

const char* expect_text(Expect e) {
  switch (e) {
    case Expect::BadInput:
      return "1";
    case Expect::BadArguments:
      return "2";
    case Expect::Works:
      return "0";
    case Expect::WorksOrBadInput:
      return "0/1";
  }
  return "?";
}

// Printable in a Markdown table cell: bytes that are not UTF-8 as \xNN, '|' escaped.
std::string cell(const std::string& text, std::size_t max = 90) {
  const std::string s = kp::readable_text(text);
  std::string out;
  for (unsigned char ch : s) {
    if (ch == '\n') break;
    if (ch == '|')
      out += "\\|";
    else if (ch < 0x20 || ch == 0x7F)
      out += ' ';
    else
      out += char(ch);
    if (out.size() >= max) {
      out += "...";
      break;
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 || (std::string(argv[1]) != "check" && std::string(argv[1]) != "report")) {
    std::fprintf(stderr, "usage: malformed_corpus check|report DIR KEYPOSE\n");
    return 2;
  }
  const bool report = std::string(argv[1]) == "report";
  // Most cases are cut from the real files of ../shared/data: without them there is no corpus.
  if (!fs::is_directory(KP_SHARED_DATA_DIR)) {
    std::printf("needs the real files of %s, which is not there: skipped\n", KP_SHARED_DATA_DIR);
    return 77;
  }
  Corpus corpus{fs::path(argv[2])};
  const std::string keypose = fs::absolute(argv[3]).string();
  const std::vector<Case> cases = make_corpus(corpus);
  const fs::path scratch = fs::path(argv[2]) / "run";
  fs::create_directories(scratch);
  int failures = 0;
  double slowest = 0, slowest_cpu = 0, largest = 0;
  if (report)
    std::printf(
        "| # | group | case | expected | exit | CPU (s) | wall (s) | peak (MB) | stderr |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const Outcome o = run(keypose, c.args, scratch);
    const std::string wrong = problem(c, o);
    slowest = std::max(slowest, o.seconds);
    slowest_cpu = std::max(slowest_cpu, o.cpu_seconds);
    largest = std::max(largest, o.peak_mb);
    if (!wrong.empty()) {
      ++failures;
      std::fprintf(stderr, "FAIL %s: %s (stderr: %s)\n", c.name.c_str(), wrong.c_str(),
                   cell(o.err, 300).c_str());
    }
    if (report)
      std::printf("| %zu | %s | %s | %s | %s | %.3f | %.3f | %.1f | %s |\n", i + 1, c.group.c_str(),
                  cell(c.name).c_str(), expect_text(c.expect),
                  o.signal ? ("signal " + std::to_string(o.signal)).c_str()
                           : std::to_string(o.exit_code).c_str(),
                  o.cpu_seconds, o.seconds, o.peak_mb, cell(o.err).c_str());
  }
  std::printf(
      "%s%zu cases, %d broke the contract; most CPU %.3f s, slowest %.3f s wall, largest "
      "peak %.1f MB\n",
      report ? "\n" : "", cases.size(), failures, slowest_cpu, slowest, largest);
  return failures == 0 ? 0 : 1;
}
