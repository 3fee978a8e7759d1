#include "runner/spectrogram_pyramid.h"

#include <algorithm>
#include <cmath>

namespace kp::ui {

namespace {
// Coarser levels stop once a whole piece fits in a few thousand columns.
constexpr int kCoarsestFrames = 2048;

bool cancelled(const std::atomic<bool>* cancel) {
  return cancel && cancel->load(std::memory_order_relaxed);
}
}  // namespace

SpectrogramPyramid SpectrogramPyramid::build(const Spectrogram& s,
                                             const std::atomic<bool>* cancel) {
  SpectrogramPyramid p;
  if (s.frames <= 0 || s.bins <= 0 || s.power.size() < std::size_t(s.frames) * s.bins) return p;
  p.bins_ = s.bins;
  p.frame_rate_ = s.frame_rate > 0 ? s.frame_rate : 1.0;
  p.first_frame_time_s_ = s.first_frame_time_s;
  p.bin_hz_ = s.bin_hz > 0 ? s.bin_hz : 1.0;

  float peak = 0.0f;
  for (float v : s.power) peak = std::max(peak, v);
  const double ceiling = 10.0 * std::log10(double(peak) + 1e-20);
  p.db_ceiling_ = ceiling;
  // byte = 255 * (dB - floor) / range, computed as a scale on log10 to keep the loop cheap.
  const float floor_db = float(ceiling - kDynamicRangeDb);
  const float scale = float(255.0 / kDynamicRangeDb);

  Level base;
  base.frames = s.frames;
  base.cells.resize(std::size_t(s.frames) * s.bins);
  const std::size_t n = base.cells.size();
  constexpr std::size_t kChunk = 1 << 16;
  for (std::size_t start = 0; start < n; start += kChunk) {
    if (cancelled(cancel)) return {};
    const std::size_t end = std::min(n, start + kChunk);
    for (std::size_t i = start; i < end; ++i) {
      const float db = 10.0f * std::log10(s.power[i] + 1e-20f);
      const float byte = (db - floor_db) * scale;
      base.cells[i] = std::uint8_t(std::clamp(byte, 0.0f, 255.0f));
    }
  }
  p.levels_.push_back(std::move(base));

  while (p.levels_.back().frames > kCoarsestFrames) {
    if (cancelled(cancel)) return {};
    const Level& fine = p.levels_.back();
    Level coarse;
    coarse.frames = (fine.frames + 1) / 2;
    coarse.cells.resize(std::size_t(coarse.frames) * p.bins_);
    for (int f = 0; f < coarse.frames; ++f) {
      const std::uint8_t* a = &fine.cells[std::size_t(2 * f) * p.bins_];
      const std::uint8_t* b = 2 * f + 1 < fine.frames ? a + p.bins_ : a;
      std::uint8_t* out = &coarse.cells[std::size_t(f) * p.bins_];
      for (int k = 0; k < p.bins_; ++k) out[k] = std::max(a[k], b[k]);
    }
    p.levels_.push_back(std::move(coarse));
  }
  return p;
}

std::size_t SpectrogramPyramid::memory_bytes() const {
  std::size_t total = 0;
  for (const Level& l : levels_) total += l.cells.size();
  return total;
}

std::vector<SpectrogramPyramid::RowBins> SpectrogramPyramid::rows(int count, bool log_frequency,
                                                                  double min_hz) const {
  std::vector<RowBins> out;
  if (count <= 0 || bins_ <= 0) return out;
  out.resize(count);
  const double nyquist = bins_ * bin_hz_;
  for (int r = 0; r < count; ++r) {
    double lo_bin, hi_bin;
    if (log_frequency) {
      const double lo_hz = min_hz * std::pow(nyquist / min_hz, double(r) / count);
      const double hi_hz = min_hz * std::pow(nyquist / min_hz, double(r + 1) / count);
      lo_bin = lo_hz / bin_hz_;
      hi_bin = hi_hz / bin_hz_;
    } else {
      lo_bin = double(r) * bins_ / count;
      hi_bin = double(r + 1) * bins_ / count;
    }
    RowBins rb;
    rb.first = std::clamp(int(std::floor(lo_bin)), 0, bins_ - 1);
    rb.last = std::clamp(int(std::floor(hi_bin)), rb.first + 1, bins_);
    out[r] = rb;
  }
  return out;
}

void SpectrogramPyramid::sample(double t0, double t1, int columns, const std::vector<RowBins>& rows,
                                std::vector<std::uint8_t>& out) const {
  const std::size_t row_count = rows.size();
  out.assign(std::size_t(std::max(columns, 0)) * row_count, 0);
  if (levels_.empty() || columns <= 0 || row_count == 0 || t1 <= t0) return;

  const double frames_per_column = (t1 - t0) * frame_rate_ / columns;
  int level = 0;
  while (level + 1 < int(levels_.size()) && double(1 << (level + 1)) <= frames_per_column) ++level;
  const Level& L = levels_[level];
  const double per_cell = double(1 << level);

  for (int c = 0; c < columns; ++c) {
    // u: position in level-0 frames, frame i spanning [i, i + 1).
    const double ta = t0 + (t1 - t0) * c / columns;
    const double tb = t0 + (t1 - t0) * (c + 1) / columns;
    const double ua = (ta - first_frame_time_s_) * frame_rate_ + 0.5;
    const double ub = (tb - first_frame_time_s_) * frame_rate_ + 0.5;
    int i0 = int(std::floor(ua / per_cell));
    int i1 = std::max(i0 + 1, int(std::floor(ub / per_cell)));
    i0 = std::max(i0, 0);
    i1 = std::min(i1, L.frames);
    if (i0 >= i1) continue;
    std::uint8_t* column = &out[std::size_t(c) * row_count];
    for (int i = i0; i < i1; ++i) {
      const std::uint8_t* frame = &L.cells[std::size_t(i) * bins_];
      for (std::size_t r = 0; r < row_count; ++r) {
        std::uint8_t m = column[r];
        for (int k = rows[r].first; k < rows[r].last; ++k) m = std::max(m, frame[k]);
        column[r] = m;
      }
    }
  }
}

}  // namespace kp::ui
