// Analysis benchmark (targets: bench/README.md), a plain main:
//  1. accuracy: synthetic performances from kp::synth::measurement_set (seeds from 1000: never
//     used by the tests) written to WAV + C3D, read back and analysed like `keypose analyze`
//     does; key poses scored against truth.json (tolerance a quarter of the beat period) for the
//     default rules, the paper's rules and the motion-only baseline; false detections on the
//     walking decoys counted separately.
//  2. speed: a 10-minute performance (44.1 kHz stereo WAV + 120 fps 39-marker C3D): the rule
//     stage re-run alone (best of 20), and the whole analysis from the files (best of 3).
// Usage: bench_analysis [--accuracy [COUNT [DURATION_S]]] [--speed] [--verbose]
//                       [--first-seed N] [--set KEY=VALUE]... [--no-music-only]
//                       [--kind standard|harder-music|continuous|seldom-stopping] [--preset NAME]
//        (default: both; COUNT 16, DURATION 45 s, seeds from 1000; --set changes a parameter
//        of both rule variants, for development sweeps on other seeds; --no-music-only skips the
//        music-aware analyses, for quick sweeps of the rhythm read from the motion; --verbose
//        lists each false and missed key pose, without music its nearest true beat and pose)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "analysis/pipeline.h"
#include "audio/audio_file.h"
#include "eval/beat_metrics.h"
#include "eval/key_pose_matching.h"
#include "motion/body_model.h"
#include "motion/motion_file.h"
#include "motion/motion_processing.h"
#include "synth/harder_sets.h"
#include "synth/performance_synth.h"
#include "synth/synthetic_set.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Inputs {
  kp::AnalysisInputs inputs;
  kp::synth::Performance truth;
};

// Synthesises, writes the files and reads them back, so the analysis sees what a user's files give.
Inputs load_case(const kp::synth::SynthSettings& settings, const fs::path& dir) {
  Inputs c{{}, kp::synth::synthesize_performance(settings)};
  const auto files =
      kp::synth::write_performance(c.truth, dir.string(), kp::synth::MotionFormat::C3d);
  c.inputs.audio = std::make_shared<kp::AudioBuffer>(kp::load_audio(files.music));
  c.inputs.motion = std::make_shared<kp::MotionClip>(kp::load_motion(files.c3d));
  c.inputs.offset_s = settings.offset_s;
  return c;
}

std::vector<double> times(const std::vector<kp::KeyPoseDetection>& k) {
  std::vector<double> t;
  for (const auto& x : k) t.push_back(x.time_s);
  return t;
}

double median_interval(const std::vector<double>& beats) {
  std::vector<double> d;
  for (std::size_t i = 1; i < beats.size(); ++i) d.push_back(beats[i] - beats[i - 1]);
  if (d.empty()) return 0.5;
  std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
  return d[d.size() / 2];
}

struct Tally {
  int reference = 0, detected = 0, hits = 0, false_detections = 0, decoy_hits = 0;
  void add(const kp::KeyPoseScore& s, int decoys) {
    reference += s.reference_count, detected += s.detected_count, hits += s.hits;
    false_detections += s.false_detections, decoy_hits += decoys;
  }
  double f1() const { return reference + detected ? 2.0 * hits / (reference + detected) : 0.0; }
};

// Detections within the tolerance of a walking decoy (and not matched to a true key pose).
int decoy_detections(const std::vector<double>& detected, const kp::KeyPoseScore& s,
                     const std::vector<kp::synth::TruthDecoy>& decoys, double tolerance) {
  int n = 0;
  for (std::size_t i = 0; i < detected.size(); ++i) {
    if (s.match[i] >= 0) continue;
    for (const auto& d : decoys)
      if (std::fabs(detected[i] - d.time_s) <= tolerance) {
        ++n;
        break;
      }
  }
  return n;
}

void print_tally(const char* name, const Tally& t) {
  std::printf("  %-26s detected %5d  rate %5.1f%% (%d/%d)  false %4d  on decoys %3d  F1 %.3f\n",
              name, t.detected, t.reference ? 100.0 * t.hits / t.reference : 0.0, t.hits,
              t.reference, t.false_detections, t.decoy_hits, t.f1());
}

// How a tempo read from the motion relates to the true one (medians of the beat intervals).
enum class TempoLevel { Right, Double, Half, Other };
TempoLevel tempo_level(double estimated_period, double true_period) {
  if (!(estimated_period > 0) || !(true_period > 0)) return TempoLevel::Other;
  const double r = estimated_period / true_period;
  if (std::fabs(r - 1.0) < 0.04) return TempoLevel::Right;
  if (std::fabs(r - 0.5) < 0.02) return TempoLevel::Double;
  if (std::fabs(r - 2.0) < 0.08) return TempoLevel::Half;
  return TempoLevel::Other;
}

// The true beats from the first key pose to the last (where the motion shows a rhythm) that
// have an estimated beat within a tenth of their period (the rule's window); their errors.
struct BeatMatch {
  int truth = 0, matched = 0;
  std::vector<double> errors_s;
  void add(const std::vector<double>& truth_beats, const std::vector<double>& reference,
           const std::vector<double>& estimated) {
    if (reference.empty() || estimated.empty()) return;
    for (std::size_t i = 0; i < truth_beats.size(); ++i) {
      const double b = truth_beats[i];
      if (b < reference.front() - 1e-6 || b > reference.back() + 1e-6) continue;
      const double period =
          i + 1 < truth_beats.size() ? truth_beats[i + 1] - b : b - truth_beats[i - 1];
      const auto it = std::lower_bound(estimated.begin(), estimated.end(), b);
      double e = 1e9;
      if (it != estimated.end()) e = std::min(e, std::fabs(*it - b));
      if (it != estimated.begin()) e = std::min(e, std::fabs(*(it - 1) - b));
      ++truth;
      if (e <= 0.1 * period) ++matched, errors_s.push_back(e);
    }
  }
  double median_error_ms() {
    if (errors_s.empty()) return 0.0;
    std::nth_element(errors_s.begin(), errors_s.begin() + std::ptrdiff_t(errors_s.size() / 2),
                     errors_s.end());
    return 1e3 * errors_s[errors_s.size() / 2];
  }
};

// Which generated set --accuracy runs on (--kind): the measurement set, or one of the harder ones
// (core/synth/harder_sets.h).
enum class SetKind { Standard, HarderMusic, Continuous, SeldomStopping };

std::vector<kp::synth::SynthSettings> make_set(SetKind kind, int count, uint64_t first_seed,
                                               double duration) {
  switch (kind) {
    case SetKind::HarderMusic:
      return kp::synth::harder_music_set(count, first_seed, duration);
    case SetKind::Continuous:
      return kp::synth::continuous_dance_set(count, first_seed, duration);
    case SetKind::SeldomStopping:
      return kp::synth::seldom_stopping_set(count, first_seed, duration);
    case SetKind::Standard:
      break;
  }
  return kp::synth::measurement_set(count, first_seed, duration);
}

void accuracy(SetKind kind, int count, double duration, uint64_t first_seed,
              const kp::Parameters& params, bool verbose, bool no_music_only) {
  const auto set = make_set(kind, count, first_seed, duration);
  double beat_f_sum = 0.0;
  // One folder per process: two sweeps running at once must not delete each other's files.
  const fs::path root =
      fs::temp_directory_path() / ("kp_bench_analysis_" + std::to_string(getpid()));
  Tally total_default, total_paper, total_baseline, total_no_music;
  int levels[4] = {0, 0, 0, 0};
  BeatMatch beat_match;
  std::printf("accuracy: %d performances of %.0f s (seeds %llu..%llu)\n", count, duration,
              (unsigned long long)set.front().seed, (unsigned long long)set.back().seed);
  for (const auto& settings : set) {
    const Inputs c = load_case(settings, root / std::to_string(settings.seed));
    std::vector<double> reference;
    for (const auto& k : c.truth.dance.key_poses)
      reference.push_back(c.truth.motion_time(k.time_s));
    std::vector<kp::synth::TruthDecoy> decoys = c.truth.dance.decoys;
    for (auto& d : decoys) d.time_s = c.truth.motion_time(d.time_s);
    const double tol = kp::default_keypose_tolerance(median_interval(c.truth.beats_s));

    kp::AnalysisInputs motion_only = c.inputs;  // no music: the rhythm read from the motion
    motion_only.audio = nullptr;
    const kp::AnalysisResult no_music = kp::analyze(motion_only, params);
    const auto nm = times(no_music.keyposes_by_method[0]);
    const auto snm = kp::score_keyposes(nm, reference, tol);
    total_no_music.add(snm, decoy_detections(nm, snm, decoys, tol));
    const TempoLevel level =
        tempo_level(median_interval(no_music.beats.times_s), median_interval(c.truth.beats_s));
    ++levels[int(level)];
    beat_match.add(c.truth.beats_s, reference, no_music.beats.times_s);
    const char* level_name[] = {"right", "DOUBLE", "HALF", "OTHER"};
    std::string nm_detail;  // verbose: the no-music rule's false detections, near which truth
    if (verbose) {
      for (std::size_t i = 0; i < nm.size(); ++i) {
        if (snm.match[i] >= 0) continue;
        std::string parts;
        for (const auto& part : no_music.keyposes_by_method[0][i].parts) parts += " " + part;
        double beat = 1e9, pose = 1e9;
        for (double b : c.truth.beats_s)
          if (std::fabs(b - nm[i]) < std::fabs(beat)) beat = b - nm[i];
        for (double r : reference)
          if (std::fabs(r - nm[i]) < std::fabs(pose)) pose = r - nm[i];
        char line[256];
        std::snprintf(line, sizeof line,
                      "    no music false %.3f:%s (nearest true beat %+.3f s, key pose %+.3f s)\n",
                      nm[i], parts.c_str(), beat, pose);
        nm_detail += line;
      }
    }
    if (no_music_only) {
      std::printf(
          "seed %llu  %5.1f%s BPM %3.0f fps: no music F1 %.3f (from motion %.1f BPM%s, %s)\n",
          (unsigned long long)settings.seed, settings.bpm, settings.accelerate_to_bpm ? "->" : "  ",
          settings.fps, snm.f1, no_music.beats.bpm, no_music.tempo_doubled ? " doubled" : "",
          level_name[int(level)]);
      std::fputs(nm_detail.c_str(), stdout);
      continue;
    }
    const kp::AnalysisResult robust = kp::analyze(c.inputs, params);
    const double beat_f = kp::evaluate_beats(c.truth.beats_s, robust.beats.times_s).f_measure;
    beat_f_sum += beat_f;
    kp::Parameters paper_params = params;
    paper_params.set_variant("paper");
    const kp::AnalysisResult paper = kp::analyze(c.inputs, paper_params);
    const auto d = times(robust.keyposes_by_method[0]), p = times(paper.keyposes_by_method[0]),
               b = times(robust.keyposes_by_method[1]);
    const auto sd = kp::score_keyposes(d, reference, tol),
               sp = kp::score_keyposes(p, reference, tol),
               sb = kp::score_keyposes(b, reference, tol);
    total_default.add(sd, decoy_detections(d, sd, decoys, tol));
    total_paper.add(sp, decoy_detections(p, sp, decoys, tol));
    total_baseline.add(sb, decoy_detections(b, sb, decoys, tol));
    std::printf(
        "seed %llu  %5.1f%s BPM %3.0f fps  noise %.1f mm  gaps %d  decoys %zu: "
        "F1 default %.3f  paper %.3f  baseline %.3f  no music %.3f (beats %.1f BPM%s F %.3f, "
        "from motion %.1f BPM%s, %s)\n",
        (unsigned long long)settings.seed, settings.bpm, settings.accelerate_to_bpm ? "->" : "  ",
        settings.fps, settings.noise_mm, settings.gaps, decoys.size(), sd.f1, sp.f1, sb.f1, snm.f1,
        robust.beats.bpm, robust.tempo_doubled ? " doubled" : "", beat_f, no_music.beats.bpm,
        no_music.tempo_doubled ? " doubled" : "", level_name[int(level)]);
    std::fputs(nm_detail.c_str(), stdout);
    if (verbose) {
      for (std::size_t i = 0; i < d.size(); ++i) {
        if (sd.match[i] >= 0) continue;
        std::string parts;
        for (const auto& part : robust.keyposes_by_method[0][i].parts) parts += " " + part;
        std::printf("    false %.3f:%s\n", d[i], parts.c_str());
        for (const auto& seg : c.truth.dance.segments)
          if (c.truth.motion_time(seg.start_s) <= d[i] + 0.01 &&
              c.truth.motion_time(seg.end_s) >= d[i] - 0.01)
            std::printf("      in %s %.3f..%.3f\n", kp::synth::segment_kind_key(seg.kind),
                        c.truth.motion_time(seg.start_s), c.truth.motion_time(seg.end_s));
      }
      std::vector<bool> found(reference.size(), false);
      for (int m : sd.match)
        if (m >= 0) found[std::size_t(m)] = true;
      for (std::size_t i = 0; i < reference.size(); ++i)
        if (!found[i]) std::printf("    missed %.3f\n", reference[i]);
    }
  }
  std::printf("totals:\n");
  if (!no_music_only) {
    print_tally("music-aware, default", total_default);
    print_tally("music-aware, paper rules", total_paper);
    print_tally("motion only (baseline [8])", total_baseline);
    std::printf("  beats of the music (mir_eval F, +-70 ms): mean F %.4f over %d\n",
                beat_f_sum / double(count), count);
  }
  print_tally("no music (rhythm of motion)", total_no_music);
  std::printf(
      "  tempo read from the motion (median beat interval within 4 %% of the truth's): right %d, "
      "double %d, half %d, other %d of %d\n",
      levels[0], levels[1], levels[2], levels[3], count);
  std::printf(
      "  beats from the motion: %.1f%% of the true beats from the first key pose to the last "
      "within a tenth of a period (%d/%d), median error %.1f ms\n",
      beat_match.truth ? 100.0 * beat_match.matched / beat_match.truth : 0.0, beat_match.matched,
      beat_match.truth, beat_match.median_error_ms());
  fs::remove_all(root);
}

void speed() {
  kp::synth::SynthSettings s;
  s.seed = 2024;
  s.duration_s = 600.0;
  s.bpm = 100.0;
  s.fps = 120.0;
  s.sample_rate = 44100.0;
  s.noise_mm = 0.5;
  s.gaps = 20;
  const fs::path dir = fs::temp_directory_path() / "kp_bench_analysis_speed";
  auto p = kp::synth::synthesize_performance(s);
  const auto files = kp::synth::write_performance(p, dir.string(), kp::synth::MotionFormat::C3d);
  std::printf("speed: 10-minute performance: %s (%.1f MB), %s (%.1f MB)\n", files.music.c_str(),
              double(fs::file_size(files.music)) / 1e6, files.c3d.c_str(),
              double(fs::file_size(files.c3d)) / 1e6);

  double whole = 1e9;
  kp::AnalysisPipeline pipeline;
  for (int i = 0; i < 3; ++i) {
    const auto t0 = Clock::now();
    kp::AnalysisInputs in;
    in.audio = std::make_shared<kp::AudioBuffer>(kp::load_audio(files.music));
    in.motion = std::make_shared<kp::MotionClip>(kp::load_motion(files.c3d));
    pipeline = kp::AnalysisPipeline();
    pipeline.set_inputs(in);
    pipeline.run();
    whole = std::min(whole, seconds_since(t0));
  }
  std::printf(
      "  whole analysis from the files (load + audio + motion + rules), best of 3: %.3f s\n",
      whole);
  {  // where the time goes (one run each)
    auto t0 = Clock::now();
    const auto audio = kp::load_audio(files.music);
    const double t_load_audio = seconds_since(t0);
    t0 = Clock::now();
    const auto clip = kp::load_motion(files.c3d);
    const double t_load_motion = seconds_since(t0);
    t0 = Clock::now();
    kp::analyze_audio(audio, kp::BeatTrackerParams{});
    const double t_audio = seconds_since(t0);
    t0 = Clock::now();
    const auto body = kp::BodyModel::detect(clip);
    kp::process_motion(clip, body);
    const double t_motion = seconds_since(t0);
    std::printf(
        "  parts: load WAV %.3f s, load C3D %.3f s, audio analysis %.3f s, motion processing "
        "%.3f s\n",
        t_load_audio, t_load_motion, t_audio, t_motion);
  }
  std::printf("  %zu beats, %zu key poses\n", pipeline.result().beats.times_s.size(),
              pipeline.result().keyposes.size());

  double rules = 1e9;
  kp::Parameters params;
  for (int i = 0; i < 20; ++i) {
    params.set("hands.stop_ratio", 0.10 + 0.005 * i);  // a slider move
    pipeline.set_parameters(params);
    const auto t0 = Clock::now();
    pipeline.run();
    rules = std::min(rules, seconds_since(t0));
  }
  const auto runs = pipeline.stage_runs();
  std::printf(
      "  rule stage re-run (threshold change), best of 20: %.2f ms  "
      "(stage runs: audio %d, motion %d, beats %d, rules %d)\n",
      rules * 1e3, runs.audio, runs.motion, runs.beats, runs.rules);
  fs::remove_all(dir);
}

}  // namespace

int main(int argc, char** argv) {
  bool do_accuracy = false, do_speed = false, verbose = false, no_music_only = false;
  int count = 16;
  double duration = 45.0;
  uint64_t first_seed = kp::synth::kMeasurementFirstSeed;
  bool seed_given = false;
  SetKind kind = SetKind::Standard;
  kp::Parameters params;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--kind") &&
        i + 1 < argc) {  // standard, harder-music, continuous, seldom-stopping
      const std::string k = argv[++i];
      if (k == "harder-music")
        kind = SetKind::HarderMusic;
      else if (k == "continuous")
        kind = SetKind::Continuous;
      else if (k == "seldom-stopping")
        kind = SetKind::SeldomStopping;
      else if (k != "standard")
        return 2;
      continue;
    }
    if (!std::strcmp(argv[i], "--preset") && i + 1 < argc) {  // before any --set
      params = kp::Parameters::preset(argv[++i]);
      continue;
    }
    if (!std::strcmp(argv[i], "--first-seed") && i + 1 < argc) {
      first_seed = std::strtoull(argv[++i], nullptr, 10);
      seed_given = true;
      continue;
    }
    if (!std::strcmp(argv[i], "--set") && i + 1 < argc) {  // --set key=value
      const std::string kv = argv[++i];
      const auto eq = kv.find('=');
      if (eq == std::string::npos) return 2;
      params.set(kv.substr(0, eq), std::atof(kv.c_str() + eq + 1));
      continue;
    }
    if (!std::strcmp(argv[i], "--accuracy")) {
      do_accuracy = true;
      if (i + 1 < argc && argv[i + 1][0] != '-') count = std::max(1, std::atoi(argv[++i]));
      if (i + 1 < argc && argv[i + 1][0] != '-') duration = std::max(5.0, std::atof(argv[++i]));
    } else if (!std::strcmp(argv[i], "--speed")) {
      do_speed = true;
    } else if (!std::strcmp(argv[i], "--verbose")) {
      verbose = true;
    } else if (!std::strcmp(argv[i], "--no-music-only")) {
      no_music_only = true;
    } else {
      std::fprintf(stderr,
                   "usage: bench_analysis [--accuracy [COUNT [DURATION_S]]] [--speed] [--verbose]\n"
                   "       [--first-seed N] [--kind "
                   "standard|harder-music|continuous|seldom-stopping] [--preset NAME]\n"
                   "       [--set KEY=VALUE]... [--no-music-only]\n");
      return 2;
    }
  }
  if (!do_accuracy && !do_speed) do_accuracy = do_speed = true;
  if (!seed_given && kind == SetKind::HarderMusic) first_seed = kp::synth::kHarderMusicHeldOutSeed;
  if (!seed_given && kind == SetKind::Continuous) first_seed = kp::synth::kContinuousHeldOutSeed;
  try {
    if (do_accuracy) accuracy(kind, count, duration, first_seed, params, verbose, no_music_only);
    if (do_speed) speed();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_analysis: %s\n", e.what());
    return 1;
  }
  return 0;
}
