#include "audio/spectrogram.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "audio/huge_pages.h"
#include "audio/onset_function.h"
#include "audio/sample_source.h"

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
  const float* samples;  // finite samples [base, base + count) of the music (zeros outside it)
  long base;
  long count;
  const RealFftPlan* plan;
  const std::vector<float>* window;
  int hop;
  int bins;         // all bins, n/2 + 1
  int stored_bins;  // bins kept in the spectrogram
  int low_bins;     // bins of the bass band
  float scale;      // power normalisation
  float* power;     // where frame t's stored bins go: power + (t - power_first) * stored_bins
  long power_first;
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
  const long frames = job.out->spectrogram.frames;
  if (i < 0 || i >= frames) {
    std::fill(row, row + job.bins, 0.0f);
    return;
  }
  const long start = i * job.hop - n / 2 - job.base;  // in the chunk
  const float* x = job.samples;
  const long count = job.count;
  const float* w = job.window->data();
  if (start >= 0 && start + n <= count) {
    const float* s = x + start;
    for (int j = 0; j < n; ++j) in[j] = s[j] * w[j];
  } else {  // not inside the chunk (it always is, as compute_stft_onsets reads it): zeros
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
  for (long t = first; t < last; ++t) {
    if (job.cancel && (t & 255) == 0 && job.cancel->load(std::memory_order_relaxed)) return;
    frame_power(job, t + 1, in.get(), spec.get(), next);
    job.out->onset.values[std::size_t(t)] = onset_sum(prev, cur, next, job.bins);
    const float low = lane_sum(cur, job.low_bins);
    job.out->frame_power[std::size_t(t)] =
        low + lane_sum(cur + job.low_bins, job.bins - job.low_bins);
    job.out->low_power[std::size_t(t)] = low;
    std::copy(cur, cur + job.stored_bins,
              job.power + std::ptrdiff_t(t - job.power_first) * job.stored_bins);
    std::swap(prev, cur);
    std::swap(cur, next);
  }
}

}  // namespace

StftResult compute_stft_onsets(const AudioBuffer& audio, const StftSettings& settings,
                               const std::atomic<bool>* cancel) {
  const std::shared_ptr<const AudioBuffer> borrowed(std::shared_ptr<const AudioBuffer>(), &audio);
  return compute_stft_onsets(*buffer_samples(borrowed), settings, cancel);
}

StftResult compute_stft_onsets(const SampleSource& audio, const StftSettings& settings,
                               const std::atomic<bool>* cancel) {
  if (settings.window < 16) throw std::invalid_argument("STFT window must be at least 16 samples");
  if (settings.hop < 1) throw std::invalid_argument("STFT hop must be at least 1 sample");
  StftResult result;
  if (audio.frame_count() <= 0 || !(audio.sample_rate() > 0.0)) return result;

  const int n = settings.window;
  const int bins = n / 2 + 1;
  const double bin_hz = audio.sample_rate() / n;
  int stored = bins;
  if (settings.stored_max_hz > 0.0)
    stored = std::clamp(int(std::floor(settings.stored_max_hz / bin_hz)) + 1, 1, bins);
  const long frames = (audio.frame_count() - 1) / settings.hop + 1;

  Spectrogram& sg = result.spectrogram;
  sg.frames = int(frames);
  sg.bins = stored;
  sg.frame_rate = audio.sample_rate() / settings.hop;
  sg.first_frame_time_s = 0.0;
  sg.bin_hz = bin_hz;
  if (!settings.power_sink)
    resize_with_huge_pages(sg.power, std::size_t(frames) * std::size_t(stored));
  result.onset.frame_rate = sg.frame_rate;
  result.onset.first_time_s = onset_latency_samples(settings.hop) / audio.sample_rate();
  result.onset.values.assign(std::size_t(frames), 0.0f);
  result.frame_power.assign(std::size_t(frames), 0.0f);
  result.low_power.assign(std::size_t(frames), 0.0f);
  const int low_bins = std::clamp(int(std::ceil(settings.low_band_hz / bin_hz)), 1, bins);

  const std::vector<float> window = gaussian_window(n);
  double sum_w = 0.0;
  for (float v : window) sum_w += v;
  const RealFftPlan plan(n);
  // A full-scale sine gives a peak bin power of about 1.
  const float scale = float(4.0 / (sum_w * sum_w));
  const int threads = std::clamp(settings.threads, 1, 8);
  // The music is read a chunk of frames at a time (about 2 M samples), with the half window
  // and one hop on either side that its first and last frames (and their neighbours) reach.
  const long chunk_frames = std::max(1L, (1L << 21) / settings.hop);
  std::vector<float> chunk;
  std::vector<float> chunk_power;  // with a sink: the chunk's stored bins
  for (long first = 0; first < frames; first += chunk_frames) {
    const long last = std::min(frames, first + chunk_frames);
    const long base = (first - 1) * settings.hop - n / 2;
    const long count = (last - first + 2) * settings.hop + n;
    audio.read(base, count, chunk);
    float* power = sg.power.data();
    long power_first = 0;
    if (settings.power_sink) {
      chunk_power.resize(std::size_t(last - first) * std::size_t(stored));
      power = chunk_power.data();
      power_first = first;
    }
    const FrameJob job{chunk.data(), base,     count, &plan, &window,     settings.hop, bins,
                       stored,       low_bins, scale, power, power_first, &result,      cancel};
    const long per = (last - first + threads - 1) / threads;
    // A worker's exception (out of memory) is carried to the caller instead of ending the process.
    std::vector<std::thread> workers;
    std::vector<std::exception_ptr> failures(static_cast<std::size_t>(threads));
    for (int k = 1; k < threads; ++k) {
      const long a = std::min(last, first + k * per), b = std::min(last, first + (k + 1) * per);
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
      run_frames(job, first, std::min(last, first + per));
    } catch (...) {
      failures[0] = std::current_exception();
    }
    for (auto& w : workers) w.join();
    for (const auto& f : failures)
      if (f) std::rethrow_exception(f);
    if (cancel && cancel->load()) return StftResult{};
    if (settings.power_sink) settings.power_sink(sg, {first, last - first, chunk_power.data()});
  }
  if (cancel && cancel->load()) return StftResult{};
  return result;
}

}  // namespace kp
