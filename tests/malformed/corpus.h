#pragma once
// What the malformed-file corpus's parts share (tests/malformed/README.md): a case (the arguments
// of one `keypose` run and the contract it must keep), the corpus folder the cases write their
// files into, and the byte helpers that make them. The cases are made by kind of input in
// cases_*.cpp; malformed_corpus.cpp runs them.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/path_json.h"

namespace kp::malformed {

namespace fs = std::filesystem;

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
  std::string needle;  // a text stdout (Works) or stderr (BadInput) must contain ("" = anything)
};

inline std::string shared(const std::string& relative) {
  return std::string(KP_SHARED_DATA_DIR) + "/" + relative;
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

inline std::string utf16le(const std::string& ascii) {
  std::string out = "\xFF\xFE";
  for (char c : ascii) out += c, out += '\0';
  return out;
}

inline std::string nested(const std::string& open, const std::string& close, int depth,
                          const std::string& inner = "") {
  std::string s;
  s.reserve((open.size() + close.size()) * std::size_t(depth) + inner.size());
  for (int i = 0; i < depth; ++i) s += open;
  s += inner;
  for (int i = 0; i < depth; ++i) s += close;
  return s;
}

inline void put16(std::string& b, std::size_t at, uint16_t v) {
  b[at] = char(v & 0xFF);
  b[at + 1] = char(v >> 8);
}
inline void put_float(std::string& b, std::size_t at, float v) {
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

// The cases, by kind of input (each adds to c.cases).
void truncations(Corpus& c);       // cases_files.cpp
void empty_files(Corpus& c);       // cases_files.cpp
void wrong_extensions(Corpus& c);  // cases_files.cpp
void huge_counts(Corpus& c);       // cases_files.cpp
void non_finite(Corpus& c);        // cases_values.cpp
void deep_nesting(Corpus& c);      // cases_values.cpp
void utf16(Corpus& c);             // cases_values.cpp
void directories(Corpus& c);       // cases_paths.cpp
void names(Corpus& c);             // cases_paths.cpp
void bad_arguments(Corpus& c);     // cases_paths.cpp
void issue_cases(Corpus& c);       // cases_regressions.cpp
void garbage(Corpus& c);           // cases_regressions.cpp

// Every case (cases_regressions.cpp).
std::vector<Case> make_corpus(Corpus& c);

}  // namespace kp::malformed
