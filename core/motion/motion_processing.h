#pragma once
// From a raw clip to what the method works on (docs/method.md; paper 4.1): short gaps filled,
// zero-phase low-pass filtered, the centre of mass, the body-centred frame and the five speed
// curves in m/s. Long gaps stay gaps: their frames are marked and no candidate may come from them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <vector>

#include <Eigen/Core>

#include "motion/body_model.h"
#include "motion/landmark_tracks.h"
#include "motion/motion_clip.h"
#include "motion/speed_curves.h"

namespace kp {

// Pchip: monotone piecewise-cubic Hermite (Fritsch-Carlson tangents), never overshoots the ends.
// Cubic: cubic Hermite with finite-difference (Catmull-Rom) tangents, smoother through turns.
enum class GapFillMethod { Pchip, Cubic };

struct MotionProcessingParams {
  double lowpass_hz = 6.0;      // Butterworth cut-off; <= 0 or >= Nyquist disables filtering
  int filter_order = 2;         // per pass; forward-backward doubles it (zero phase)
  double max_gap_fill_s = 0.2;  // gaps up to this long are interpolated; longer ones stay gaps
  GapFillMethod gap_fill = GapFillMethod::Pchip;
};

// Body-centred frame at one frame: origin at the waist; x from the right to the left shoulder;
// z towards the head (orthogonalised against x); y = z cross x (forward).
struct BodyFrame {
  Eigen::Vector3f origin = Eigen::Vector3f::Constant(NAN);
  Eigen::Matrix3f axes = Eigen::Matrix3f::Identity();  // columns x, y, z in world coordinates
  bool valid() const { return !std::isnan(origin.x()); }
};

struct ProcessedMotion {
  // The clip's frame rate, start, frame count, point names and events. Its xyz is empty: the
  // filtered markers are not kept (a 60-minute capture's are 200 MB); what the later stages
  // read of them is in `limbs`.
  MotionClip clip;
  // The hands and feet, gap-filled (short gaps) and zero-phase filtered (the classes of the
  // primitives and the comparison of two performances read them); empty where the body has none.
  LandmarkTracks limbs;
  std::vector<Eigen::Vector3f> com;    // per frame, world, metres; NaN in a long gap
  std::vector<BodyFrame> body_frames;  // per frame
  SpeedCurves speeds;                  // m/s; valid = 0 inside long gaps of the points they use
  // Per point, the gaps longer than max_gap_fill_s (left open), as [first, end) frames, in order.
  struct FrameSpan {
    int first = 0, end = 0;
  };
  std::vector<std::vector<FrameSpan>> long_gaps;
  int filled_gap_count = 0;        // gaps interpolated
  int long_gap_count = 0;          // gaps left open
  bool com_from_segments = false;  // true: de Leva segment model; false: sparse fallback

  // A limb's position (hands and feet), NaN where the body has none or in a gap.
  Eigen::Vector3f limb(Landmark l, int frame) const {
    const std::vector<Eigen::Vector3f>& t = limbs[l];
    return std::size_t(frame) < t.size() ? t[std::size_t(frame)] : Eigen::Vector3f::Constant(NAN);
  }

  bool in_long_gap(int frame, int point) const {
    if (std::size_t(point) >= long_gaps.size()) return false;
    const std::vector<FrameSpan>& g = long_gaps[std::size_t(point)];
    const auto after = std::upper_bound(g.begin(), g.end(), frame,
                                        [](int f, const FrameSpan& s) { return f < s.first; });
    return after != g.begin() && frame < std::prev(after)->end;
  }
};

// Throws std::invalid_argument when body does not belong to clip (a point index out of range) or
// the clip is inconsistent; file problems were already reported by load_motion.
ProcessedMotion process_motion(const MotionClip& clip, const BodyModel& body,
                               const MotionProcessingParams& params = {});

}  // namespace kp
