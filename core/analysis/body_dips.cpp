#include "analysis/body_dips.h"

#include <algorithm>
#include <cmath>

namespace kp {

std::vector<float> whole_body_speed(const SpeedCurves& speeds, const SpeedScale& scale) {
  const int n = std::max(0, speeds.frame_count);
  std::vector<float> body(std::size_t(n), 0.0f);
  for (Part p : {Part::LeftHand, Part::RightHand, Part::Com}) {
    const SpeedCurve& c = speeds[p];
    const double r = scale.reference[int(p)];
    if (!(r > 0)) continue;
    const float inv = float(1.0 / r);
    for (int i = 0; i < n && i < int(c.speed.size()); ++i)
      if (c.valid.empty() || c.valid[std::size_t(i)])
        body[std::size_t(i)] += c.speed[std::size_t(i)] * inv;
  }
  return body;
}

std::vector<uint8_t> beats_with_body_dip(const std::vector<float>& body, const SpeedCurves& speeds,
                                         const BeatTrack& beats,
                                         const std::vector<double>& half_windows, double depth) {
  const std::size_t nb = beats.times_s.size();
  std::vector<uint8_t> dip(nb, 0);
  const int n = int(body.size());
  if (n == 0 || !(speeds.frame_rate > 0)) return dip;
  const auto frame = [&](double t) {
    return std::clamp(int(std::lround((t - speeds.start_time_s) * speeds.frame_rate)), 0, n - 1);
  };
  const auto max_over = [&](int a, int b) {
    float m = 0.0f;
    for (int i = std::max(0, a); i <= std::min(n - 1, b); ++i)
      m = std::max(m, body[std::size_t(i)]);
    return m;
  };
  for (std::size_t k = 0; k < nb; ++k) {
    const double t = beats.times_s[k];
    const double period = k < beats.local_period_s.size() && beats.local_period_s[k] > 0
                              ? beats.local_period_s[k]
                              : beats.period_s;
    if (!(period > 0)) continue;
    const int a = frame(t - half_windows[k]), b = frame(t + half_windows[k]);
    int low_at = a;
    for (int i = a; i <= b; ++i)
      if (body[std::size_t(i)] < body[std::size_t(low_at)]) low_at = i;
    const float low = body[std::size_t(low_at)];
    // A real minimum: not at the window's edge while the speed still falls beyond it.
    if ((low_at == a && a > 0 && body[std::size_t(a - 1)] < low) ||
        (low_at == b && b + 1 < n && body[std::size_t(b + 1)] < low))
      continue;
    const float before = max_over(frame(t - period), low_at);
    const float after = max_over(low_at, frame(t + period));
    if (before > 0 && after > 0 && low <= depth * std::min(before, after)) dip[k] = 1;
  }
  return dip;
}

}  // namespace kp
