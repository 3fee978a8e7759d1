#include "audio/spectrogram.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "audio/huge_pages.h"
#include "audio/onset_function.h"

namespace kp {
namespace {

// FFTW's planner is not thread-safe (only fftwf_execute* is): plans made by analyses running in
// different threads (the UI's background job and a test, say) must not be made at once. This is
// the only process-wide state, and it exists because FFTW's planner is itself process-wide.
std::mutex& planner_mutex() {
  static std::mutex mutex;
  return mutex;
}

struct FftwFree {
  void operator()(void* p) const { fftwf_free(p); }
};
template <typename T>
using FftwArray = std::unique_ptr<T[], FftwFree>;

template <typename T>
FftwArray<T> fftw_array(std::size_t n) {
  auto* p = static_cast<T*>(fftwf_malloc(sizeof(T) * n));
  if (!p) throw std::bad_alloc();
  return FftwArray<T>(p);
}

// One real-to-complex plan of length n, made once per analysis and executed by every worker on
// its own (equally aligned, fftwf_malloc'ed) arrays through the new-array execute interface.
class RealFftPlan {
public:
  explicit RealFftPlan(int n) {
    auto in = fftw_array<float>(std::size_t(n));
    auto out = fftw_array<fftwf_complex>(std::size_t(n / 2 + 1));
    std::lock_guard lock(planner_mutex());
    plan_ = fftwf_plan_dft_r2c_1d(n, in.get(), out.get(), FFTW_ESTIMATE);
    if (!plan_)
      throw std::runtime_error("FFTW could not plan a transform of length " + std::to_string(n));
  }
  ~RealFftPlan() {
    std::lock_guard lock(planner_mutex());
    fftwf_destroy_plan(plan_);
  }
  RealFftPlan(const RealFftPlan&) = delete;
  RealFftPlan& operator=(const RealFftPlan&) = delete;
  void execute(float* in, fftwf_complex* out) const { fftwf_execute_dft_r2c(plan_, in, out); }

private:
  fftwf_plan plan_ = nullptr;
};

// Gaussian centred on sample window/2 (so frame i's centre is exactly sample i * hop), sigma =
// window / 8: the truncation at +-4 sigma leaves 0.03 % of the peak, so it is a true Gaussian.
std::vector<float> gaussian_window(int n) {
  std::vector<float> w(static_cast<std::size_t>(n));
  const double sigma = n / 8.0;
  for (int j = 0; j < n; ++j) {
    const double x = (j - n / 2) / sigma;
    w[std::size_t(j)] = float(std::exp(-0.5 * x * x));
  }
  return w;
}

struct FrameJob {
  const float* samples;  // finite samples from absolute sample `base` on, zeros where none exist
  long base;
  long available;   // samples held from base on
  long frames;      // frames of the whole signal (rows at and beyond it are silence)
  const RealFftPlan* plan;
  const std::vector<float>* window;
  int hop;
  int bins;         // all bins, n/2 + 1
  int stored_bins;  // bins kept in the spectrogram
  int low_bins;     // bins of the bass band
  float scale;      // power normalisation
  StftResult* out;
  const std::atomic<bool>* cancel;
};

// Sum of v[0..n) in eight independent lanes, so that the compiler can vectorise it (a single
// float accumulator is a chain of dependent additions).
float lane_sum(const float* v, int n) {
  float lanes[8] = {};
  int f = 0;
  for (; f + 8 <= n; f += 8)
    for (int k = 0; k < 8; ++k) lanes[k] += v[f + k];
  float sum = 0.0f;
  for (; f < n; ++f) sum += v[f];
  for (float l : lanes) sum += l;
  return sum;
}

// Power of frame i (all bins) into row.
void frame_power(const FrameJob& job, long i, float* in, fftwf_complex* spec, float* row) {
  const int n = int(job.window->size());
  if (i < 0 || i >= job.frames) {
    std::fill(row, row + job.bins, 0.0f);
    return;
  }
  const long start = i * job.hop - n / 2 - job.base;
  const float* x = job.samples;
  const long count = job.available;
  const float* w = job.window->data();
  if (start >= 0 && start + n <= count) {
    const float* s = x + start;
    for (int j = 0; j < n; ++j) in[j] = s[j] * w[j];
  } else {  // the first and last frames reach beyond the signal: zeros there
    for (int j = 0; j < n; ++j) {
      const long s = start + j;
      in[j] = (s >= 0 && s < count) ? x[s] * w[j] : 0.0f;
    }
  }
  job.plan->execute(in, spec);
  const float* c = &spec[0][0];
  const float scale = job.scale;
  for (int f = 0; f < job.bins; ++f)
    row[f] = (c[2 * f] * c[2 * f] + c[2 * f + 1] * c[2 * f + 1]) * scale;
}

// Frames [first, last): keeps a ring of three power rows (t-1, t, t+1).
void run_frames(const FrameJob& job, long first, long last) {
  const int n = int(job.window->size());
  auto in = fftw_array<float>(std::size_t(n));
  auto spec = fftw_array<fftwf_complex>(std::size_t(job.bins));
  std::vector<float> ring(std::size_t(job.bins) * 3);
  float* prev = ring.data();
  float* cur = prev + job.bins;
  float* next = cur + job.bins;
  frame_power(job, first - 1, in.get(), spec.get(), prev);
  frame_power(job, first, in.get(), spec.get(), cur);
  Spectrogram& sg = job.out->spectrogram;
  const long bins = job.stored_bins;
  for (long t = first; t < last; ++t) {
    if (job.cancel && (t & 255) == 0 && job.cancel->load(std::memory_order_relaxed)) return;
    frame_power(job, t + 1, in.get(), spec.get(), next);
    job.out->onset.values[std::size_t(t)] = onset_sum(prev, cur, next, job.bins);
    const float low = lane_sum(cur, job.low_bins);
    job.out->frame_power[std::size_t(t)] =
        low + lane_sum(cur + job.low_bins, job.bins - job.low_bins);
    job.out->low_power[std::size_t(t)] = low;
    std::copy(cur, cur + bins, sg.power.begin() + std::ptrdiff_t(t) * bins);
    std::swap(prev, cur);
    std::swap(cur, next);
  }
}

}  // namespace

StftResult compute_stft_onsets(const AudioBuffer& audio, const StftSettings& settings,
                               const std::atomic<bool>* cancel) {
  const auto stream = buffer_stream(audio);
  return compute_stft_onsets(*stream, settings, cancel);
}

StftResult compute_stft_onsets(AudioStream& audio, const StftSettings& settings,
                               const std::atomic<bool>* cancel) {
  if (settings.window < 16) throw std::invalid_argument("STFT window must be at least 16 samples");
  if (settings.hop < 1) throw std::invalid_argument("STFT hop must be at least 1 sample");
  StftResult result;
  const double rate = audio.sample_rate();
  if (!(rate > 0.0)) return result;

  const int n = settings.window;
  const long hop = settings.hop;
  const int bins = n / 2 + 1;
  const double bin_hz = rate / n;
  int stored = bins;
  if (settings.stored_max_hz > 0.0)
    stored = std::clamp(int(std::floor(settings.stored_max_hz / bin_hz)) + 1, 1, bins);

  Spectrogram& sg = result.spectrogram;
  sg.bins = stored;
  sg.frame_rate = rate / double(hop);
  sg.first_frame_time_s = 0.0;
  sg.bin_hz = bin_hz;
  result.onset.frame_rate = sg.frame_rate;
  result.onset.first_time_s = onset_latency_samples(settings.hop) / rate;
  const std::size_t hinted = audio.size_hint() > 0 ? (audio.size_hint() - 1) / hop + 1 : 0;
  if (hinted > 0 && hinted < (std::size_t(1) << 28)) {
    resize_with_huge_pages(sg.power, hinted * std::size_t(stored));
    sg.power.clear();
    result.onset.values.reserve(hinted);
    result.frame_power.reserve(hinted);
    result.low_power.reserve(hinted);
  }
  const int low_bins = std::clamp(int(std::ceil(settings.low_band_hz / bin_hz)), 1, bins);

  const std::vector<float> window = gaussian_window(n);
  double sum_w = 0.0;
  for (float v : window) sum_w += v;
  const RealFftPlan plan(n);
  const int threads = std::clamp(settings.threads, 1, 8);

  // The samples held: absolute [base, base + held.size()), zeros before sample 0 and past the
  // end. Frames are computed a chunk at a time, as soon as every sample they (and the next frame,
  // which the onset function reads) need has been read; samples no later frame needs are dropped.
  constexpr long kChunkFrames = 4096;
  std::vector<float> held;
  long base = -(n / 2) - hop;  // the first sample frame -1 reads
  long read_total = 0;         // samples read from the stream
  bool at_end = false;
  long frames = std::numeric_limits<long>::max();  // known once the end is reached
  held.assign(std::size_t(-base), 0.0f);           // the zeros before sample 0
  for (long f0 = 0; f0 < frames;) {
    if (cancel && cancel->load()) return StftResult{};
    long f1 = f0 + kChunkFrames;
    const long needed = f1 * hop + n / 2;  // frame f1's window ends here (the next row of f1 - 1)
    while (!at_end && read_total < needed) {
      const std::size_t want = std::size_t(std::max(needed - read_total, 65536L));
      const std::size_t at = held.size();
      held.resize(at + want);
      const std::size_t got = audio.read(held.data() + at, want);
      held.resize(at + got);
      read_total += long(got);
      if (got == 0) at_end = true;
    }
    if (at_end) {
      frames = read_total > 0 ? (read_total - 1) / hop + 1 : 0;
      f1 = std::min(f1, frames);
      if (f1 <= f0) break;
    }
    const std::size_t count = std::size_t(f1 - f0);
    sg.power.resize(sg.power.size() + count * std::size_t(stored));
    result.onset.values.resize(result.onset.values.size() + count);
    result.frame_power.resize(result.frame_power.size() + count);
    result.low_power.resize(result.low_power.size() + count);
    const FrameJob job{held.data(), base,     long(held.size()), at_end ? frames : f1 + 1,
                       &plan,       &window,  int(hop),          bins,
                       stored,      low_bins, float(4.0 / (sum_w * sum_w)), &result,
                       cancel};
    const long per = (long(count) + threads - 1) / threads;
    // A worker's exception (out of memory) is carried to the caller instead of ending the process.
    std::vector<std::thread> workers;
    std::vector<std::exception_ptr> failures(static_cast<std::size_t>(threads));
    for (int k = 1; k < threads; ++k) {
      const long a = std::min(f1, f0 + k * per), b = std::min(f1, f0 + (k + 1) * per);
      if (a < b)
        workers.emplace_back([&job, &failures, k, a, b] {
          try {
            run_frames(job, a, b);
          } catch (...) {
            failures[std::size_t(k)] = std::current_exception();
          }
        });
    }
    try {
      run_frames(job, f0, std::min(f1, f0 + per));
    } catch (...) {
      failures[0] = std::current_exception();
    }
    for (auto& w : workers) w.join();
    for (const auto& f : failures)
      if (f) std::rethrow_exception(f);
    f0 = f1;
    // Keep from the first sample frame f0 - 1 reads.
    const long keep_from = (f0 - 1) * hop - n / 2;
    if (keep_from > base) {
      held.erase(held.begin(), held.begin() + std::ptrdiff_t(keep_from - base));
      base = keep_from;
    }
  }
  if ((cancel && cancel->load()) || read_total == 0) return StftResult{};
  sg.frames = int(result.onset.values.size());
  result.samples = read_total;
  return result;
}

}  // namespace kp
