// process_motion: per point, fill short gaps and low-pass the valid runs (zero phase); then the
// centre of mass, the body frames and the five speed curves.
#include "motion/motion_processing.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "motion/body_frame.h"
#include "motion/butterworth.h"
#include "motion/centre_of_mass.h"
#include "motion/gap_filling.h"

namespace kp {

namespace {

// Filters each run of valid frames of one point (contiguous xyz triples) on its own, so that a
// long gap neither leaks into nor is bridged by the filter.
void filter_runs(float* xyz, int frames, const ButterworthLowpass& filter,
                 std::vector<double>& scratch) {
  int f = 0;
  while (f < frames) {
    if (std::isnan(xyz[f * 3])) {
      ++f;
      continue;
    }
    const int start = f;
    while (f < frames && !std::isnan(xyz[f * 3])) ++f;
    if (f - start >= 4)
      for (int axis = 0; axis < 3; ++axis) filter.filtfilt(xyz + start * 3 + axis, f - start, 3, scratch);
  }
}

SpeedCurve curve_from(std::vector<float> speed) {
  SpeedCurve c;
  c.valid.resize(speed.size());
  for (std::size_t i = 0; i < speed.size(); ++i) {
    c.valid[i] = std::isnan(speed[i]) ? 0 : 1;
    if (!c.valid[i]) speed[i] = 0.0f;
  }
  c.speed = std::move(speed);
  return c;
}

}  // namespace

ProcessedMotion process_motion(const MotionClip& clip, const BodyModel& body,
                               const MotionProcessingParams& params) {
  ProcessedMotion out;
  out.clip = clip;
  const int frames = clip.frame_count;
  const int points = clip.point_count();
  out.long_gap.assign(std::size_t(frames) * std::size_t(points), 0);
  const int max_gap = std::max(0, int(std::floor(params.max_gap_fill_s * clip.frame_rate + 1e-9)));
  std::optional<ButterworthLowpass> filter;
  if (params.lowpass_hz > 0 && params.lowpass_hz < clip.frame_rate / 2)
    filter.emplace(std::clamp(params.filter_order, 1, 8), params.lowpass_hz, clip.frame_rate);

  // One point at a time in a contiguous buffer: the clip is frame-major, the filters run in time.
  std::vector<float> track(std::size_t(frames) * 3);
  std::vector<uint8_t> gap(static_cast<std::size_t>(frames));
  std::vector<double> scratch;
  float* xyz = out.clip.xyz.data();
  const std::size_t stride = std::size_t(points) * 3;
  for (int p = 0; p < points; ++p) {
    for (int f = 0; f < frames; ++f)
      std::copy_n(xyz + std::size_t(f) * stride + std::size_t(p) * 3, 3, track.data() + f * 3);
    std::fill(gap.begin(), gap.end(), 0);
    const GapCounts counts = fill_gaps(track.data(), frames, max_gap, params.gap_fill, gap.data());
    out.filled_gap_count += counts.filled;
    out.long_gap_count += counts.left_open;
    if (filter) filter_runs(track.data(), frames, *filter, scratch);
    for (int f = 0; f < frames; ++f) {
      std::copy_n(track.data() + f * 3, 3, xyz + std::size_t(f) * stride + std::size_t(p) * 3);
      out.long_gap[std::size_t(f) * std::size_t(points) + std::size_t(p)] = gap[std::size_t(f)];
    }
  }

  out.com = centre_of_mass(out.clip, body);
  out.com_from_segments = has_segment_model(body);
  out.body_frames = body_frames(out.clip, body);

  // Hands in the body frame, feet and CoM in the world frame (paper 4.1).
  std::vector<Eigen::Vector3f> path(static_cast<std::size_t>(frames));
  auto hand_in_body = [&](Landmark l) {
    for (int f = 0; f < frames; ++f) {
      const BodyFrame& b = out.body_frames[std::size_t(f)];
      const Eigen::Vector3f p = body.landmark_position(out.clip, f, l);
      path[std::size_t(f)] = b.valid() ? Eigen::Vector3f(b.axes.transpose() * (p - b.origin))
                                       : Eigen::Vector3f::Constant(NAN);
    }
    return speed_of(path, clip.frame_rate);
  };
  auto in_world = [&](Landmark l) {
    for (int f = 0; f < frames; ++f) path[std::size_t(f)] = body.landmark_position(out.clip, f, l);
    return speed_of(path, clip.frame_rate);
  };
  SpeedCurves& s = out.speeds;
  s.frame_rate = clip.frame_rate;
  s.start_time_s = clip.start_time_s;
  s.frame_count = frames;
  s[Part::LeftHand] = curve_from(hand_in_body(Landmark::LeftHand));
  s[Part::RightHand] = curve_from(hand_in_body(Landmark::RightHand));
  s[Part::LeftFoot] = curve_from(in_world(Landmark::LeftFoot));
  s[Part::RightFoot] = curve_from(in_world(Landmark::RightFoot));
  s[Part::Com] = curve_from(speed_of(out.com, clip.frame_rate));
  return out;
}

}  // namespace kp
