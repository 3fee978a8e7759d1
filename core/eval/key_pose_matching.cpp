#include "eval/key_pose_matching.h"

#include <algorithm>
#include <numeric>

namespace kp {

KeyPoseScore score_keyposes(const std::vector<double>& detected,
                            const std::vector<double>& reference, double tolerance_s) {
  KeyPoseScore s;
  s.reference_count = int(reference.size());
  s.detected_count = int(detected.size());
  s.match.assign(detected.size(), -1);
  std::vector<int> di(detected.size()), ri(reference.size());
  std::iota(di.begin(), di.end(), 0);
  std::iota(ri.begin(), ri.end(), 0);
  std::sort(di.begin(), di.end(), [&](int a, int b) { return detected[a] < detected[b]; });
  std::sort(ri.begin(), ri.end(), [&](int a, int b) { return reference[a] < reference[b]; });
  std::size_t j = 0;
  for (int r : ri) {
    const double t = reference[r];
    while (j < di.size() && detected[di[j]] < t - tolerance_s) ++j;  // too early for any later r
    if (j < di.size() && detected[di[j]] <= t + tolerance_s) {
      s.match[di[j]] = r;
      ++s.hits;
      ++j;
    }
  }
  s.false_detections = s.detected_count - s.hits;
  s.misses = s.reference_count - s.hits;
  if (s.reference_count > 0) s.detection_rate = double(s.hits) / s.reference_count;
  if (s.detected_count > 0) s.precision = double(s.hits) / s.detected_count;
  if (s.reference_count + s.detected_count > 0)
    s.f1 = 2.0 * s.hits / double(s.reference_count + s.detected_count);
  return s;
}

}  // namespace kp
