// Structure and comparison benchmark (bench/README.md, "Structure and comparison"), a plain main:
//  1. classes: phrase performances (kp::synth::phrase_set) analysed in memory; the detected
//     primitive classes scored against the truth's (adjusted Rand index over the true
//     primitives, mirrored repeats found);
//  2. comparison: pairs of one choreography danced by two bodies (kp::synth::comparison_set);
//     A's true key poses matched across, and the measured lag against the known timing error;
//  3. speed: the classes of a 10-minute performance, and the comparison of two.
// Usage: bench_structure [--classes COUNT] [--drifting] [--compare COUNT] [--speed]
//                        [--first-seed N] [--set KEY=VALUE]... [--only GROUP,...] [--verbose]
//        (--only hands,feet,waist,com: the classes from those features alone)
//        (default: --classes 10 --compare 10 --speed on the held-out seeds)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <time.h>

#include "analysis/performance_comparison.h"
#include "analysis/pipeline.h"
#include "eval/structure_metrics.h"
#include "motion/body_model.h"
#include "synth/structure_set.h"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU seconds of this thread (the machine is shared: wall time depends on the others' load).
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// One synthetic performance analysed in memory, with what the comparison needs of it.
struct Analysed {
  kp::synth::Performance truth;
  std::shared_ptr<kp::AnalysisPipeline> pipeline = std::make_shared<kp::AnalysisPipeline>();
  std::shared_ptr<kp::BodyModel> body;
  const kp::AnalysisResult& result() const { return pipeline->result(); }
};

Analysed analyse(const kp::synth::SynthSettings& settings, const kp::Parameters& parameters) {
  Analysed a;
  a.truth = kp::synth::synthesize_performance(settings);
  kp::AnalysisInputs in;
  in.audio = std::make_shared<kp::AudioBuffer>(a.truth.music);
  auto clip = std::make_shared<kp::MotionClip>(a.truth.markers);
  a.body = std::make_shared<kp::BodyModel>(kp::BodyModel::detect(*clip));
  in.motion = clip;
  in.body = a.body;
  in.offset_s = settings.offset_s;
  a.pipeline->set_inputs(in);
  a.pipeline->set_parameters(parameters);
  a.pipeline->run();
  return a;
}

double mean_period(const kp::synth::Performance& p) {
  return p.beats_s.size() > 1
             ? (p.beats_s.back() - p.beats_s.front()) / double(p.beats_s.size() - 1)
             : 0.6;
}

kp::PerformanceView view_of(const Analysed& a) {
  kp::PerformanceView v;
  v.motion = a.pipeline->processed_motion();
  v.body = a.body.get();
  v.beats = &a.result().beats;
  for (const auto& k : a.result().keyposes) v.key_poses_s.push_back(k.time_s);
  return v;
}

// The classes again from some of the features only (the others made unknown), to see which
// separate movements: "hands", "feet", "waist", "com" (channels in primitive_classes.h).
kp::DanceStructure classes_from(const Analysed& a, const std::vector<std::string>& keep,
                                const kp::Parameters& parameters) {
  const kp::AnalysisResult& r = a.result();
  const std::vector<std::pair<std::string, std::pair<int, int>>> groups = {
      {"hands", {0, 6}}, {"feet", {6, 12}}, {"waist", {12, 15}}, {"com", {15, 16}}};
  std::vector<kp::PrimitiveFeatures> features;
  for (const kp::Segment& s : r.segments) {
    kp::PrimitiveFeatures f =
        kp::primitive_features(*a.pipeline->processed_motion(), s.start_s, s.end_s, &r.beats);
    for (const auto& [name, range] : groups) {
      if (std::find(keep.begin(), keep.end(), name) != keep.end()) continue;
      for (int k = 0; k < kp::kStructureSamples; ++k)
        for (int c = range.first; c < range.second; ++c)
          f.values[std::size_t(k * kp::kStructureChannels + c)] = NAN;
    }
    features.push_back(std::move(f));
  }
  return kp::classify_features(features, r.segments, parameters);
}

void run_classes(int count, uint64_t first, kp::synth::PhraseSetKind kind,
                 const kp::Parameters& parameters, bool verbose,
                 const std::vector<std::string>& only) {
  const auto set = kp::synth::phrase_set(count, first, kind);
  std::printf("classes, %s set, seeds %llu-%llu\n",
              kind == kp::synth::PhraseSetKind::Steady ? "steady" : "drifting",
              (unsigned long long)first, (unsigned long long)(first + uint64_t(count) - 1));
  std::printf(
      "| seed | BPM | fps | true primitives | classes (true/found) | matched | ARI | "
      "mirrored found |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  double ari_sum = 0.0;
  int mirrored_true = 0, mirrored_found = 0, primitives = 0, matched = 0;
  for (const auto& s : set) {
    const Analysed a = analyse(s, parameters);
    std::vector<kp::LabelledPrimitive> truth, found;
    int true_classes = 0;
    for (const auto& q : a.truth.primitives) {
      const int label = int(q.label.size() == 1 ? q.label[0] - 'A' : 26 + q.label[1] - 'A');
      true_classes = std::max(true_classes, label + 1);
      truth.push_back({a.truth.motion_time(q.start_s), label, q.mirrored});
    }
    const kp::DanceStructure st =
        only.empty() ? a.result().structure : classes_from(a, only, parameters);
    for (const auto& o : st.occurrences) found.push_back({o.start_s, o.class_index, o.mirrored});
    const kp::StructureScore score = kp::score_structure(truth, found, 0.25 * mean_period(a.truth));
    std::printf("| %llu | %.0f%s | %.0f | %d | %d/%zu | %d | %.3f | %d/%d |\n",
                (unsigned long long)s.seed, s.bpm, s.accelerate_to_bpm ? "+15%" : "", s.fps,
                score.true_primitives, true_classes, st.classes.size(), score.matched, score.ari,
                score.mirrored_found, score.mirrored_true);
    if (verbose) {
      std::printf("    truth: %s\n    found: %s\n",
                  kp::synth::structure_string(a.truth.primitives).c_str(), st.text.c_str());
      for (const auto& o : st.occurrences)
        std::printf("      %.2f-%.2f %s%s d=%.3f\n", o.start_s, o.end_s,
                    st.classes[std::size_t(o.class_index)].label.c_str(), o.mirrored ? "'" : "",
                    o.distance_m);
    }
    ari_sum += score.ari;
    mirrored_true += score.mirrored_true;
    mirrored_found += score.mirrored_found;
    primitives += score.true_primitives;
    matched += score.matched;
  }
  std::printf(
      "mean ARI %.3f over %zu performances; %d/%d true primitives matched; mirrored "
      "repeats found %d/%d (%.1f %%)\n\n",
      ari_sum / double(std::max<std::size_t>(1, set.size())), set.size(), matched, primitives,
      mirrored_found, mirrored_true,
      mirrored_true ? 100.0 * mirrored_found / mirrored_true : 100.0);
}

void run_compare(int count, uint64_t first, const kp::Parameters& parameters, bool verbose) {
  const auto set = kp::synth::comparison_set(count, first);
  std::printf("comparison, seeds %llu-%llu\n", (unsigned long long)first,
              (unsigned long long)(first + uint64_t(count) - 1));
  std::printf(
      "| seed | BPM | fps | true key poses | matched across | within one frame | "
      "median lag error (ms) | max (ms) |\n| --- | --- | --- | --- | --- | --- | --- | "
      "--- |\n");
  int all = 0, all_matched = 0, all_timed = 0;
  for (const auto& [sa, sb] : set) {
    const Analysed a = analyse(sa, parameters), b = analyse(sb, parameters);
    const kp::PerformanceComparison c = kp::compare_performances(view_of(a), view_of(b));
    const double tolerance = 0.25 * mean_period(a.truth), frame = 1.0 / sa.fps;
    int truths = 0, matched = 0, timed = 0;
    std::vector<double> errors;
    for (std::size_t k = 0; k < a.truth.dance.key_poses.size(); ++k) {
      const double t = a.truth.motion_time(a.truth.dance.key_poses[k].time_s);
      ++truths;
      const kp::KeyPoseMatch* m = nullptr;
      for (const kp::KeyPoseMatch& x : c.key_poses)
        if (std::abs(x.a_time_s - t) <= tolerance) m = &x;
      const bool hit = m && m->b_time_s && std::abs(*m->b_time_s - t) <= tolerance;
      if (!hit) {
        if (verbose) std::printf("    missed key pose at %.3f s\n", t);
        continue;
      }
      ++matched;
      if (!m->lag_s) continue;
      const double error = std::abs(*m->lag_s - b.truth.timing_errors_s[k]);
      errors.push_back(error);
      if (error <= frame) ++timed;
      if (verbose && error > frame)
        std::printf("    key pose at %.3f s: lag %.1f ms, truth %.1f ms\n", t, *m->lag_s * 1e3,
                    b.truth.timing_errors_s[k] * 1e3);
    }
    std::sort(errors.begin(), errors.end());
    std::printf("| %llu | %.0f | %.0f | %d | %d | %d | %.2f | %.2f |\n",
                (unsigned long long)sa.seed, sa.bpm, sa.fps, truths, matched, timed,
                errors.empty() ? 0.0 : errors[errors.size() / 2] * 1e3,
                errors.empty() ? 0.0 : errors.back() * 1e3);
    all += truths;
    all_matched += matched;
    all_timed += timed;
  }
  std::printf(
      "matched across %d/%d (%.1f %%); timing within one frame of the truth %d/%d "
      "(%.1f %% of the matched)\n\n",
      all_matched, all, 100.0 * all_matched / std::max(1, all), all_timed, all_matched,
      100.0 * all_timed / std::max(1, all_matched));
}

void run_speed(const kp::Parameters& parameters) {
  auto pair = kp::synth::comparison_set(1, 11, 600.0).front();
  pair.first.bpm = pair.second.bpm = 100.0;
  pair.first.fps = pair.second.fps = 120.0;
  const Analysed a = analyse(pair.first, parameters), b = analyse(pair.second, parameters);
  const kp::AnalysisResult& r = a.result();
  double best = 1e9, best_cpu = 1e9;
  kp::DanceStructure st;
  for (int i = 0; i < 5; ++i) {
    const auto t0 = Clock::now();
    const double c0 = thread_cpu_s();
    st = kp::classify_primitives(*a.pipeline->processed_motion(), r.segments, &r.beats, parameters);
    best_cpu = std::min(best_cpu, thread_cpu_s() - c0);
    best = std::min(best, seconds_since(t0));
  }
  std::printf(
      "classes of a 10-minute performance (%zu primitives, %zu classes): %.3f s wall, "
      "%.3f s CPU (best of 5)\n",
      st.occurrences.size(), st.classes.size(), best, best_cpu);
  best = best_cpu = 1e9;
  std::size_t hits = 0, keys = 0;
  for (int i = 0; i < 5; ++i) {
    const auto t0 = Clock::now();
    const double c0 = thread_cpu_s();
    const kp::PerformanceComparison c = kp::compare_performances(view_of(a), view_of(b));
    best_cpu = std::min(best_cpu, thread_cpu_s() - c0);
    best = std::min(best, seconds_since(t0));
    hits = std::size_t(c.hits);
    keys = c.key_poses.size();
  }
  std::printf(
      "comparison of two 10-minute performances (%zu key poses, %zu hit): %.3f s wall, "
      "%.3f s CPU (best of 5)\n",
      keys, hits, best, best_cpu);
}

}  // namespace

int main(int argc, char** argv) {
  int classes = 0, compare = 0;
  bool speed = false, drifting = false, verbose = false, any = false;
  std::optional<uint64_t> first;
  std::vector<std::string> only;
  kp::Parameters parameters;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--classes") {
      classes = std::atoi(next().c_str()), any = true;
    } else if (a == "--compare") {
      compare = std::atoi(next().c_str()), any = true;
    } else if (a == "--speed") {
      speed = any = true;
    } else if (a == "--drifting") {
      drifting = true;
    } else if (a == "--only") {  // e.g. --only hands,com
      std::string list = next();
      for (std::size_t p = 0; p <= list.size();) {
        const std::size_t q = std::min(list.find(',', p), list.size());
        only.push_back(list.substr(p, q - p));
        p = q + 1;
      }
    } else if (a == "--verbose") {
      verbose = true;
    } else if (a == "--first-seed") {
      first = std::strtoull(next().c_str(), nullptr, 10);
    } else if (a == "--set") {
      const std::string kv = next();
      const auto eq = kv.find('=');
      parameters.set(kv.substr(0, eq), std::atof(kv.substr(eq + 1).c_str()));
    } else {
      std::fprintf(stderr, "bench_structure: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (!any) classes = compare = 10, speed = true;
  const auto kind =
      drifting ? kp::synth::PhraseSetKind::Drifting : kp::synth::PhraseSetKind::Steady;
  if (classes > 0) {
    const uint64_t seed = first.value_or(drifting ? kp::synth::kStructureDriftingFirstSeed
                                                  : kp::synth::kStructureSteadyFirstSeed);
    run_classes(classes, seed, kind, parameters, verbose, only);
    if (!any && !first)
      run_classes(classes, kp::synth::kStructureDriftingFirstSeed,
                  kp::synth::PhraseSetKind::Drifting, parameters, verbose, only);
  }
  if (compare > 0)
    run_compare(compare, first.value_or(kp::synth::kComparisonFirstSeed), parameters, verbose);
  if (speed) run_speed(parameters);
  return 0;
}
