#include "review/snap_model.h"

#include <algorithm>
#include <cmath>

namespace kp::ui {
namespace {

// Keeps the nearest candidate within the tolerance; on equal distance the earlier kind (lower
// rank) wins, so a beat beats a key pose beats a subdivision.
struct Best {
  SnapTarget target;
  double distance = 0.0;
  int rank = 0;
  bool found = false;

  void offer(double pointer, double tolerance, SnapTarget candidate, int candidate_rank) {
    const double d = std::abs(candidate.time_s - pointer);
    if (d > tolerance) return;
    if (!found || d < distance || (d == distance && candidate_rank < rank)) {
      target = candidate;
      distance = d;
      rank = candidate_rank;
      found = true;
    }
  }
};

}  // namespace

SnapTarget SnapModel::snap(double time_s, double tolerance_s, bool free_move,
                           int exclude_key_pose_id, int exclude_beat_id) const {
  SnapTarget raw{time_s, SnapKind::None, 0, 0};
  if (free_move || !document_ || !std::isfinite(time_s)) return raw;
  const double tolerance = std::max(0.0, tolerance_s);
  Best best;

  // Beats are sorted: look only at the few around the pointer.
  const std::vector<Beat>& beats = document_->beats();
  const auto upper = std::upper_bound(beats.begin(), beats.end(), time_s,
                                      [](double t, const Beat& b) { return t < b.time_s; });
  const std::ptrdiff_t at = upper - beats.begin();
  for (std::ptrdiff_t i = std::max<std::ptrdiff_t>(0, at - 2);
       i < std::min<std::ptrdiff_t>(std::ptrdiff_t(beats.size()), at + 2); ++i) {
    const Beat& b = beats[i];
    if (options_.beats && b.id != exclude_beat_id)
      best.offer(time_s, tolerance, {b.time_s, SnapKind::Beat, b.id, 0}, 0);
    // Subdivisions of the interval from this beat to the next (the dragged beat still counts as
    // an end of an interval: its subdivisions move with it only after the drag).
    const int n = options_.subdivisions;
    if (n >= 2 && i + 1 < std::ptrdiff_t(beats.size())) {
      const double start = b.time_s, length = beats[i + 1].time_s - b.time_s;
      for (int k = 1; k < n; ++k)
        best.offer(time_s, tolerance, {start + length * k / n, SnapKind::Subdivision, 0, k}, 2);
    }
  }
  if (options_.key_poses) {
    for (const KeyPose& k : document_->key_poses()) {
      if (k.id == exclude_key_pose_id || !k.active()) continue;
      best.offer(time_s, tolerance, {k.time_s, SnapKind::KeyPose, k.id, 0}, 1);
    }
  }
  if (best.found) return best.target;

  if (options_.frames && document_->frame_rate > 0) {
    const double rate = document_->frame_rate, start = document_->motion_start_s;
    // The nearest frame is always within half a frame: a drag that reaches no musical target
    // still lands on a frame, where a pose exists.
    return {start + std::round((time_s - start) * rate) / rate, SnapKind::Frame, 0, 0};
  }
  return raw;
}

}  // namespace kp::ui
