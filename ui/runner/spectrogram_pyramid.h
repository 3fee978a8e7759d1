#pragma once
// The spectrogram as the timeline draws it: power in dB quantised to one byte, at full time
// resolution (level 0) and pooled 4, 16, 64... frames at a time (max-pooled, so a short loud onset
// never vanishes when zoomed out). A redraw reads only the coarsest level with at least one cell
// per pixel (at most 4), so a 10-minute piece costs the same to draw as a 10-second one.
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "audio/audio_analysis.h"

namespace kp::ui {

class SpectrogramPyramid {
public:
  // Made from the power a chunk of frames at a time, as the STFT hands it over (PowerSink), so
  // that the power is never all there as floats: each chunk is quantised into level 0 at once
  // (kStepDb steps from kFloorDb, so that the loudest cell need not be known yet), and finish()
  // spreads the 80 dB below the loudest cell over the byte's range (128 steps of 0.625 dB where
  // the floats gave 255) and makes the coarser levels. One use: add() the chunks, finish() once.
  class Builder {
  public:
    void add(const Spectrogram& shape, const PowerChunk& chunk);
    bool empty() const { return base_.cells.empty(); }
    // Returns an empty pyramid when cancelled or when nothing was added.
    SpectrogramPyramid finish(const std::atomic<bool>* cancel = nullptr);

  private:
    std::unique_ptr<SpectrogramPyramid> pyramid_;  // the shape, while level 0 is being filled
    struct {
      int frames = 0;
      std::vector<std::uint8_t> cells;
    } base_;
    std::uint8_t loudest_ = 0;
  };

  // The whole spectrogram at once (its power must be there). Returns an empty pyramid when
  // cancelled. Dynamic range: the loudest cell down to 80 dB below.
  static SpectrogramPyramid build(const Spectrogram& spectrogram,
                                  const std::atomic<bool>* cancel = nullptr);

  bool empty() const { return levels_.empty(); }
  int bins() const { return bins_; }
  int frames() const { return levels_.empty() ? 0 : levels_[0].frames; }
  double bin_hz() const { return bin_hz_; }
  double frame_rate() const { return frame_rate_; }
  double first_frame_time_s() const { return first_frame_time_s_; }
  double duration_s() const { return frames() / frame_rate_; }
  double db_ceiling() const { return db_ceiling_; }
  static constexpr double kDynamicRangeDb = 80.0;
  // How level 0 is quantised while the loudest cell is not known yet: 0.625 dB steps from
  // -150 dB (a full-scale sine's peak bin is about 0 dB) to +9.4 dB; 80 dB are 128 of them.
  static constexpr double kFloorDb = -150.0;
  static constexpr double kStepDb = 0.625;
  std::size_t memory_bytes() const;

  // One frequency row of the picture: the bins [first, last) it covers.
  struct RowBins {
    int first = 0;
    int last = 1;
  };
  // Rows bottom to top, linear or logarithmic in frequency, at most one bin per row where bins
  // are scarce (low frequencies on a log scale).
  std::vector<RowBins> rows(int count, bool log_frequency, double min_hz = 40.0) const;

  // Fills out[column * rows.size() + row] with the loudest byte in each cell of the picture
  // spanning [t0, t1) seconds (audio clock) in `columns` columns. Outside the audio: 0.
  void sample(double t0, double t1, int columns, const std::vector<RowBins>& rows,
              std::vector<std::uint8_t>& out) const;

private:
  struct Level {
    int frames = 0;
    std::vector<std::uint8_t> cells;  // frames * bins, frame-major
  };
  std::vector<Level> levels_;
  int bins_ = 0;
  double frame_rate_ = 1.0;
  double first_frame_time_s_ = 0.0;
  double bin_hz_ = 1.0;
  double db_ceiling_ = 0.0;
};

}  // namespace kp::ui
