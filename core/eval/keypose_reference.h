#pragma once
// Reading a reference annotation of key poses (a master's manual, a synthetic truth file, a
// reviewed session) for scoring: JSON, CSV/TSV, or Audacity labels.
#include <optional>
#include <string>
#include <vector>

namespace kp {

struct KeyPoseReference {
  std::string format;                   // "json", "csv", "audacity"
  std::vector<double> times_s;          // ascending
  std::optional<double> beat_period_s;  // when the file states one (JSON "tempo")
};

// By extension: .json; .csv and .tsv (a column named time/time_s/seconds, else the first numeric
// column; a header line is optional); .txt and .labels (Audacity: "start<TAB>end<TAB>label", the
// start is the key pose). JSON: {"keyposes": [...]} (or "key_poses", or a bare array) of numbers
// or objects with "time_s" or "time"; objects with "status": "rejected" are skipped, so a
// reviewed session scores what the master kept. Throws FileError naming file, position, reason.
KeyPoseReference read_keypose_reference(const std::string& path);

}  // namespace kp
