#include "runner/analysis_work_state.h"

#include <algorithm>

#include <QFileInfo>

namespace kp::ui {

namespace {
bool stopped(const std::atomic<bool>* cancel) {
  return cancel && cancel->load();
}
}  // namespace

AudioSource AnalysisWorkState::audio_source(const QString& path) const {
  AudioSource source;
  if (path.isEmpty()) return source;
  source.identity = InputFiles::audioIdentity(path).toStdString();
  // A music file gone since it was analysed is still the music analysed: its results stay, so a
  // threshold change keeps working (only an audio parameter change then says the file is gone).
  const auto analysed = pipeline_.audio_stage();
  if (analysed && !QFileInfo::exists(path) &&
      InputFiles::sameFile(QString::fromStdString(analysed->music), path))
    source.identity = analysed->music;
  // Decoded only when the audio stage runs; nobody keeps the samples once it has.
  source.open = [path] { return InputFiles::audio(path); };
  return source;
}

void AnalysisWorkState::updateBody(const std::shared_ptr<const MotionClip>& clip,
                                   const std::optional<BodyMapping>& mapping) {
  if (clip == body_clip_ && mapping == body_mapping_) return;
  body_clip_ = clip;
  body_mapping_ = mapping;
  body_.reset();
  body_problem_.clear();
  if (!clip) return;
  try {
    body_ =
        std::make_shared<const BodyModel>(body_for_analysis(*clip, mapping ? &*mapping : nullptr));
  } catch (const std::exception& e) {
    body_problem_ = e.what();
  }
}

std::shared_ptr<const AnalysisSnapshot> AnalysisWorkState::run(
    const AnalysisJob& job, int generation, const std::function<void(double)>& progress,
    const std::atomic<bool>* cancel) {
  auto report = [&](double f) {
    if (progress) progress(std::clamp(f, 0.0, 1.0));
  };
  report(0.0);
  AnalysisInputs inputs;
  inputs.audio_source = audio_source(job.audio_path);
  const std::shared_ptr<const MotionClip> clip = files_.motion(job.motion_path, job.motion_options);
  if (stopped(cancel)) return nullptr;
  // A motion without a usable body is shown (raw markers) but not analysed: the music still is.
  updateBody(clip, job.body_mapping);
  inputs.motion = body_ ? clip : nullptr;
  inputs.body = body_;
  inputs.offset_s = job.offset_s;
  inputs.drift_ppm = job.drift_ppm;
  inputs.estimate_offset = job.estimate_offset && clip && body_;
  inputs.offset_search.centre_s = job.offset_s;  // around the offset in use (a long intro)
  inputs.method = job.method;
  inputs.tempo_bpm = job.tempo_bpm;
  inputs.first_beat_s = job.first_beat_s;
  inputs.downbeat_s = job.downbeat_s;
  report(0.05);

  // The pyramid is built from the power values a chunk at a time while the audio stage runs
  // (the floats of an hour's power are 174 MB; its level 0 in bytes a quarter of that).
  SpectrogramPyramid::Builder builder;
  const Generation audio_before = pipeline_.audio_stage() ? pipeline_.audio_stage()->generation : 0;
  pipeline_.set_spectrogram_consumer(
      [&builder](const Spectrogram& shape, const PowerChunk& chunk) { builder.add(shape, chunk); });
  // The pyramid belongs to the audio stage this job made (if it ran), whatever came after it: a
  // cancel or a failure in a later stage keeps it (finishing it is a pass over its bytes, not
  // cancelled), so the next job need not make the stage again. Music too short for a frame has
  // none.
  const auto keep_pyramid = [&] {
    pipeline_.set_spectrogram_consumer({});  // it refers to this call's locals
    const auto made = pipeline_.audio_stage();
    if (!made || made->generation == audio_before) return;
    pyramid_ = {
        builder.empty() ? nullptr : std::make_shared<const SpectrogramPyramid>(builder.finish()),
        made->generation};
  };
  pipeline_.set_inputs(inputs);
  pipeline_.set_parameters(job.parameters);
  try {
    pipeline_.run([&](double f) { report(0.05 + 0.9 * f); }, cancel);
  } catch (...) {
    keep_pyramid();
    throw;
  }
  keep_pyramid();
  if (const auto made = pipeline_.audio_stage();
      made && !made->music.empty() && pyramid_.from != made->generation) {
    // An audio stage with music but no pyramid of its own (not made by a job of this state):
    // the stage is forgotten so that the next job makes it again with its pyramid (else the
    // spectrogram lane would stay empty for as long as the music is unchanged).
    pipeline_.discard_audio_stage();
    return nullptr;
  }
  if (stopped(cancel)) return nullptr;

  const auto audio = pipeline_.audio_stage();
  const auto motion = pipeline_.motion_stage();
  const auto rules = pipeline_.rule_stage();
  if (!audio || !motion || !rules) return nullptr;  // only when cancelled
  const bool music = !audio->music.empty();
  if (!music) {
    onset_plot_ = {};
  } else if (onset_plot_.from != audio->generation ||
             !(onset_plot_.value->clocks == job.clocks())) {
    onset_plot_ = {
        std::make_shared<const OnsetPlotData>(onset_plot_data(audio->analysis.onset, job.clocks())),
        audio->generation};
  }
  if (speed_plot_.from != motion->generation)
    speed_plot_ = {
        motion->clip ? std::make_shared<const SpeedPlotData>(speed_plot_data(motion->motion.speeds))
                     : nullptr,
        motion->generation};

  auto snapshot = std::make_shared<AnalysisSnapshot>();
  snapshot->generation = generation;
  snapshot->result = rules->result;
  snapshot->result_generation = rules->generation;
  snapshot->motion = clip;
  snapshot->motion_info = clip ? files_.motionInfo() : nullptr;
  snapshot->body = body_;
  snapshot->body_problem = body_problem_;
  snapshot->audio_generation = audio->generation;
  snapshot->motion_generation = motion->generation;
  if (music) {
    // Shares the stage's own result: no copy of the onsets or beats.
    snapshot->audio = std::shared_ptr<const AudioAnalysis>(audio, &audio->analysis);
    snapshot->spectrogram = pyramid_.value;
    snapshot->onset_plot = onset_plot_.value;
  }
  if (motion->clip) {
    snapshot->speeds = std::shared_ptr<const SpeedCurves>(motion, &motion->motion.speeds);
    snapshot->processed = std::shared_ptr<const ProcessedMotion>(motion, &motion->motion);
    snapshot->speed_plot = speed_plot_.value;
  }

  double duration = 0.0;
  if (music) duration = std::max(duration, job.clocks().motion_time(audio->duration_s));
  if (clip) duration = std::max(duration, clip->start_time_s + clip->duration_s());
  snapshot->duration_s = duration;
  report(1.0);
  return snapshot;
}

}  // namespace kp::ui
