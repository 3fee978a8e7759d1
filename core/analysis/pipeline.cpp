#include "analysis/pipeline.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <stdexcept>

#include "analysis/key_pose_rules.h"
#include "analysis/motion_rhythm.h"
#include "analysis/offset_estimation.h"
#include "analysis/tempo_guard.h"
#include "audio/beat_tracker.h"
#include "audio/meter.h"
#include "common/version.h"
#include "motion/rule_inputs.h"

namespace kp {
namespace {

bool cancelled(const std::atomic<bool>* cancel) {
  return cancel && cancel->load();
}

// The beats of a track before `from` left out, with their confidences and local periods.
void drop_beats_before(BeatTrack& track, double from) {
  const auto first = std::lower_bound(track.times_s.begin(), track.times_s.end(), from);
  const std::ptrdiff_t n = first - track.times_s.begin();
  if (n == 0 || n == std::ptrdiff_t(track.times_s.size())) return;  // none, or all: keep them
  track.times_s.erase(track.times_s.begin(), first);
  for (std::vector<double>* v : {&track.confidence, &track.local_period_s})
    if (std::ptrdiff_t(v->size()) >= n) v->erase(v->begin(), v->begin() + n);
}

ProgressCallback sub_progress(const ProgressCallback& progress, double from, double to) {
  if (!progress) return {};
  return [progress, from, to](double f) { progress(from + (to - from) * std::clamp(f, 0.0, 1.0)); };
}

// The values of the parameters that feed `stage`, and the variant (which also picks the beat
// tracker); every parameter when `stage` is empty.
StageParameters parameters_of(const Parameters& parameters, std::optional<Stage> stage) {
  StageParameters values;
  for (const ParameterSpec& spec : parameter_specs())
    if (!stage || spec.stage == *stage) values[spec.key] = parameters.get(spec.key);
  if (!stage || *stage == Stage::Audio)
    values["variant"] = rule_variant(parameters) == RuleVariant::Paper ? 1.0 : 0.0;
  return values;
}

const AnalysisResult& no_result() {
  static const AnalysisResult empty;
  return empty;
}

}  // namespace

void AnalysisPipeline::set_inputs(const AnalysisInputs& inputs) {
  // A new buffer is new music, even at the address of one let go before: number each one.
  if (inputs.audio && inputs.audio != inputs_.audio) ++buffer_serial_;
  inputs_ = inputs;
}

void AnalysisPipeline::set_parameters(const Parameters& parameters) {
  parameters_ = parameters;
}

std::string AnalysisPipeline::music_identity() const {
  if (inputs_.audio) return "buffer #" + std::to_string(buffer_serial_);
  return inputs_.audio_source.identity;
}

StageParameters AnalysisPipeline::audio_parameters() const {
  return parameters_of(parameters_, Stage::Audio);
}

StageParameters AnalysisPipeline::motion_parameters() const {
  return parameters_of(parameters_, Stage::Motion);
}

bool AnalysisPipeline::audio_stale() const {
  return !audio_ || audio_->music != music_identity() || audio_->parameters != audio_parameters();
}

bool AnalysisPipeline::motion_stale() const {
  if (!motion_ || motion_->parameters != motion_parameters()) return true;
  if (!inputs_.motion && inputs_.motion_source)  // the same source need not be read again
    return motion_->source != inputs_.motion_source.identity;
  return motion_->clip != inputs_.motion || motion_->body != inputs_.body ||
         !motion_->source.empty();
}

bool AnalysisPipeline::offset_stale() const {
  return inputs_.estimate_offset &&
         (!offset_ || offset_->audio != audio_->generation ||
          offset_->motion != motion_->generation || !(offset_->search == inputs_.offset_search));
}

TimeMapping AnalysisPipeline::clocks_for_beats() const {
  if (inputs_.estimate_offset && inputs_.apply_estimated_offset && offset_ &&
      offset_->estimate.found)
    return offset_->estimate.best.mapping;
  return inputs_.clocks();
}

bool AnalysisPipeline::beats_stale() const {
  return !beats_ || beats_->audio != audio_->generation || beats_->motion != motion_->generation ||
         !(beats_->clocks == clocks_for_beats()) || beats_->tempo_bpm != inputs_.tempo_bpm ||
         beats_->first_beat_s != inputs_.first_beat_s || beats_->downbeat_s != inputs_.downbeat_s ||
         beats_->parameters != audio_parameters();
}

bool AnalysisPipeline::rules_stale() const {
  const Generation offset = inputs_.estimate_offset && offset_ ? offset_->generation : 0;
  return !rules_ || rules_->beats != beats_->generation || rules_->motion != motion_->generation ||
         rules_->offset != offset || rules_->method != inputs_.method ||
         rules_->parameters != parameters_of(parameters_, {});
}

const AudioAnalysis* AnalysisPipeline::audio_analysis() const {
  return audio_ && !audio_->music.empty() ? &audio_->analysis : nullptr;
}
const SpeedCurves* AnalysisPipeline::speeds() const {
  return motion_ && motion_->clip ? &motion_->motion.speeds : nullptr;
}
const ProcessedMotion* AnalysisPipeline::processed_motion() const {
  return motion_ && motion_->clip ? &motion_->motion : nullptr;
}
const AnalysisResult& AnalysisPipeline::result() const {
  return rules_ ? *rules_->result : no_result();
}

std::shared_ptr<const SampleSource> AnalysisPipeline::open_music() const {
  if (inputs_.audio) return buffer_samples(inputs_.audio);
  if (!inputs_.audio_source.open)
    throw std::invalid_argument("AnalysisPipeline: the music has no way to be read");
  std::shared_ptr<const SampleSource> audio = inputs_.audio_source.open();
  if (!audio) throw std::invalid_argument("AnalysisPipeline: the music opened to nothing");
  return audio;
}

BeatTrackerParams AnalysisPipeline::beat_tracker_params() const {
  BeatTrackerParams bp;
  bp.mode = rule_variant(parameters_) == RuleVariant::Paper ? BeatTrackerParams::Mode::Paper
                                                            : BeatTrackerParams::Mode::Default;
  bp.min_bpm = parameters_.get("beats.min_bpm");
  bp.max_bpm = std::max(parameters_.get("beats.max_bpm"), bp.min_bpm + 1.0);
  return bp;
}

std::optional<double> AnalysisPipeline::marked_beat() const {
  return inputs_.first_beat_s ? inputs_.first_beat_s : inputs_.downbeat_s;
}

std::optional<GuidedBeats> AnalysisPipeline::music_beats_from_tempo(
    const AudioAnalysis& music, const TimeMapping& clocks) const {
  BeatTrackerParams bp = beat_tracker_params();
  // The tempo and the beat are the motion clock's; the tracker works on the music's.
  GuidedBeats out;
  out.prior_bpm = *inputs_.tempo_bpm / clocks.rate();
  if (const std::optional<double> marked = marked_beat())
    out.prior_beat_s = clocks.audio_time(*marked);
  if (bp.mode != BeatTrackerParams::Mode::Default ||
      !(out.prior_bpm >= bp.min_bpm && out.prior_bpm <= bp.max_bpm))
    return out;
  // The same prior on the same music and beat parameters as last time: the same beats. (The
  // marked beat's music time, moved with the clocks, may differ in its last bits.)
  const GuidedBeats* last = beats_ && beats_->guided ? &*beats_->guided : nullptr;
  if (last && beats_->audio == audio_->generation && beats_->parameters == audio_parameters() &&
      std::abs(last->prior_bpm - out.prior_bpm) <= 1e-9 * out.prior_bpm &&
      std::abs(last->prior_beat_s - out.prior_beat_s) <= 1e-9)
    return *last;
  bp.prior_bpm = out.prior_bpm;
  bp.prior_beat_s = out.prior_beat_s;
  BeatTrack beats;
  try {
    beats = track_beats_again(*open_music(), music, bp);
  } catch (const std::exception&) {
    // The music cannot be read again (the file gone since its stage ran): the master's grid,
    // as a threshold or offset change keeps working without the file (and nothing is kept, so
    // that the music is read once it is back).
    return std::nullopt;
  }
  if (beats.times_s.size() < 2) return out;
  // The master's tempo stands where the music does not bear it out: the beats' own tempo where
  // the master marked a beat (the tempo of their taps), or over the whole piece, more than 5 %
  // (the prior's width) from it is a count that is none of the music's levels.
  double found_bpm = beats.bpm;
  if (bp.prior_beat_s >= 0.0) {
    const std::size_t k = nearest_index(beats.times_s, bp.prior_beat_s);
    if (k < beats.local_period_s.size() && beats.local_period_s[k] > 0.0)
      found_bpm = 60.0 / beats.local_period_s[k];
  }
  if (std::abs(found_bpm - out.prior_bpm) <= 0.05 * out.prior_bpm) out.beats = std::move(beats);
  return out;
}

std::shared_ptr<AudioStageResult> AnalysisPipeline::run_audio(
    const ProgressCallback& progress, const std::atomic<bool>* cancel) const {
  auto out = std::make_shared<AudioStageResult>();
  out->music = music_identity();
  out->parameters = audio_parameters();
  if (out->music.empty()) return out;
  // The music is read a block at a time while this stage runs (unless the caller holds its
  // samples itself); the file is closed when it ends.
  const std::shared_ptr<const SampleSource> audio = open_music();
  BeatTrackerParams bp = beat_tracker_params();
  // The power goes to the consumer a chunk at a time, as the STFT makes them, and is never
  // stored; nobody to draw it: one bin of it (its shape), and that not kept either.
  bp.power_sink = spectrogram_consumer_;
  if (!spectrogram_consumer_) {
    bp.spectrogram_max_hz = 1e-9;
    bp.power_sink = [](const Spectrogram&, const PowerChunk&) {};
  }
  out->analysis = analyze_audio(*audio, bp, progress, cancel);
  if (cancelled(cancel)) return nullptr;  // the consumer may have stopped halfway too
  out->duration_s = audio->duration_s();
  return out;
}

std::shared_ptr<MotionStageResult> AnalysisPipeline::run_motion() const {
  auto out = std::make_shared<MotionStageResult>();
  out->clip = inputs_.motion;
  out->body = inputs_.body;
  if (!inputs_.motion && inputs_.motion_source) {
    if (!inputs_.motion_source.load)
      throw std::invalid_argument("AnalysisPipeline: the motion has no way to be read");
    LoadedMotion loaded = inputs_.motion_source.load();
    if (!loaded.clip) throw std::invalid_argument("AnalysisPipeline: the motion loaded to nothing");
    out->clip = std::move(loaded.clip);
    out->body = std::move(loaded.body);
    out->source = inputs_.motion_source.identity;
  }
  out->parameters = motion_parameters();
  if (out->clip) {
    const BodyModel body = out->body ? *out->body : BodyModel::detect(*out->clip);
    MotionProcessingParams mp;
    mp.lowpass_hz = parameters_.get("motion.lowpass_hz");
    mp.max_gap_fill_s = parameters_.get("motion.max_gap_fill_s");
    out->motion = process_motion(*out->clip, body, mp);
    out->scale = speed_scale(out->motion.speeds, parameters_.get("motion.reference_percentile"));
  }
  return out;
}

std::shared_ptr<OffsetStageResult> AnalysisPipeline::run_offset() const {
  auto out = std::make_shared<OffsetStageResult>();
  out->audio = audio_->generation;
  out->motion = motion_->generation;
  out->search = inputs_.offset_search;
  const AudioAnalysis* music = audio_analysis();
  if (music && speeds())
    out->estimate = estimate_offset(*music, *speeds(), motion_->scale, inputs_.offset_search);
  return out;
}

std::shared_ptr<BeatStageResult> AnalysisPipeline::run_beats() const {
  auto out = std::make_shared<BeatStageResult>();
  out->audio = audio_->generation;
  out->motion = motion_->generation;
  const TimeMapping clocks = clocks_for_beats();
  out->clocks = clocks;
  out->tempo_bpm = inputs_.tempo_bpm;
  out->first_beat_s = inputs_.first_beat_s;
  out->downbeat_s = inputs_.downbeat_s;
  out->parameters = audio_parameters();
  const SpeedCurves* s = speeds();
  const AudioAnalysis* music = audio_analysis();
  // The music's beats on the motion clock.
  const auto to_motion_clock = [&](BeatTrack beats) {
    for (double& t : beats.times_s) t = clocks.motion_time(t);  // audio -> motion clock
    for (double& t : beats.downbeats_s) t = clocks.motion_time(t);
    // Periods are durations: a motion second is rate() audio seconds.
    beats.period_s /= clocks.rate();
    for (double& p : beats.local_period_s) p /= clocks.rate();
    if (beats.period_s > 0) beats.bpm = 60.0 / beats.period_s;
    return beats;
  };
  // With music, a typed or tapped tempo guides its tracker (the beats follow the music's own
  // tempo changes at that level, through the marked beat); without music, or out of the
  // tracker's range, it makes a grid of its own.
  if (inputs_.tempo_bpm && music) out->guided = music_beats_from_tempo(*music, clocks);
  if (out->guided && out->guided->beats) {
    out->beats = to_motion_clock(*out->guided->beats);
    out->source = "tempo";
  } else if (inputs_.tempo_bpm) {
    double start = 0.0, end = 0.0;
    if (s && s->frame_count > 0)
      start = s->time(0), end = s->time(s->frame_count - 1);
    else if (music)
      end = clocks.motion_time(audio_->duration_s);
    std::optional<StillnessCurve> still;
    if (s) still = stillness_curve(*s, motion_->scale);
    out->beats =
        beats_from_tempo(*inputs_.tempo_bpm, marked_beat(), start, end, still ? &*still : nullptr);
    // With music the tracker has found (at least 8 beats), no grid beats in a silent or droning
    // intro: none more than a tenth of a typed beat before the music's first beat. (The grid's
    // phase and its end are the master's as before.)
    if (music && music->beats.times_s.size() >= 8) {
      const double from =
          clocks.motion_time(music->beats.times_s.front()) - 6.0 / *inputs_.tempo_bpm;
      drop_beats_before(out->beats, from);
    }
    out->source = "tempo";
  } else if (music) {
    out->beats = to_motion_clock(music->beats);
    out->source = "music";
  } else if (s) {
    const double min_bpm = parameters_.get("beats.min_bpm"),
                 max_bpm = parameters_.get("beats.max_bpm");
    out->beats = beats_from_motion(*s, motion_->scale, min_bpm, max_bpm,
                                   body_pulses(motion_->motion, min_bpm, max_bpm));
    out->source = "motion";
  }
  return out;
}

std::shared_ptr<RuleStageResult> AnalysisPipeline::run_rules() const {
  auto out = std::make_shared<RuleStageResult>();
  out->beats = beats_->generation;
  out->motion = motion_->generation;
  out->method = inputs_.method;
  out->parameters = parameters_of(parameters_, {});
  out->offset = inputs_.estimate_offset && offset_ ? offset_->generation : 0;
  auto result = std::make_shared<AnalysisResult>();
  result->method = inputs_.method;
  result->offset_s = beats_->clocks.offset_s;
  result->drift_ppm = beats_->clocks.drift_ppm;
  if (out->offset) result->offset_estimate = offset_->estimate;
  result->tempo_bpm = beats_->tempo_bpm;
  result->first_beat_s = beats_->first_beat_s;
  result->downbeat_s = beats_->downbeat_s;
  result->beat_source = beats_->source;
  result->beats = beats_->beats;
  const SpeedCurves* s = speeds();
  if (s && rule_variant(parameters_) == RuleVariant::Default &&
      parameters_.get("rule.tempo_guard") > 0.5 && beats_->source != "tempo")
    result->beats =
        guard_half_tempo(*s, motion_->scale, beats_->beats, parameters_, &result->tempo_doubled);
  // The bars the master marked, on the beats as shown (after the guard); the beat stage's key
  // holds the mark, so a new one makes new beats and these rules run again.
  if (beats_->downbeat_s && !result->beats.times_s.empty()) {
    BeatTrack& b = result->beats;
    if (b.meter <= 0) b.meter = 4;
    b.downbeats_s = downbeats_through(b.times_s, b.meter, *beats_->downbeat_s);
  }
  result->parameters = parameters_.to_json();
  result->program_version = kProgramVersion;
  // A partial body (given by the caller; the name tables' own is always whole) lacks curves.
  if (motion_->clip && motion_->body)
    result->missing_rule_inputs = missing_rule_inputs(*motion_->body);
  if (s) {
    const BeatTrack* beats = result->beats.times_s.empty() ? nullptr : &result->beats;
    kp::run_rules(*s, motion_->scale, beats, inputs_.method, parameters_, *result);
    // The classes of the primitives just found (analysis/primitive_classes.h).
    if (motion_->clip)
      result->structure =
          classify_primitives(motion_->motion, result->segments, beats, parameters_);
  }
  out->result = std::move(result);
  return out;
}

const AnalysisResult& AnalysisPipeline::run(const ProgressCallback& progress,
                                            const std::atomic<bool>* cancel) {
  // Audio and motion are independent: the motion is read (from a MotionSource) and processed on a
  // second thread while the audio is analysed on this one (which keeps the progress callback on
  // the caller's thread).
  const bool audio = audio_stale(), motion = motion_stale();
  std::shared_ptr<MotionStageResult> new_motion;
  std::future<std::shared_ptr<MotionStageResult>> motion_job;
  if (audio && motion && !music_identity().empty() && (inputs_.motion || inputs_.motion_source))
    motion_job = std::async(std::launch::async, [this] { return run_motion(); });
  if (audio) {
    std::shared_ptr<AudioStageResult> new_audio;
    try {
      new_audio = run_audio(sub_progress(progress, 0.0, 0.6), cancel);
    } catch (...) {
      if (motion_job.valid()) motion_job.wait();  // it reads this pipeline's inputs
      throw;
    }
    if (motion_job.valid()) new_motion = motion_job.get();  // rethrows what the motion stage threw
    if (!new_audio) return result();
    new_audio->generation = ++last_generation_;
    audio_ = std::move(new_audio);
    ++runs_.audio;
  }
  if (cancelled(cancel)) return result();
  if (motion) {
    if (!new_motion) new_motion = run_motion();
    new_motion->generation = ++last_generation_;
    motion_ = std::move(new_motion);
    ++runs_.motion;
  }
  if (progress) progress(0.9);
  if (cancelled(cancel)) return result();
  if (offset_stale()) {
    auto made = run_offset();
    made->generation = ++last_generation_;
    offset_ = std::move(made);
    ++offset_runs_;
  }
  if (beats_stale()) {
    auto made = run_beats();
    made->generation = ++last_generation_;
    beats_ = std::move(made);
    ++runs_.beats;
  }
  if (rules_stale()) {
    auto made = run_rules();
    made->generation = ++last_generation_;
    rules_ = std::move(made);
    ++runs_.rules;
  }
  if (progress) progress(1.0);
  return result();
}

AnalysisResult analyze(const AnalysisInputs& inputs, const Parameters& parameters,
                       const ProgressCallback& progress, const std::atomic<bool>* cancel) {
  AnalysisPipeline pipeline;
  pipeline.set_inputs(inputs);
  pipeline.set_parameters(parameters);
  return pipeline.run(progress, cancel);
}

}  // namespace kp
