#include "analysis/body_pulses.h"

#include <algorithm>
#include <cmath>

#include "analysis/motion_tempo.h"
#include "audio/beat_tracker.h"
#include "audio/peak_interpolation.h"

namespace kp {
namespace {

// A bounce or a step lasts one beat (0.3-1 s in the tempo range): its height is compared with
// its mean over a second around it, so a slow sway or a change of level is no pulse.
constexpr double kHalfWindowS = 0.5;
// Below this periodicity a pulse adds nothing, from kFullPeriodicity it adds fully: the CoM
// height of the Macarena (CMU 143_35, the arms dance, the body hardly moves) scores 0.12, the
// MoCap Toolbox dances' 0.74 and 0.83 (tests/core/analysis/test_body_pulses.cpp).
constexpr double kMinPeriodicity = 0.3;
constexpr double kFullPeriodicity = 0.6;
// The fundamental is the shortest lag with at least this share of the largest autocorrelation
// (the MoCap Toolbox dance1: 0.71 at 0.53 s, 0.74 at 2.08 s).
constexpr double kFundamentalShare = 0.9;
// A pulse with more of its blocks in gaps than this is left out.
constexpr double kMaxMissingShare = 0.1;

// The height per block of k frames (the mean of its finite values), gaps held at the last value.
// Empty when more than kMaxMissingShare of the blocks have no value.
template <typename Height>
std::vector<float> block_heights(int frames, int k, Height height) {
  const int n = frames / k;
  std::vector<float> h(std::size_t(std::max(n, 0)), NAN);
  int missing = 0;
  for (int j = 0; j < n; ++j) {
    double sum = 0.0;
    int count = 0;
    for (int i = j * k; i < (j + 1) * k; ++i) {
      const float z = height(i);
      if (std::isfinite(z)) sum += z, ++count;
    }
    if (count > 0)
      h[std::size_t(j)] = float(sum / count);
    else
      ++missing;
  }
  if (n == 0 || missing > kMaxMissingShare * n) return {};
  float last = NAN;
  for (float& v : h) {
    if (std::isfinite(v))
      last = v;
    else
      v = last;
  }
  // Leading gaps take the first value.
  const auto first = std::find_if(h.begin(), h.end(), [](float v) { return std::isfinite(v); });
  if (first == h.end()) return {};
  std::fill(h.begin(), first, *first);
  return h;
}

struct Periodicity {
  double score = 0.0;  // the largest normalised autocorrelation
  double lag = 0.0;    // the fundamental's lag (samples): 0 when none
};

// How periodic the height minus its local mean is: the largest normalised autocorrelation at lags
// from the fastest tempo's period to twice the slowest's (at most 4 s), and the shortest lag that
// has nearly as much (a steady bounce scores alike at one, two and three beats: the beat is the
// shortest).
Periodicity periodicity(const std::vector<float>& h, double rate, double min_bpm, double max_bpm) {
  const long n = long(h.size());
  const std::vector<float> d = minus_local_mean(h, std::lround(kHalfWindowS * rate));
  double energy = 0.0;
  for (const float v : d) energy += double(v) * v;
  if (!(energy > 0.0)) return {};
  const long lo = std::max(1L, long(std::floor(60.0 / max_bpm * rate)));
  const long hi = std::min(n / 2, long(std::ceil(std::min(4.0, 2.0 * 60.0 / min_bpm) * rate)));
  if (hi <= lo + 1) return {};
  std::vector<double> r(std::size_t(hi + 2), 0.0);
  for (long lag = lo - 1; lag <= hi + 1; ++lag) {
    double s = 0.0;
    for (long t = 0; t + lag < n; ++t) s += double(d[std::size_t(t)]) * d[std::size_t(t + lag)];
    r[std::size_t(lag)] = s / energy * double(n) / double(n - lag);
  }
  Periodicity p;
  p.score = std::min(1.0, *std::max_element(r.begin() + lo, r.begin() + hi + 1));
  const auto is_peak = [&](long lag) {
    return r[std::size_t(lag)] >= r[std::size_t(lag - 1)] &&
           r[std::size_t(lag)] >= r[std::size_t(lag + 1)];
  };
  long fundamental = 0;
  for (long lag = lo; lag <= hi && fundamental == 0; ++lag)
    if (r[std::size_t(lag)] >= kFundamentalShare * p.score && is_peak(lag)) fundamental = lag;
  if (fundamental == 0) return p;
  // The period from the farthest multiple of the fundamental in range (its peak within a quarter
  // period, to a fraction of a sample): k periods measure the period k times finer than one.
  p.lag = double(fundamental);
  for (long k = 2; k * fundamental <= hi; ++k) {
    long at = 0;
    for (long lag = std::max(lo, k * fundamental - fundamental / 4);
         lag <= std::min(hi, k * fundamental + fundamental / 4); ++lag)
      if (is_peak(lag) && (at == 0 || r[std::size_t(lag)] > r[std::size_t(at)])) at = lag;
    if (at == 0) break;
    p.lag = (double(at) +
             parabolic_offset(r[std::size_t(at - 1)], r[std::size_t(at)], r[std::size_t(at + 1)])) /
            double(k);
  }
  return p;
}

}  // namespace

const char* body_rhythm_key(BodyRhythm rhythm) {
  return rhythm == BodyRhythm::Bounce ? "bounce" : "steps";
}

double body_pulse_weight(double p) {
  return std::clamp((p - kMinPeriodicity) / (kFullPeriodicity - kMinPeriodicity), 0.0, 1.0);
}

std::vector<BodyPulse> body_pulses(const ProcessedMotion& motion, double min_bpm, double max_bpm) {
  std::vector<BodyPulse> out;
  const double fps = motion.speeds.frame_rate;
  const int frames = motion.speeds.frame_count;
  if (!(fps > 0) || frames <= 0 || !(min_bpm > 0) || !(max_bpm > min_bpm)) return out;
  // The stillness curve's blocks (motion_rhythm.cpp), so the pulses add sample by sample.
  const int k = std::max(1, int(std::lround(fps / kStillnessRate)));
  const double rate = fps / k;
  const auto add = [&](BodyRhythm rhythm, std::vector<float> heights) {
    if (heights.size() < 8) return;
    BodyPulse p;
    p.rhythm = rhythm;
    const Periodicity q = periodicity(heights, rate, min_bpm, max_bpm);
    p.periodicity = q.score;
    p.bpm = q.lag > 0.0 ? 60.0 * rate / q.lag : 0.0;
    for (float& v : heights) v = -v;  // the low points are the pulse
    p.values = detrended_novelty(heights, std::lround(kHalfWindowS * rate));
    out.push_back(std::move(p));
  };
  if (int(motion.com.size()) >= frames)
    add(BodyRhythm::Bounce,
        block_heights(frames, k, [&](int i) { return motion.com[std::size_t(i)].z(); }));
  const auto& left = motion.limbs[Landmark::LeftFoot];
  const auto& right = motion.limbs[Landmark::RightFoot];
  if (int(left.size()) >= frames && int(right.size()) >= frames)
    add(BodyRhythm::Steps, block_heights(frames, k, [&](int i) {
          return left[std::size_t(i)].z() + right[std::size_t(i)].z();
        }));
  return out;
}

}  // namespace kp
