#pragma once
// Every threshold of the method, by key, with units, range, default and the paper's value. The
// table drives the command line's --params file, the session file and the UI's parameter panel,
// so a new parameter appears everywhere by adding one row.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace kp {

// Which stage a parameter feeds; changing it re-runs that stage and the ones after it.
enum class Stage { Audio = 0, Motion = 1, Rules = 2 };

struct ParameterSpec {
  std::string key;          // e.g. "hand.stop_speed_ratio"
  std::string group;        // "beats", "motion", "hands", "feet", "com", "rule"
  std::string label;        // short English label (the UI translates it)
  std::string unit;         // "m/s", "s", "ratio", "BPM", "Hz", "×t_rhythm", ...
  std::string description;  // one sentence: what it does
  Stage stage = Stage::Rules;
  double min = 0.0, max = 1.0, step = 0.01;
  double default_value = 0.0;
  double paper_value = 0.0;  // value in the `paper` preset
};

const std::vector<ParameterSpec>& parameter_specs();
const ParameterSpec* find_parameter_spec(const std::string& key);

// A complete parameter set: one value per spec key, plus the rule variant.
class Parameters {
public:
  Parameters();                                       // the defaults
  static Parameters preset(const std::string& name);  // "default", "paper", "slow", "fast",
                                                      // "continuous"
  static std::vector<std::string> preset_names();

  double get(const std::string& key) const;
  void set(const std::string& key, double value);  // clamps to the spec's range; unknown key throws
  const std::map<std::string, double>& values() const { return values_; }

  // "default" or "paper": which rule variant runs (the paper's literal rules, or the robust ones).
  const std::string& variant() const { return variant_; }
  void set_variant(std::string variant) { variant_ = std::move(variant); }

  nlohmann::json to_json() const;
  // Unknown keys and out-of-range values are reported in the exception (std::invalid_argument).
  static Parameters from_json(const nlohmann::json& j);

  bool operator==(const Parameters&) const = default;

private:
  std::map<std::string, double> values_;
  std::string variant_ = "default";
};

}  // namespace kp
