#include "analysis/pipeline.h"

#include <algorithm>
#include <future>
#include <stdexcept>

#include "analysis/keypose_rules.h"
#include "analysis/motion_rhythm.h"
#include "analysis/tempo_guard.h"
#include "common/version.h"

namespace kp {
namespace {

bool cancelled(const std::atomic<bool>* cancel) {
  return cancel && cancel->load();
}

// The earliest stage a parameter change invalidates (the variant also picks the beat tracker).
int earliest_changed_stage(const Parameters& a, const Parameters& b) {
  if (a.variant() != b.variant()) return int(Stage::Audio);
  int stage = int(Stage::Rules) + 1;
  for (const auto& spec : parameter_specs())
    if (a.get(spec.key) != b.get(spec.key)) stage = std::min(stage, int(spec.stage));
  return stage;
}

ProgressCallback sub_progress(const ProgressCallback& progress, double from, double to) {
  if (!progress) return {};
  return [progress, from, to](double f) { progress(from + (to - from) * std::clamp(f, 0.0, 1.0)); };
}

}  // namespace

void AnalysisPipeline::set_inputs(const AnalysisInputs& given) {
  AnalysisInputs inputs = given;
  if (given.same_audio_as_before) {
    if (!audio_given_ || given.audio)
      throw std::invalid_argument(
          "AnalysisPipeline: same_audio_as_before needs music before and no new audio");
    inputs.audio = inputs_.audio;  // still held, or null once released
  } else {
    // A released buffer given again is new to the pipeline: it cannot tell the two apart.
    if (inputs.audio != inputs_.audio || (audio_given_ && !inputs_.audio)) audio_stale_ = true;
    audio_given_ = bool(inputs.audio);
    audio_duration_s_ = inputs.audio ? inputs.audio->duration_s() : 0.0;
  }
  inputs.same_audio_as_before = false;
  if (inputs.motion != inputs_.motion || inputs.body != inputs_.body) motion_stale_ = true;
  if (inputs.offset_s != inputs_.offset_s || inputs.tempo_bpm != inputs_.tempo_bpm ||
      inputs.first_beat_s != inputs_.first_beat_s)
    beats_stale_ = true;
  if (inputs.method != inputs_.method) rules_stale_ = true;
  inputs_ = inputs;
}

void AnalysisPipeline::set_parameters(const Parameters& parameters) {
  const int stage = earliest_changed_stage(parameters_, parameters);
  if (stage <= int(Stage::Audio)) audio_stale_ = true;
  if (stage <= int(Stage::Motion)) motion_stale_ = true;
  if (stage <= int(Stage::Rules)) rules_stale_ = true;
  parameters_ = parameters;
}

const AudioAnalysis* AnalysisPipeline::audio_analysis() const {
  return audio_ ? &*audio_ : nullptr;
}
const SpeedCurves* AnalysisPipeline::speeds() const {
  return motion_ ? &motion_->speeds : nullptr;
}
const ProcessedMotion* AnalysisPipeline::processed_motion() const {
  return motion_ ? &*motion_ : nullptr;
}

void AnalysisPipeline::release_audio() {
  if (!audio_stale_) inputs_.audio.reset();
}

void AnalysisPipeline::release_spectrogram_power() {
  if (audio_) std::vector<float>().swap(audio_->spectrogram.power);  // gives the memory back
}

// run_audio and run_motion may run at the same time: each writes only its own members.
bool AnalysisPipeline::run_audio(const ProgressCallback& progress,
                                 const std::atomic<bool>* cancel) {
  if (audio_given_ && !inputs_.audio)
    throw std::logic_error(
        "AnalysisPipeline: the audio stage must run again, but its samples "
        "were released: give the audio again");
  audio_.reset();
  if (inputs_.audio) {
    BeatTrackerParams bp;
    bp.mode = rule_variant(parameters_) == RuleVariant::Paper ? BeatTrackerParams::Mode::Paper
                                                              : BeatTrackerParams::Mode::Default;
    bp.min_bpm = parameters_.get("beats.min_bpm");
    bp.max_bpm = std::max(parameters_.get("beats.max_bpm"), bp.min_bpm + 1.0);
    audio_ = analyze_audio(*inputs_.audio, bp, progress, cancel);
    if (cancelled(cancel)) {
      audio_.reset();
      return false;
    }
  }
  ++runs_.audio;
  audio_stale_ = false;
  return true;
}

void AnalysisPipeline::run_motion() {
  motion_.reset();
  scale_ = {};
  if (inputs_.motion) {
    const BodyModel body = inputs_.body ? *inputs_.body : BodyModel::detect(*inputs_.motion);
    MotionProcessingParams mp;
    mp.lowpass_hz = parameters_.get("motion.lowpass_hz");
    mp.max_gap_fill_s = parameters_.get("motion.max_gap_fill_s");
    motion_ = process_motion(*inputs_.motion, body, mp);
    scale_ = speed_scale(motion_->speeds, parameters_.get("motion.reference_percentile"));
  }
  ++runs_.motion;
  motion_stale_ = false;
}

void AnalysisPipeline::run_beats() {
  beats_ = {};
  beat_source_.clear();
  const SpeedCurves* s = speeds();
  if (inputs_.tempo_bpm) {
    double start = 0.0, end = 0.0;
    if (s && s->frame_count > 0)
      start = s->time(0), end = s->time(s->frame_count - 1);
    else if (audio_given_)
      end = audio_duration_s_ - inputs_.offset_s;
    std::optional<StillnessCurve> still;
    if (s) still = stillness_curve(*s, scale_);
    beats_ = beats_from_tempo(*inputs_.tempo_bpm, inputs_.first_beat_s, start, end,
                              still ? &*still : nullptr);
    beat_source_ = "tempo";
  } else if (audio_) {
    beats_ = audio_->beats;
    for (double& t : beats_.times_s) t -= inputs_.offset_s;  // audio clock -> motion clock
    beat_source_ = "music";
  } else if (s) {
    beats_ = beats_from_motion(*s, scale_, parameters_.get("beats.min_bpm"),
                               parameters_.get("beats.max_bpm"));
    beat_source_ = "motion";
  }
  ++runs_.beats;
  beats_stale_ = false;
  rules_stale_ = true;
}

const AnalysisResult& AnalysisPipeline::run(const ProgressCallback& progress,
                                            const std::atomic<bool>* cancel) {
  // Audio and motion are independent: the motion is processed on a second thread while the audio
  // is analysed on this one (which keeps the progress callback on the caller's thread).
  if (audio_stale_ || motion_stale_) beats_stale_ = true;
  std::future<void> motion;
  if (motion_stale_ && audio_stale_ && inputs_.audio && inputs_.motion)
    motion = std::async(std::launch::async, [this] { run_motion(); });
  if (audio_stale_) {
    const bool done = run_audio(sub_progress(progress, 0.0, 0.6), cancel);
    if (motion.valid()) motion.get();  // rethrows what the motion stage threw
    if (!done) return result_;
  } else if (motion.valid()) {
    motion.get();
  }
  if (cancelled(cancel)) return result_;
  if (motion_stale_) run_motion();
  if (progress) progress(0.9);
  if (cancelled(cancel)) return result_;
  if (beats_stale_) run_beats();
  if (rules_stale_) {
    result_.method = inputs_.method;
    result_.offset_s = inputs_.offset_s;
    result_.beat_source = beat_source_;
    result_.beats = beats_;
    result_.tempo_doubled = false;
    const SpeedCurves* s = speeds();
    if (s && rule_variant(parameters_) == RuleVariant::Default &&
        parameters_.get("rule.tempo_guard") > 0.5 && beat_source_ != "tempo")
      result_.beats = guard_half_tempo(*s, scale_, beats_, parameters_, &result_.tempo_doubled);
    result_.parameters = parameters_.to_json();
    result_.program_version = kProgramVersion;
    if (s) {
      run_rules(*s, scale_, result_.beats.times_s.empty() ? nullptr : &result_.beats,
                inputs_.method, parameters_, result_);
    } else {
      for (auto& c : result_.candidates) c.clear();
      for (auto& k : result_.keyposes_by_method) k.clear();
      result_.keyposes.clear();
      result_.segments.clear();
      result_.thresholds = {};
    }
    ++runs_.rules;
    rules_stale_ = false;
  }
  if (progress) progress(1.0);
  return result_;
}

AnalysisResult analyze(const AnalysisInputs& inputs, const Parameters& parameters,
                       const ProgressCallback& progress, const std::atomic<bool>* cancel) {
  AnalysisPipeline pipeline;
  pipeline.set_inputs(inputs);
  pipeline.set_parameters(parameters);
  return pipeline.run(progress, cancel);
}

}  // namespace kp
