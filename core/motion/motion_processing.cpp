// process_motion: the clip is transposed once to point-major order, so that each point's
// trajectory is contiguous while its short gaps are filled and its valid runs are low-passed
// (zero phase); then it is transposed back. The landmarks are averaged once from the point-major
// data, and the centre of mass, the body frames and the five speed curves come from them.
#include "motion/motion_processing.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "motion/body_frame.h"
#include "motion/butterworth.h"
#include "motion/centre_of_mass.h"
#include "motion/gap_filling.h"
#include "motion/landmark_tracks.h"
#include "motion/parallel_chunks.h"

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
    if (f - start >= 4) filter.filtfilt_xyz(xyz + start * 3, f - start, scratch);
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
  const int frames = clip.frame_count;
  const int points = clip.point_count();
  if (!clip.has_positions() || !(clip.frame_rate > 0))
    throw std::invalid_argument("process_motion: the clip's size or frame rate is inconsistent");
  if (!clip.within_capture_limits())
    throw std::invalid_argument(
        "process_motion: the clip lasts longer than 48 hours or starts "
        "more than 48 hours from zero");
  for (const std::vector<int>& ids : body.points)
    for (int id : ids)
      if (id < 0 || id >= points)
        throw std::invalid_argument("process_motion: the body model names a point the clip lacks");
  out.clip = clip.without_positions();
  out.clip.events = clip.events;
  out.long_gaps.resize(std::size_t(points));
  const int max_gap = std::max(0, int(std::floor(params.max_gap_fill_s * clip.frame_rate + 1e-9)));
  std::optional<ButterworthLowpass> filter;
  if (params.lowpass_hz > 0 && params.lowpass_hz < clip.frame_rate / 2)
    filter.emplace(std::clamp(params.filter_order, 1, 8), params.lowpass_hz, clip.frame_rate);

  // The landmarks each point is part of (a landmark is the mean of its points).
  std::vector<std::vector<int>> used_by(static_cast<std::size_t>(points));
  LandmarkTracks landmarks;
  landmarks.frame_count = frames;
  for (int l = 0; l < kLandmarkCount; ++l) {
    const std::vector<int>& ids = body[Landmark(l)];
    if (ids.empty()) continue;
    landmarks.track[std::size_t(l)].assign(std::size_t(frames), Eigen::Vector3f::Zero());
    for (int id : ids) used_by[std::size_t(id)].push_back(l);
  }
  // The points a group at a time (a 60-minute capture's markers are 200 MB, a group of two is
  // 10 MB): each group is taken out of the clip point by point, gap-filled and filtered, added
  // into the landmarks that use it, and let go. Two points keep both cores busy.
  constexpr int kGroup = 2;
  std::vector<float> group;
  std::vector<GapCounts> counts(8);
  for (int g0 = 0; g0 < points; g0 += kGroup) {
    const int n = std::min(points, g0 + kGroup) - g0;
    group.resize(std::size_t(n) * std::size_t(frames) * 3);
    // The clip (packed or not) a block of frames at a time, turned point-major.
    constexpr int kFramesAtOnce = PackedPoints::kBlockFrames;
    std::vector<float> rows(std::size_t(kFramesAtOnce) * std::size_t(n) * 3);
    for (int f0 = 0; f0 < frames; f0 += kFramesAtOnce) {
      const int m = std::min(kFramesAtOnce, frames - f0);
      clip.read_frames(f0, m, g0, n, rows.data());
      for (int i = 0; i < m; ++i) {
        const float* row = rows.data() + std::size_t(i) * std::size_t(n) * 3;
        for (int k = 0; k < n; ++k) {
          float* to =
              group.data() + (std::size_t(k) * std::size_t(frames) + std::size_t(f0 + i)) * 3;
          to[0] = row[3 * k], to[1] = row[3 * k + 1], to[2] = row[3 * k + 2];
        }
      }
    }
    // Points are independent: each worker fills and filters its own range of them.
    for_each_chunk(n, long(frames) * 8, [&](int first, int last, int worker) {
      std::vector<uint8_t> gap(static_cast<std::size_t>(frames));
      std::vector<double> scratch;
      for (int k = first; k < last; ++k) {
        const int p = g0 + k;
        float* track = group.data() + std::size_t(k) * std::size_t(frames) * 3;
        std::fill(gap.begin(), gap.end(), 0);
        const GapCounts c = fill_gaps(track, frames, max_gap, params.gap_fill, gap.data());
        counts[std::size_t(worker)].filled += c.filled;
        counts[std::size_t(worker)].left_open += c.left_open;
        if (filter) filter_runs(track, frames, *filter, scratch);
        if (c.left_open)
          for (int f = 0; f < frames;) {
            if (!gap[std::size_t(f)]) {
              ++f;
              continue;
            }
            const int first_frame = f;
            while (f < frames && gap[std::size_t(f)]) ++f;
            out.long_gaps[std::size_t(p)].push_back({first_frame, f});
          }
      }
    });
    for (int k = 0; k < n; ++k)
      for (int l : used_by[std::size_t(g0 + k)]) {
        const float* q = group.data() + std::size_t(k) * std::size_t(frames) * 3;
        std::vector<Eigen::Vector3f>& sum = landmarks.track[std::size_t(l)];
        for (int f = 0; f < frames; ++f, q += 3)
          sum[std::size_t(f)] += Eigen::Vector3f(q[0], q[1], q[2]);
      }
  }
  group = std::vector<float>();  // (assigning {} would keep the capacity)
  for (const GapCounts& c : counts)
    out.filled_gap_count += c.filled, out.long_gap_count += c.left_open;
  for (int l = 0; l < kLandmarkCount; ++l) {
    const std::vector<int>& ids = body[Landmark(l)];
    if (ids.empty()) continue;
    const float scale = 1.0f / float(ids.size());
    for (Eigen::Vector3f& v : landmarks.track[std::size_t(l)]) v *= scale;
  }
  out.com = centre_of_mass(landmarks);
  out.com_from_segments = has_segment_model(body);
  // What follows reads only the limbs and the body frame's landmarks: the others (two thirds of
  // them, 70 MB an hour) go before the body frames are made.
  for (int l = 0; l < kLandmarkCount; ++l) {
    const Landmark k = Landmark(l);
    if (k != Landmark::LeftHand && k != Landmark::RightHand && k != Landmark::LeftFoot &&
        k != Landmark::RightFoot && !is_body_frame_landmark(k))
      landmarks.track[std::size_t(l)] = {};
  }
  out.body_frames = body_frames(landmarks);
  for (int l = 0; l < kLandmarkCount; ++l)
    if (is_body_frame_landmark(Landmark(l))) landmarks.track[std::size_t(l)] = {};

  // Hands in the body frame, feet and CoM in the world frame (paper 4.1).
  std::vector<Eigen::Vector3f> path(static_cast<std::size_t>(frames));
  // A partial body (legs only, one arm): a part whose landmarks are missing gets a curve that is
  // invalid throughout, so the rules see no candidate there (missing_rule_inputs says why).
  const std::vector<Eigen::Vector3f> nowhere(std::size_t(frames), Eigen::Vector3f::Constant(NAN));
  auto track = [&](Landmark l) -> const std::vector<Eigen::Vector3f>& {
    return landmarks.has(l) ? landmarks[l] : nowhere;
  };
  auto hand_in_body = [&](Landmark l) {
    const std::vector<Eigen::Vector3f>& hand = track(l);
    for (int f = 0; f < frames; ++f) {
      const BodyFrame& b = out.body_frames[std::size_t(f)];
      path[std::size_t(f)] =
          b.valid() ? Eigen::Vector3f(b.axes.transpose() * (hand[std::size_t(f)] - b.origin))
                    : Eigen::Vector3f::Constant(NAN);
    }
    return speed_of(path, clip.frame_rate);
  };
  SpeedCurves& s = out.speeds;
  s.frame_rate = clip.frame_rate;
  s.start_time_s = clip.start_time_s;
  s.frame_count = frames;
  s[Part::LeftHand] = curve_from(hand_in_body(Landmark::LeftHand));
  s[Part::RightHand] = curve_from(hand_in_body(Landmark::RightHand));
  s[Part::LeftFoot] = curve_from(speed_of(track(Landmark::LeftFoot), clip.frame_rate));
  s[Part::RightFoot] = curve_from(speed_of(track(Landmark::RightFoot), clip.frame_rate));
  s[Part::Com] = curve_from(speed_of(out.com, clip.frame_rate));
  out.limbs.frame_count = frames;
  for (Landmark l :
       {Landmark::LeftHand, Landmark::RightHand, Landmark::LeftFoot, Landmark::RightFoot})
    out.limbs.track[std::size_t(l)] = std::move(landmarks.track[std::size_t(l)]);
  return out;
}

}  // namespace kp
