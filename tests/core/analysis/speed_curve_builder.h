#pragma once
// Builds SpeedCurves with known answers: each part moves by minimum-jerk strokes (Flash & Hogan,
// the paper's [3]: v(τ) = d/T · 30 τ²(1-τ)²) between given stop times, holds still otherwise, and
// optionally carries a small deterministic noise.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "audio/audio_analysis.h"
#include "motion/speed_curves.h"

namespace kp::test {

class SpeedCurveBuilder {
public:
  SpeedCurveBuilder(double duration_s, double fps) {
    curves_.frame_rate = fps;
    curves_.frame_count = int(std::lround(duration_s * fps));
    for (auto& c : curves_.parts) {
      c.speed.assign(std::size_t(curves_.frame_count), 0.0f);
      c.valid.assign(std::size_t(curves_.frame_count), 1);
    }
  }

  // A stroke of `distance` metres from t0 to t1 (speed 0 at both ends).
  SpeedCurveBuilder& stroke(Part part, double t0, double t1, double distance) {
    auto& v = curves_[part].speed;
    const double T = t1 - t0;
    for (int i = 0; i < curves_.frame_count; ++i) {
      const double t = curves_.time(i);
      if (t <= t0 || t >= t1) continue;
      const double tau = (t - t0) / T;
      v[i] += float(distance / T * 30.0 * tau * tau * (1 - tau) * (1 - tau));
    }
    return *this;
  }

  // Strokes joining consecutive stop times: the part is still exactly at each of them.
  SpeedCurveBuilder& stops(Part part, const std::vector<double>& times, double distance) {
    for (std::size_t i = 1; i < times.size(); ++i) stroke(part, times[i - 1], times[i], distance);
    return *this;
  }

  // Steady speed from t0 to t1 (a travelling body).
  SpeedCurveBuilder& constant(Part part, double t0, double t1, double speed) {
    auto& v = curves_[part].speed;
    for (int i = 0; i < curves_.frame_count; ++i) {
      const double t = curves_.time(i);
      if (t >= t0 && t < t1) v[i] += float(speed);
    }
    return *this;
  }

  SpeedCurveBuilder& gap(Part part, double t0, double t1) {
    for (int i = 0; i < curves_.frame_count; ++i) {
      const double t = curves_.time(i);
      if (t >= t0 && t < t1) curves_[part].valid[i] = 0, curves_[part].speed[i] = 0.0f;
    }
    return *this;
  }

  // |speed + N(0, sigma)|: what a differentiated, filtered marker gives at rest.
  SpeedCurveBuilder& noise(double sigma, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> n(0.0f, float(sigma));
    for (auto& c : curves_.parts)
      for (auto& s : c.speed) s = std::fabs(s + n(rng));
    return *this;
  }

  const SpeedCurves& curves() const { return curves_; }

private:
  SpeedCurves curves_;
};

// A constant-tempo beat track from `first` to `last` (inclusive).
inline BeatTrack beats_every(double period, double first, double last) {
  BeatTrack b;
  b.period_s = period;
  b.bpm = 60.0 / period;
  for (int k = 0; first + k * period <= last + 1e-9; ++k) b.times_s.push_back(first + k * period);
  b.local_period_s.assign(b.times_s.size(), period);
  b.confidence.assign(b.times_s.size(), 1.0);
  return b;
}

}  // namespace kp::test
