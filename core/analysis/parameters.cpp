#include "analysis/parameters.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kp {
namespace {

// The paper (section 4.2) names its thresholds but gives no values; its `paper_value` is then the
// same number as the default, and what differs in the `paper` preset is the rule variant. Where the
// paper does state a value (the ±t_rhythm/10 window, "two of three limbs") it is given here.
std::vector<ParameterSpec> make_specs() {
  std::vector<ParameterSpec> s;
  auto add = [&s](const char* key, const char* group, const char* label, const char* unit,
                  const char* description, Stage stage, double min, double max, double step,
                  double default_value, double paper_value) {
    s.push_back(ParameterSpec{key, group, label, unit, description, stage, min, max, step,
                              default_value, paper_value});
  };
  // Beats (audio stage, and the search range of a rhythm estimated from the motion).
  add("beats.min_bpm", "beats", "Slowest tempo", "BPM",
      "Slowest tempo the beat tracker considers, for music and for a rhythm read from the motion.",
      Stage::Audio, 30, 200, 1, 60, 60);
  add("beats.max_bpm", "beats", "Fastest tempo", "BPM", "Fastest tempo the beat tracker considers.",
      Stage::Audio, 60, 300, 1, 200, 200);
  // Motion stage: filtering, gaps, and how speeds are scaled to the performance.
  add("motion.lowpass_hz", "motion", "Low-pass cut-off", "Hz",
      "Zero-phase Butterworth cut-off applied to every point before speeds are taken.",
      Stage::Motion, 1, 30, 0.5, 6, 6);
  add("motion.max_gap_fill_s", "motion", "Longest gap filled", "s",
      "Marker gaps up to this long are interpolated; longer ones give no candidates.",
      Stage::Motion, 0, 2, 0.05, 0.2, 0.2);
  add("motion.reference_percentile", "motion", "Reference speed percentile", "%",
      "Each part's thresholds are fractions of this percentile of its own speed, so slow and fast "
      "dances need no tuning.",
      Stage::Motion, 50, 100, 1, 95, 95);
  // Rhythm refinement.
  add("rule.beat_window", "rule", "Beat window", "×t_rhythm",
      "A part supports a beat when its stop lies within ± this fraction of the (local) beat "
      "period of it.",
      Stage::Rules, 0.02, 0.5, 0.01, 0.1, 0.1);
  add("rule.min_limbs", "rule", "Limbs needed", "count",
      "How many of {left hand, right hand, feet} must stop at a beat (with the CoM) for a key "
      "pose.",
      Stage::Rules, 1, 3, 1, 2, 2);
  add("rule.arrival_window", "rule", "Arrival window", "×t_rhythm",
      "Default variant: a limb must have come to rest within this many beat periods before the "
      "beat, so a pose held over several beats is one key pose, not one per beat.",
      Stage::Rules, 0.1, 8, 0.1, 1.0, 1.0);
  // The default variant's departures from the paper, each switchable to measure what it buys
  // (bench/README.md, "Analysis"). The paper variant has them all off.
  add("rule.hand_spans", "rule", "Hands: still spans", "on/off",
      "Default variant: a hand supports a beat when it is still anywhere in the window (the flat "
      "bottom of a minimum-jerk stop), not only when its arg-min falls there.",
      Stage::Rules, 0, 1, 1, 1, 0);
  add("rule.body_spans", "rule", "CoM and feet: stillness", "on/off",
      "Default variant: the CoM and the feet support a beat when they are still in its window, "
      "however long they have been still (long stillness while only the arms dance).",
      Stage::Rules, 0, 1, 1, 1, 0);
  add("rule.local_period", "rule", "Local beat period", "on/off",
      "Default variant: each beat's window follows the local beat period (tempo drift).",
      Stage::Rules, 0, 1, 1, 1, 0);
  add("rule.require_arrival", "rule", "Require an arrival", "on/off",
      "Default variant: some limb must come to rest for the beat (within the arrival window), so a "
      "held pose is one key pose.",
      Stage::Rules, 0, 1, 1, 1, 0);
  add("rule.tempo_guard", "rule", "Half-tempo guard", "on/off",
      "Default variant: when the dancer stops halfway between the beats about as often as on "
      "them, the beat tracker has halved the tempo and the grid is doubled.",
      Stage::Rules, 0, 1, 1, 1, 0);
  add("rule.body_dips", "rule", "Body slows on the beat", "on/off",
      "For dances that rarely stop: a key pose also where the whole body slows down on a beat "
      "without coming to rest (a boundary between two movements).",
      Stage::Rules, 0, 1, 1, 0, 0);
  add("rule.dip_depth", "rule", "Slowing depth", "%",
      "With the rule above: the body's lowest speed in the beat's window must be at most this "
      "percentage of its highest speed within a beat before and after.",
      Stage::Rules, 5, 95, 1, 45, 45);
  // Hands (body frame) and the centre of mass: stops.
  add("hands.stop_ratio", "hands", "Hand stop speed", "×reference",
      "A hand is stopped while slower than this fraction of its reference speed.", Stage::Rules,
      0.01, 0.8, 0.01, 0.08, 0.08);
  add("hands.peak_ratio", "hands", "Hand peak speed", "×reference",
      "Paper rules: two hand minima are separate stops only if the hand moves faster than this "
      "fraction between them.",
      Stage::Rules, 0.05, 1.0, 0.01, 0.4, 0.4);
  add("hands.stop_floor", "hands", "Hand noise floor", "m/s",
      "The hand stop speed is never below this, so marker noise alone is not motion.", Stage::Rules,
      0.0, 0.5, 0.005, 0.04, 0.04);
  add("com.stop_ratio", "com", "CoM stop speed", "×reference",
      "The centre of mass is stopped while slower than this fraction of its reference speed.",
      Stage::Rules, 0.01, 0.8, 0.01, 0.2, 0.2);
  add("com.peak_ratio", "com", "CoM peak speed", "×reference",
      "Paper rules: two CoM minima are separate stops only if the CoM moves faster than this "
      "fraction between them.",
      Stage::Rules, 0.05, 1.0, 0.01, 0.4, 0.4);
  add("com.stop_floor", "com", "CoM noise floor", "m/s",
      "The CoM stop speed is never below this (a still body's CoM still jitters).", Stage::Rules,
      0.0, 0.5, 0.005, 0.03, 0.03);
  // Feet (world frame): movements.
  add("feet.move_ratio", "feet", "Foot moving speed", "×reference",
      "A foot is moving while faster than this fraction of its reference speed.", Stage::Rules,
      0.01, 0.8, 0.01, 0.15, 0.15);
  add("feet.move_floor", "feet", "Foot noise floor", "m/s",
      "The foot moving speed is never below this, so a planted foot's jitter is not a step.",
      Stage::Rules, 0.0, 0.5, 0.005, 0.05, 0.05);
  add("feet.min_distance", "feet", "Shortest step", "m",
      "A foot movement counts only if the foot travels farther than this.", Stage::Rules, 0.0, 0.5,
      0.005, 0.05, 0.05);
  // The dance's structure: classes of the same movement among the primitives (beyond the paper,
  // which points to DTW clustering of movements; analysis/primitive_classes.h).
  add("structure.class_distance", "structure", "Same movement within", "m",
      "Two primitives are the same movement when their hand, foot, waist and CoM-height paths "
      "differ by at most this (RMS over limbs, at the same fractions of their duration).",
      Stage::Rules, 0.01, 1.0, 0.005, 0.12, 0.12);
  add("structure.duration_ratio", "structure", "Longest duration ratio", "ratio",
      "Primitives whose lengths in beats differ by more than this factor are never the same "
      "movement.",
      Stage::Rules, 1.0, 4.0, 0.05, 1.35, 1.35);
  add("structure.mirrors", "structure", "Mirrored repeats", "on/off",
      "A movement danced with left and right swapped joins the class it mirrors (written A').",
      Stage::Rules, 0, 1, 1, 1, 1);
  add("structure.mirror_ratio", "structure", "Mirror evidence", "ratio",
      "A repeat counts as mirrored when its mirror image is closer than this fraction of its "
      "distance as danced (symmetric movements stay unmirrored).",
      Stage::Rules, 0.1, 1.0, 0.05, 0.7, 0.7);
  return s;
}

}  // namespace

const std::vector<ParameterSpec>& parameter_specs() {
  static const std::vector<ParameterSpec> specs = make_specs();  // immutable table, not state
  return specs;
}

const ParameterSpec* find_parameter_spec(const std::string& key) {
  for (const auto& spec : parameter_specs())
    if (spec.key == key) return &spec;
  return nullptr;
}

Parameters::Parameters() {
  for (const auto& spec : parameter_specs()) values_[spec.key] = spec.default_value;
}

std::vector<std::string> Parameters::preset_names() {
  return {"default", "paper", "slow", "fast", "continuous"};
}

Parameters Parameters::preset(const std::string& name) {
  Parameters p;
  if (name == "default") return p;
  if (name == "paper") {
    for (const auto& spec : parameter_specs()) p.values_[spec.key] = spec.paper_value;
    p.variant_ = "paper";
    return p;
  }
  // The thresholds already follow each part's speed distribution; the slow and fast presets only
  // move the tempo range and the stop speeds, for dances far from the defaults' middle.
  if (name == "slow") {
    p.set("beats.min_bpm", 40);
    p.set("beats.max_bpm", 120);
    p.set("hands.stop_ratio", 0.12);
    p.set("com.stop_ratio", 0.15);
    return p;
  }
  if (name == "fast") {
    p.set("beats.min_bpm", 80);
    p.set("beats.max_bpm", 240);
    p.set("hands.stop_ratio", 0.2);
    p.set("com.stop_ratio", 0.25);
    p.set("rule.beat_window", 0.12);
    return p;
  }
  // Dances that rarely stop (bench/README.md, "Harder sets"): the primitive boundaries where the
  // body only slows on a beat count as key poses too.
  if (name == "continuous") {
    p.set("rule.body_dips", 1);
    return p;
  }
  throw std::invalid_argument("unknown parameter preset '" + name +
                              "' (expected default, paper, slow, fast or continuous)");
}

double Parameters::get(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw std::invalid_argument("unknown parameter '" + key + "'");
  return it->second;
}

void Parameters::set(const std::string& key, double value) {
  const ParameterSpec* spec = find_parameter_spec(key);
  if (!spec) throw std::invalid_argument("unknown parameter '" + key + "'");
  if (!std::isfinite(value)) throw std::invalid_argument("parameter '" + key + "' is not finite");
  values_[key] = std::clamp(value, spec->min, spec->max);
}

nlohmann::json Parameters::to_json() const {
  nlohmann::json values = nlohmann::json::object();
  for (const auto& [key, value] : values_) values[key] = value;
  return {{"variant", variant_}, {"values", values}};
}

// Accepted shapes: {"preset": "paper", "variant": "...", "values": {key: number}} where every
// member is optional, or a flat {key: number} object (with optional "preset"/"variant").
Parameters Parameters::from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("parameters must be a JSON object");
  Parameters p;
  if (j.contains("preset")) {
    if (!j["preset"].is_string()) throw std::invalid_argument("\"preset\" must be a string");
    p = preset(j["preset"].get<std::string>());
  }
  if (j.contains("variant")) {
    const auto& v = j["variant"];
    if (!v.is_string() || (v != "default" && v != "paper"))
      throw std::invalid_argument("\"variant\" must be \"default\" or \"paper\"");
    p.variant_ = v.get<std::string>();
  }
  auto take = [&p](const std::string& key, const nlohmann::json& value) {
    const ParameterSpec* spec = find_parameter_spec(key);
    if (!spec) throw std::invalid_argument("unknown parameter '" + key + "'");
    if (!value.is_number()) throw std::invalid_argument("parameter '" + key + "' must be a number");
    const double v = value.get<double>();
    if (!std::isfinite(v) || v < spec->min || v > spec->max)
      throw std::invalid_argument("parameter '" + key + "' = " + value.dump() + " is outside [" +
                                  nlohmann::json(spec->min).dump() + ", " +
                                  nlohmann::json(spec->max).dump() + "]");
    p.values_[key] = v;
  };
  for (const auto& [key, value] : j.items()) {
    if (key == "preset" || key == "variant") continue;
    if (key == "values") {
      if (!value.is_object()) throw std::invalid_argument("\"values\" must be an object");
      for (const auto& [k, v] : value.items()) take(k, v);
      continue;
    }
    take(key, value);
  }
  return p;
}

}  // namespace kp
