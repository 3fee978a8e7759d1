#pragma once
// Two performances of the same dance compared beat by beat (a student against the master, the
// male and female Aizu-bandaisan of the paper). Their beats are aligned (beat index with a
// constant shift when the tempos match, dynamic time warping over the beat grid when they
// drift), which maps every moment of A to the moment of B that dances the same thing. Then:
// the difference of each limb over time (B scaled to A's body size, hands in the body frame,
// feet in the body's levelled frame, the CoM height), and A's key poses matched to B's: which
// B hit, and how early or late B's body arrives (the lag that best aligns the two dancers'
// normalised part speeds around the key pose, to a fraction of a frame), in ms and in beats.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "analysis/analysis_result.h"
#include "motion/body_model.h"
#include "motion/motion_processing.h"

namespace kp {

// What the comparison reads of one analysed performance (all borrowed, motion clock).
struct PerformanceView {
  const ProcessedMotion* motion = nullptr;
  const BodyModel* body = nullptr;
  const BeatTrack* beats = nullptr;
  std::vector<double> key_poses_s;  // the key poses to match (reviewed or detected), ascending
};

struct ComparisonSettings {
  double same_tempo_tolerance = 0.03;  // tempos within this fraction: align by beat index
  int max_beat_shift = 32;             // index alignment: B's beats may be shifted this far
  double match_window_beats = 0.5;     // B's key pose must lie this close to A's mapped time
  double lag_window_beats = 0.25;      // the speeds are compared this far either side
  double max_lag_beats = 0.4;          // B may arrive at most this early or late
  double difference_rate_hz = 30.0;    // samples per second of the limb differences
};

inline constexpr int kComparedLimbCount = 5;
inline constexpr std::array<const char*, kComparedLimbCount> kComparedLimbKeys = {
    "left_hand", "right_hand", "left_foot", "right_foot", "com_height"};

struct BeatAlignment {
  std::string method;  // "index" (tempos match: a constant shift) or "dtw"; "" when impossible
  double tempo_ratio = 1.0;                // B's beat period / A's
  int shift = 0;                           // index: B's beat i + shift dances A's beat i
  std::vector<std::pair<int, int>> pairs;  // (A beat, B beat), both ascending
};

struct KeyPoseMatch {
  double a_time_s = 0.0;
  double b_expected_s = 0.0;        // A's time mapped onto B's clock by the beat alignment
  std::optional<double> b_time_s;   // B's matching key pose, when B has one (a hit)
  std::optional<double> lag_s;      // how late (+) B's body arrives, when measurable
  std::optional<double> lag_beats;  // the same in B's beat periods
};

struct LimbDifferenceSample {
  double a_time_s = 0.0, b_time_s = 0.0;
  std::array<float, kComparedLimbCount> metres{};  // NaN where either dancer's limb is unknown
};

struct PerformanceComparison {
  BeatAlignment alignment;
  std::vector<KeyPoseMatch> key_poses;  // one per A key pose within the aligned span
  std::vector<LimbDifferenceSample> differences;
  double b_scale = 1.0;  // B's positions are multiplied by this to be of A's body size
  int hits = 0;
  double mean_abs_lag_s = 0.0;  // over the measured lags

  // A time on A's clock mapped to B's (linear between aligned beats); nullopt outside them.
  std::optional<double> b_time(double a_time_s) const;
  std::vector<double> a_beats, b_beats;  // the two beat grids the alignment refers to
};

// Throws std::invalid_argument when either view lacks motion, a body or beats.
PerformanceComparison compare_performances(const PerformanceView& a, const PerformanceView& b,
                                           const ComparisonSettings& settings = {});

// The comparison as JSON (schema keypose.comparison/1) and as CSV tables: one row per A key
// pose, one row per difference sample.
inline constexpr const char* kComparisonSchema = "keypose.comparison/1";
nlohmann::json comparison_to_json(const PerformanceComparison& comparison);
std::string key_pose_matches_csv(const PerformanceComparison& comparison);
std::string limb_differences_csv(const PerformanceComparison& comparison);

}  // namespace kp
