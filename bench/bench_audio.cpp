// Audio benchmark (targets: bench/README.md), a plain main:
//  1. quality: varied synthetic pieces with known beats (70-140 BPM, accelerando, no drums,
//     off-beat notes, an intro, four sample rates) written to WAV, analysed from the file by
//     kp::analyze_audio (default and paper modes) and by `aubio beat` (Debian's aubio-tools);
//     beat F-measure (mir_eval: +-70 ms, first 5 s trimmed) and tempo error per file;
//  2. speed: a 10-minute 44.1 kHz stereo WAV read and analysed end to end (best of 5), and
//     `aubio beat` on the same file.
//  3. (--set DIR) the same scores on a set made by `keypose synth --set N --out DIR`;
//     (--harder [COUNT] [--first-seed N]) on the harder music set of core/synth/harder_sets.h
//     (seeds from 20000, held out; 21000 for development), written to a temporary folder.
// Usage: bench_audio [--quality] [--speed] [--set DIR] [--harder [COUNT] [--first-seed N] [--keep]]
//                    [--analyze FILE.wav]  (default: 1 and 2)
// `--analyze FILE` runs one end-to-end analysis and nothing else, for /usr/bin/time -v.
#include <sndfile.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "../tests/core/audio/synthetic_music.h"
#include "audio/audio_analysis.h"
#include "audio/audio_file.h"
#include "eval/beat_metrics.h"
#include "synth/harder_sets.h"
#include "synth/performance_synth.h"
#include "synth/truth_file.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Case {
  const char* name;
  kp::testing::PieceSpec spec;
  bool constant_tempo;
};

kp::testing::PieceSpec spec(double rate, double bpm0, double bpm1, bool drums, double offbeat,
                            double intro, std::uint32_t seed) {
  return kp::testing::piece_spec(rate, bpm0, bpm1, drums, offbeat, intro, seed, 40.0);
}

std::vector<Case> cases() {
  return {
      {"070bpm_drums_44k", spec(44100, 70, 70, true, 0.0, 0.0, 1), true},
      {"070bpm_plucks_32k", spec(32000, 70, 70, false, 0.0, 0.0, 2), true},
      {"085bpm_offbeats_32k", spec(32000, 85, 85, false, 1.0, 0.0, 3), true},
      {"095bpm_drums_offbeats_48k", spec(48000, 95, 95, true, 1.0, 0.0, 4), true},
      {"104bpm_plucks_22k", spec(22050, 104, 104, false, 0.0, 0.0, 5), true},
      {"112bpm_intro8s_44k", spec(44100, 112, 112, true, 0.5, 8.0, 6), true},
      {"125bpm_plucks_intro6s_48k", spec(48000, 125, 125, false, 0.0, 6.0, 7), true},
      {"140bpm_drums_22k", spec(22050, 140, 140, true, 0.0, 0.0, 8), true},
      {"140bpm_plucks_offbeats_44k", spec(44100, 140, 140, false, 0.7, 0.0, 9), true},
      {"accel_080_120_drums_44k", spec(44100, 80, 120, true, 0.0, 0.0, 10), false},
      {"accel_090_135_plucks_32k", spec(32000, 90, 135, false, 0.0, 0.0, 11), false},
      {"accel_075_110_offbeats_intro_48k", spec(48000, 75, 110, false, 0.8, 5.0, 12), false},
      {"ritard_130_100_drums_22k", spec(22050, 130, 100, true, 0.5, 0.0, 13), false},
      // Off-beat chords twice as loud as the beat's notes, without drums: only the bass says
      // where the beat is.
      {"100bpm_loud_offbeats_44k", spec(44100, 100, 100, false, 2.0, 0.0, 14), true},
      {"120bpm_loud_offbeats_intro_32k", spec(32000, 120, 120, false, 2.0, 4.0, 15), true},
      {"accel_085_125_loud_offbeats_48k", spec(48000, 85, 125, false, 2.0, 0.0, 16), false},
  };
}

double cpu_seconds(int who) {
  rusage u{};
  getrusage(who, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double load_average() {
  double load = -1.0;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1.0;
    std::fclose(f);
  }
  return load;
}

// Mean absolute error (ms) of the estimates within 70 ms of a true beat.
double mean_timing_error_ms(const std::vector<double>& truth, const std::vector<double>& estimate) {
  double sum = 0.0;
  int n = 0;
  for (double b : truth) {
    double best = 1e9;
    for (double e : estimate) best = std::min(best, std::abs(e - b));
    if (best <= 0.07) sum += best, ++n;
  }
  return n ? 1000.0 * sum / n : NAN;
}

std::vector<double> aubio_beats(const std::string& wav, double* seconds, double* cpu = nullptr) {
  const std::string cmd = "aubio beat -i '" + wav + "' 2>/dev/null";
  const auto t0 = Clock::now();
  const double cpu0 = cpu_seconds(RUSAGE_CHILDREN);
  FILE* pipe = popen(cmd.c_str(), "r");
  std::vector<double> beats;
  if (!pipe) return beats;
  double t;
  while (std::fscanf(pipe, "%lf", &t) == 1) beats.push_back(t);
  pclose(pipe);
  if (seconds) *seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (cpu) *cpu = cpu_seconds(RUSAGE_CHILDREN) - cpu0;
  return beats;
}

kp::AudioAnalysis analyze_file(const std::string& path, kp::BeatTrackerParams::Mode mode) {
  kp::BeatTrackerParams p;
  p.mode = mode;
  return kp::analyze_audio(kp::load_audio(path), p);
}

bool run_quality(const fs::path& dir) {
  std::printf("%-34s %7s %7s %7s %9s %9s %7s %7s\n", "piece", "F", "F_paper", "F_aubio", "bpm_err%",
              "paper_err%", "F_full", "err_ms");
  double sum = 0.0, sum_paper = 0.0, sum_aubio = 0.0;
  bool ok = true;
  int n = 0;
  for (const Case& c : cases()) {
    const kp::testing::Piece piece = kp::testing::make_piece(c.spec);
    const std::string wav = (dir / (std::string(c.name) + ".wav")).string();
    kp::write_wav(wav, piece.audio);
    const auto ours = analyze_file(wav, kp::BeatTrackerParams::Mode::Default);
    const auto paper = analyze_file(wav, kp::BeatTrackerParams::Mode::Paper);
    const auto aubio = aubio_beats(wav, nullptr);
    const double f = kp::evaluate_beats(piece.beats, ours.beats.times_s).f_measure;
    const double f_paper = kp::evaluate_beats(piece.beats, paper.beats.times_s).f_measure;
    const double f_aubio = kp::evaluate_beats(piece.beats, aubio).f_measure;
    const double f_full = kp::beat_f_measure(piece.beats, ours.beats.times_s);  // untrimmed
    double bpm_err = NAN, paper_err = NAN;
    if (c.constant_tempo) {
      bpm_err = 100.0 * (ours.beats.bpm - c.spec.bpm_start) / c.spec.bpm_start;
      paper_err = 100.0 * (paper.beats.bpm - c.spec.bpm_start) / c.spec.bpm_start;
      if (!(std::abs(bpm_err) <= 1.0)) ok = false;
    }
    if (f < f_aubio) ok = false;
    std::printf("%-34s %7.4f %7.4f %7.4f %9.3f %9.3f %7.4f %7.2f\n", c.name, f, f_paper, f_aubio,
                bpm_err, paper_err, f_full, mean_timing_error_ms(piece.beats, ours.beats.times_s));
    sum += f, sum_paper += f_paper, sum_aubio += f_aubio, ++n;
  }
  std::printf("%-34s %7.4f %7.4f %7.4f\n", "mean", sum / n, sum_paper / n, sum_aubio / n);
  if (sum / n < 0.95) ok = false;
  std::printf("quality targets (mean F >= 0.95, F >= aubio per file, tempo within 1%%): %s\n",
              ok ? "MET" : "NOT MET");
  return ok;
}

// A set written by `keypose synth --set N --out DIR` (core/synth, another generator than the one
// above, which this tracker was not tuned on): every DIR/perf-*/music.wav against its
// truth.json beats (audio clock).
bool run_set(const fs::path& dir) {
  std::vector<fs::path> folders;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && fs::exists(e.path() / "truth.json")) folders.push_back(e.path());
  std::sort(folders.begin(), folders.end());
  std::printf("%-10s %6s %6s %6s %7s %7s %8s %7s  %s\n", "piece", "bpm", "accel", "drums", "F",
              "F_paper", "F_aubio", "err_ms", "kind");
  double sum = 0.0, sum_paper = 0.0, sum_aubio = 0.0;
  int n = 0, below_aubio = 0;
  for (const fs::path& folder : folders) {
    std::ifstream in(folder / "truth.json");
    const nlohmann::json truth = nlohmann::json::parse(in);
    const std::vector<double> beats = truth.at("beats_audio").get<std::vector<double>>();
    const std::string wav = (folder / truth.at("files").at("music").get<std::string>()).string();
    const auto ours = analyze_file(wav, kp::BeatTrackerParams::Mode::Default);
    const auto paper = analyze_file(wav, kp::BeatTrackerParams::Mode::Paper);
    const double f = kp::evaluate_beats(beats, ours.beats.times_s).f_measure;
    const double f_paper = kp::evaluate_beats(beats, paper.beats.times_s).f_measure;
    const double f_aubio = kp::evaluate_beats(beats, aubio_beats(wav, nullptr)).f_measure;
    const auto& g = truth.at("generator");
    std::string kind;  // the harder material's settings, as truth.json names them
    for (const char* key : {"style", "meter", "swing", "syncopation", "rubato"})
      if (g.contains(key))
        kind += std::string(kind.empty() ? "" : " ") + key + "=" + g.at(key).dump();
    if (g.at("offbeat_level").get<double>() > 1.0)
      kind +=
          std::string(kind.empty() ? "" : " ") + "offbeat_level=" + g.at("offbeat_level").dump();
    std::printf("%-10s %6.1f %6s %6s %7.4f %7.4f %8.4f %7.2f  %s\n", folder.filename().c_str(),
                g.at("bpm").get<double>(), g.at("accelerate_to_bpm").is_null() ? "-" : "yes",
                g.at("drums").get<bool>() ? "yes" : "no", f, f_paper, f_aubio,
                mean_timing_error_ms(beats, ours.beats.times_s), kind.c_str());
    sum += f, sum_paper += f_paper, sum_aubio += f_aubio, ++n;
    if (f < f_aubio) ++below_aubio;
  }
  if (n == 0) return false;
  std::printf("mean F %.4f (paper %.4f, aubio %.4f) over %d pieces; below aubio on %d\n", sum / n,
              sum_paper / n, sum_aubio / n, n, below_aubio);
  return sum / n >= 0.95 && below_aubio == 0;
}

// The harder music set (core/synth/harder_sets.h) written into dir/perf-NN, as `keypose synth
// --set` writes the measurement set.
void write_harder_set(const fs::path& dir, int count, uint64_t first_seed) {
  fs::remove_all(dir);
  const auto set = kp::synth::harder_music_set(count, first_seed);
  for (std::size_t i = 0; i < set.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "perf-%02zu", i + 1);
    const auto p = kp::synth::synthesize_performance(set[i]);
    kp::synth::write_performance(p, (dir / name).string(), kp::synth::MotionFormat::C3d);
  }
}

// 10 minutes of 44.1 kHz stereo, 16-bit: the synthetic piece in both channels with the right
// one a little quieter.
std::string write_long_stereo(const fs::path& dir) {
  const std::string path = (dir / "ten_minutes_44k_stereo.wav").string();
  if (fs::exists(path)) return path;
  kp::testing::PieceSpec s = spec(44100, 96, 112, true, 0.6, 2.0, 42);
  s.duration_s = 600.0;
  const kp::testing::Piece piece = kp::testing::make_piece(s);
  SF_INFO info{};
  info.samplerate = 44100;
  info.channels = 2;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
  std::vector<float> frames(piece.audio.samples.size() * 2);
  for (std::size_t i = 0; i < piece.audio.samples.size(); ++i) {
    frames[2 * i] = piece.audio.samples[i];
    frames[2 * i + 1] = 0.8f * piece.audio.samples[i];
  }
  sf_writef_float(f, frames.data(), sf_count_t(piece.audio.samples.size()));
  sf_close(f);
  return path;
}

double end_to_end(const std::string& path, kp::AudioAnalysis* out = nullptr) {
  const auto t0 = Clock::now();
  kp::AudioAnalysis a = analyze_file(path, kp::BeatTrackerParams::Mode::Default);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (out) *out = std::move(a);
  return s;
}

bool run_speed(const fs::path& dir) {
  const std::string path = write_long_stereo(dir);
  double best = 1e9;
  kp::AudioAnalysis a;
  const double load = load_average();
  const double cpu0 = cpu_seconds(RUSAGE_SELF);
  for (int i = 0; i < 5; ++i) best = std::min(best, end_to_end(path, i == 0 ? &a : nullptr));
  const double cpu = (cpu_seconds(RUSAGE_SELF) - cpu0) / 5.0;
  double aubio_s = 0.0, aubio_cpu = 0.0;
  const auto aubio = aubio_beats(path, &aubio_s, &aubio_cpu);
  std::printf(
      "10-minute 44.1 kHz stereo WAV (load average %.1f on %u cores):\n"
      "  ours: %.3f s wall (best of 5), %.3f s CPU (mean); %zu beats, %.2f BPM; spectrogram %d x "
      "%d = %.1f MB\n"
      "  aubio beat: %.3f s wall, %.3f s CPU; %zu beats\n  ratio: %.1fx wall, %.1fx CPU\n",
      load, std::thread::hardware_concurrency(), best, cpu, a.beats.times_s.size(), a.beats.bpm,
      a.spectrogram.frames, a.spectrogram.bins, double(a.spectrogram.power.size()) * 4.0 / 1e6,
      aubio_s, aubio_cpu, aubio.size(), aubio_s / best, aubio_cpu / cpu);
  const bool ok = best <= 0.3 && best < aubio_s / 3.0;
  std::printf(
      "speed targets (<= 0.3 s, < 1/3 of aubio): %s; peak memory: /usr/bin/time -v bench_audio "
      "--analyze %s\n",
      ok ? "MET" : "NOT MET", path.c_str());
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  bool quality = false, speed = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--quality")
      quality = true;
    else if (arg == "--speed")
      speed = true;
    else if (arg == "--set" && i + 1 < argc) {
      return run_set(argv[++i]) ? 0 : 1;
    } else if (arg == "--harder") {
      int count = 16;
      uint64_t seed = kp::synth::kHarderMusicHeldOutSeed;
      if (i + 1 < argc && argv[i + 1][0] != '-') count = std::max(1, std::atoi(argv[++i]));
      if (i + 2 < argc && std::string(argv[i + 1]) == "--first-seed")
        seed = std::strtoull(argv[i + 2], nullptr, 10), i += 2;
      const bool keep = i + 1 < argc && std::string(argv[i + 1]) == "--keep";
      const fs::path dir =
          fs::temp_directory_path() / ("kp_bench_audio_harder_" + std::to_string(seed));
      write_harder_set(dir, count, seed);
      const bool ok = run_set(dir);
      if (keep)
        std::printf("files kept in %s\n", dir.c_str());
      else
        fs::remove_all(dir);
      return ok ? 0 : 1;
    } else if (arg == "--analyze" && i + 1 < argc) {
      const double s = end_to_end(argv[++i]);
      std::printf("analysed in %.3f s\n", s);
      return 0;
    } else {
      std::fprintf(stderr,
                   "usage: bench_audio [--quality] [--speed] [--set DIR] [--harder [COUNT] "
                   "[--first-seed N] [--keep]] [--analyze FILE.wav]\n");
      return 2;
    }
  }
  if (!quality && !speed) quality = speed = true;
  const fs::path dir = fs::temp_directory_path() / "kp_bench_audio";
  fs::create_directories(dir);
  bool ok = true;
  if (quality) ok = run_quality(dir) && ok;
  if (speed) ok = run_speed(dir) && ok;
  return ok ? 0 : 1;
}
