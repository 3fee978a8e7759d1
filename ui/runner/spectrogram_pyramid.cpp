#include "runner/spectrogram_pyramid.h"

#include <algorithm>
#include <cmath>

namespace kp::ui {

namespace {
// Coarser levels stop once a whole piece fits in a few thousand columns.
constexpr int kCoarsestFrames = 2048;
// Each level pools this many frames of the one below: the levels above the full one then hold a
// third of it (a factor of 2 would double it: an hour's full level is 43 MB), and a column reads
// at most 4 cells of its level.
constexpr int kLevelFactor = 4;

bool cancelled(const std::atomic<bool>* cancel) {
  return cancel && cancel->load(std::memory_order_relaxed);
}
}  // namespace

void SpectrogramPyramid::Builder::add(const Spectrogram& s, const PowerChunk& chunk) {
  if (s.frames <= 0 || s.bins <= 0 || chunk.count <= 0 || !chunk.power) return;
  if (!pyramid_) {
    pyramid_ = std::make_unique<SpectrogramPyramid>();
    pyramid_->bins_ = s.bins;
    pyramid_->frame_rate_ = s.frame_rate > 0 ? s.frame_rate : 1.0;
    pyramid_->first_frame_time_s_ = s.first_frame_time_s;
    pyramid_->bin_hz_ = s.bin_hz > 0 ? s.bin_hz : 1.0;
    base_.frames = s.frames;
    base_.cells.assign(std::size_t(s.frames) * std::size_t(s.bins), 0);
  }
  if (s.frames != base_.frames || s.bins != pyramid_->bins_) return;  // not this spectrogram's
  const long first = std::clamp(chunk.first, 0L, long(base_.frames));
  const long last = std::clamp(chunk.first + chunk.count, first, long(base_.frames));
  if (last <= first) return;
  const std::size_t bins = std::size_t(pyramid_->bins_);
  const float* power = chunk.power + std::size_t(first - chunk.first) * bins;
  std::uint8_t* out = base_.cells.data() + std::size_t(first) * bins;
  const std::size_t n = std::size_t(last - first) * bins;
  // byte = (dB - floor) / step, computed on log10 to keep the loop cheap.
  const float to_steps = float(10.0 / kStepDb), floor_steps = float(kFloorDb / kStepDb);
  std::uint8_t loudest = loudest_;
  for (std::size_t i = 0; i < n; ++i) {
    const float steps = std::log10(power[i] + 1e-20f) * to_steps - floor_steps;
    out[i] = std::uint8_t(steps >= 0.0f ? std::min(steps, 255.0f) : 0.0f);  // NaN: 0
    loudest = std::max(loudest, out[i]);
  }
  loudest_ = loudest;
}

SpectrogramPyramid SpectrogramPyramid::Builder::finish(const std::atomic<bool>* cancel) {
  if (!pyramid_ || cancelled(cancel)) return {};
  SpectrogramPyramid p = std::move(*pyramid_);
  pyramid_.reset();
  p.db_ceiling_ = kFloorDb + kStepDb * loudest_;
  // The 80 dB below the loudest cell over the whole byte (what the lanes draw), in place.
  const double range_steps = kDynamicRangeDb / kStepDb;
  std::uint8_t to_display[256];
  for (int q = 0; q < 256; ++q)
    to_display[q] =
        std::uint8_t(std::clamp((q - (loudest_ - range_steps)) * 255.0 / range_steps, 0.0, 255.0));
  to_display[0] = 0;  // silence (and all below kFloorDb) stays black however quiet the music
  for (std::uint8_t& c : base_.cells) c = to_display[c];
  Level base;
  base.frames = base_.frames;
  base.cells = std::move(base_.cells);
  p.levels_.push_back(std::move(base));

  while (p.levels_.back().frames > kCoarsestFrames) {
    if (cancelled(cancel)) return {};
    const Level& fine = p.levels_.back();
    Level coarse;
    coarse.frames = (fine.frames + kLevelFactor - 1) / kLevelFactor;
    coarse.cells.resize(std::size_t(coarse.frames) * p.bins_);
    for (int f = 0; f < coarse.frames; ++f) {
      std::uint8_t* out = &coarse.cells[std::size_t(f) * p.bins_];
      const int last = std::min(fine.frames, (f + 1) * kLevelFactor);
      for (int g = f * kLevelFactor; g < last; ++g) {
        const std::uint8_t* a = &fine.cells[std::size_t(g) * p.bins_];
        for (int k = 0; k < p.bins_; ++k) out[k] = std::max(out[k], a[k]);
      }
    }
    p.levels_.push_back(std::move(coarse));
  }
  return p;
}

SpectrogramPyramid SpectrogramPyramid::build(const Spectrogram& s,
                                             const std::atomic<bool>* cancel) {
  if (s.frames <= 0 || s.bins <= 0 || s.power.size() < std::size_t(s.frames) * s.bins) return {};
  Builder b;
  b.add(s, {0, s.frames, s.power.data()});
  return b.finish(cancel);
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
  double per_cell = 1.0;  // level-0 frames per cell of the level
  while (level + 1 < int(levels_.size()) && per_cell * kLevelFactor <= frames_per_column)
    ++level, per_cell *= kLevelFactor;
  const Level& L = levels_[level];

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
