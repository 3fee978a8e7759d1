#pragma once
// Reading a reference annotation of key poses (a master's manual, a synthetic truth file, a
// reviewed session) for scoring: JSON, CSV/TSV, or Audacity labels.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kp {

struct KeyPoseReference {
  std::string format;                   // "json", "csv", "audacity"
  std::vector<double> times_s;          // ascending
  std::optional<double> beat_period_s;  // when the file states one (JSON "tempo")
};

// By extension: .json; .csv and .tsv (a column named time/time_s/seconds, else the first numeric
// column; a header line is optional; cells quoted as RFC 4180); .txt and .labels (Audacity:
// "start<TAB>end<TAB>label", the start is the key pose). JSON: {"keyposes": [...]} (or
// "key_poses", or a bare array) of numbers or objects with "time_s" or "time". Rejected key poses
// are skipped, so a reviewed export scores what the master kept: JSON objects with "status":
// "rejected", CSV rows whose "status" column says so, Audacity labels that is_rejected_label().
// Throws FileError naming file, position, reason.
KeyPoseReference read_key_pose_reference(const std::string& path);

// A label or status cell that marks a rejected key pose, as Keypose Studio's exports write it:
// "rejected", or "rejected: note".
bool is_rejected_label(std::string_view label);

}  // namespace kp
