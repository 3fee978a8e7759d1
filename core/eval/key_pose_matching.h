#pragma once
// Scoring detected key poses against a reference (the paper's Tables 1-3): each reference key pose
// is matched to at most one detection within a tolerance, one to one.
#include <vector>

namespace kp {

struct KeyPoseScore {
  int reference_count = 0;      // 真値: key poses in the reference
  int detected_count = 0;       // 総検出数: key poses detected
  int hits = 0;                 // 正解数: detections matched to a reference key pose
  int false_detections = 0;     // 過検出数: detections matched to none
  int misses = 0;               // reference key poses matched to none
  double detection_rate = 0.0;  // hits / reference_count (検出率; 0 when there is no reference)
  double precision = 0.0;       // hits / detected_count
  double f1 = 0.0;              // 2 hits / (reference_count + detected_count)
  // For each detection, the index of its reference key pose, or -1 (a false detection).
  std::vector<int> match;
};

// Both inputs in seconds on the same clock, any order. A maximum one-to-one matching: on a line
// with a common tolerance, taking pairs in time order (each reference with the earliest unused
// detection within reach) is optimal.
KeyPoseScore score_keyposes(const std::vector<double>& detected,
                            const std::vector<double>& reference, double tolerance_s);

// The paper-free default tolerance: a quarter of the beat period.
inline double default_keypose_tolerance(double beat_period_s) {
  return 0.25 * beat_period_s;
}

}  // namespace kp
