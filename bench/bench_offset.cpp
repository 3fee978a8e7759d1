// Offset and drift estimation (analysis/offset_estimation.h) on generated performances with known
// clocks: offsets uniform in -2.5..+2.5 s, drifts uniform in -500..+500 ppm, tempo 80-140 BPM,
// key poses 2-6 beats apart, the key poses accented in the music (SynthSettings::
// accent_key_poses) unless "plain". Error of the estimated mapping at the start and at the end of
// the motion; the target is <= 5 ms at both on >= 95 % of cases and no case a whole beat off.
//
//   bench_offset [CASES=40] [FIRST_SEED=1000] [DURATION_S=600] [accent|plain]
//
// Seeds from 1000 are the held-out set; seeds below 1000 were used while tuning. Diagnostics:
// KP_DIAG=1 prints the tracked beats' error against the true ones, KP_TRUE_BEATS=1 lines the
// stops up with the true beats instead (what the stops alone allow).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "analysis/offset_estimation.h"
#include "analysis/pipeline.h"
#include "synth/performance_synth.h"
#include "synth/synth_random.h"

namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::size_t(std::clamp(q, 0.0, 1.0) * double(v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IONBF, 0);
  const int cases = argc > 1 ? std::atoi(argv[1]) : 40;
  const int first_seed = argc > 2 ? std::atoi(argv[2]) : 1000;
  const double duration = argc > 3 ? std::atof(argv[3]) : 600.0;
  const bool accent = !(argc > 4 && std::string(argv[4]) == "plain");
  int good = 0, whole_beat = 0, found = 0;
  std::vector<double> errors, confidences, seconds;
  std::printf(
      "seed   bpm  offset   drift |  est offset  est drift | err start  err end | conf  "
      "second (offset, support/stops)\n");
  for (int c = 0; c < cases; ++c) {
    const int seed = first_seed + c;
    kp::synth::RandomSource pick = kp::synth::RandomSource::stream(std::uint64_t(seed), 77);
    kp::synth::SynthSettings s;
    s.seed = std::uint64_t(seed);
    s.duration_s = duration;
    s.bpm = pick.uniform(80.0, 140.0);
    s.offset_s = pick.uniform(-2.5, 2.5);
    s.drift_ppm = pick.uniform(-500.0, 500.0);
    s.accent_key_poses = accent;
    s.dance.phrase_max_beats = 6;
    const kp::synth::Performance p = kp::synth::synthesize_performance(s);

    const auto t0 = std::chrono::steady_clock::now();
    kp::AnalysisPipeline pipeline;
    kp::AnalysisInputs in;
    in.audio = std::make_shared<kp::AudioBuffer>(p.music);
    in.motion = std::make_shared<kp::MotionClip>(p.markers);
    pipeline.set_inputs(in);
    pipeline.run();
    const auto motion = pipeline.motion_stage();
    kp::AudioAnalysis music = *pipeline.audio_analysis();
    if (std::getenv("KP_TRUE_BEATS")) music.beats.times_s = p.beats_audio_s;  // diagnostics
    if (std::getenv("KP_DIAG")) {  // tracked beats against the true ones
      double sum = 0, sq = 0;
      int n = 0;
      for (double b : music.beats.times_s) {
        double best = 1e9;
        for (double t : p.beats_audio_s)
          if (std::abs(t - b) < std::abs(best)) best = b - t;
        if (std::abs(best) < 0.05) sum += best, sq += best * best, ++n;
      }
      std::printf("  tracked beats - true: mean %+.2f ms sd %.2f ms (%d of %zu)\n", 1e3 * sum / n,
                  1e3 * std::sqrt(sq / n - (sum / n) * (sum / n)), n, music.beats.times_s.size());
    }
    const kp::OffsetEstimate e = kp::estimate_offset(music, motion->motion.speeds, motion->scale);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    const double end = p.markers.duration_s();
    const double e0 = e.best.mapping.audio_time(0) - p.audio_time(0);
    const double e1 = e.best.mapping.audio_time(end) - p.audio_time(end);
    const double worst = std::max(std::abs(e0), std::abs(e1));
    const double period = 60.0 / s.bpm;
    found += e.found;
    good += e.found && worst <= 0.005;
    whole_beat += !e.found || worst > period / 2;
    errors.push_back(worst);
    confidences.push_back(e.confidence);
    std::printf(
        "%4d %5.1f %+7.3f %+7.1f | %+10.4f %+10.1f | %+8.1f ms %+6.1f ms | %.2f  %+.3f "
        "(%d/%d)  best %d/%d\n",
        seed, s.bpm, s.offset_s, s.drift_ppm, e.best.mapping.offset_s, e.best.mapping.drift_ppm,
        e0 * 1e3, e1 * 1e3, e.confidence, e.second.mapping.offset_s, e.second.stops_on_beats,
        e.stops, e.best.stops_on_beats, e.stops);
  }
  std::printf(
      "\n%d cases of %.0f s (%s): %d within 5 ms at start and end (%.1f %%), %d found, %d off by "
      "half a beat or more\n",
      cases, duration, accent ? "key poses accented" : "plain music", good,
      100.0 * good / std::max(1, cases), found, whole_beat);
  std::printf("worst-of-two error: median %.2f ms, 95th percentile %.2f ms, max %.2f ms\n",
              percentile(errors, 0.5) * 1e3, percentile(errors, 0.95) * 1e3,
              percentile(errors, 1.0) * 1e3);
  std::printf("confidence: median %.2f, min %.2f; analysis + estimate per case: median %.2f s\n",
              percentile(confidences, 0.5), percentile(confidences, 0.0), percentile(seconds, 0.5));
  return 0;
}
