#pragma once
// What `keypose batch` analyses: the performances found in folders (music and motion paired by
// file stem) or listed in a manifest CSV, split into shards, and whether an earlier run's output
// is still current (the same inputs, parameters and program version).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/analysis_run.h"

namespace kp::cli {

struct BatchItem {
  std::string name;  // the output's path under --out, without ".analysis.json" ("take1/aizu")
  AnalysisFiles files;
  std::optional<std::string> offset;  // a manifest's offset ("0.25" or "auto"); none: --offset
  std::string params;                 // a manifest's --params file; "" = the command's
  std::vector<std::string> notes;     // what the pairing left out or assumed
};

// Every performance under the folders (recursively), one per file stem: a music file (what
// libsndfile decodes) and a motion file (.c3d, .bvh, .amc, .csv, .tsv; .txt is left out, as it
// is usually notes or labels) of the same stem in the same folder. A stem with only one of them
// is analysed alone, with a note. Sorted by name, so every shard of every machine sees the same
// list. FileError for a folder that cannot be read.
// Files under `skip` (the batch's own --out, when it lies inside a folder) are never inputs.
std::vector<BatchItem> plan_from_folders(const std::vector<std::string>& folders,
                                         const std::string& skip = {});

// A manifest CSV with a header naming its columns: music, motion, skeleton, offset, params and
// name (all optional but one of music and motion per row). Relative paths are taken from the
// manifest's folder. FileError naming the line for a malformed one.
std::vector<BatchItem> plan_from_manifest(const std::string& path);

// The k-th (1-based) of n shards: every n-th item, starting at the k-th.
std::vector<BatchItem> shard_of(const std::vector<BatchItem>& items, int k, int n);

// What an output was made from: each input's absolute path, size and modification time (the
// files as analysed, a row's own mapping included, and its params file), the parameters, the
// offset and method asked for and the program version.
nlohmann::json input_fingerprint(const AnalysisFiles& files, const std::string& params_file,
                                 const nlohmann::json& parameters, const std::string& offset,
                                 const std::string& method);

// The analysis written at `path` records `fingerprint` (a readable file of this program whose
// "batch" member equals it).
bool output_is_current(const std::string& path, const nlohmann::json& fingerprint);

}  // namespace kp::cli
