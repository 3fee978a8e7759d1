#include "runner/analysis_work_state.h"

#include <algorithm>

#include <QFileInfo>

namespace kp::ui {

namespace {
bool stopped(const std::atomic<bool>* cancel) {
  return cancel && cancel->load();
}

// The audio analysis without its power values (see AnalysisSnapshot::audio).
std::shared_ptr<const AudioAnalysis> shape_only(const AudioAnalysis& full) {
  auto copy = std::make_shared<AudioAnalysis>();
  copy->onset = full.onset;
  copy->beats = full.beats;
  copy->spectrogram.frames = full.spectrogram.frames;
  copy->spectrogram.bins = full.spectrogram.bins;
  copy->spectrogram.frame_rate = full.spectrogram.frame_rate;
  copy->spectrogram.first_frame_time_s = full.spectrogram.first_frame_time_s;
  copy->spectrogram.bin_hz = full.spectrogram.bin_hz;
  return copy;
}
}  // namespace

AnalysisWorkState::StageKey AnalysisWorkState::key_for(const void* input, const QString& file,
                                                       const Parameters& parameters, Stage stage) {
  StageKey key;
  key.input = input;
  key.file = file;
  for (const ParameterSpec& spec : parameter_specs())
    if (spec.stage == stage) key.values[spec.key] = parameters.get(spec.key);
  key.values["variant"] = parameters.variant() == "paper" ? 1.0 : 0.0;
  return key;
}

std::shared_ptr<const AnalysisSnapshot> AnalysisWorkState::run(
    const AnalysisJob& job, int generation, const std::function<void(double)>& progress,
    const std::atomic<bool>* cancel) {
  auto report = [&](double f) {
    if (progress) progress(std::clamp(f, 0.0, 1.0));
  };
  report(0.0);
  AnalysisInputs inputs;
  QString audio_file = InputFiles::audioIdentity(job.audio_path);
  // A music file gone since it was analysed is still the music analysed: its results stay, so a
  // threshold change keeps working (only an audio parameter change then says the file is gone).
  if (!job.audio_path.isEmpty() && !QFileInfo::exists(job.audio_path) &&
      InputFiles::sameFile(audio_key_.file, job.audio_path))
    audio_file = audio_key_.file;
  const StageKey audio_key = key_for(nullptr, audio_file, job.parameters, Stage::Audio);
  const bool audio_changed = !(audio_key == audio_key_) || (!audio_file.isEmpty() && !audio_);
  if (audio_changed) {  // drop the old display data before the new one is computed
    audio_.reset();
    pyramid_.reset();
    onset_plot_.reset();
    audio_key_ = {};
    // The music is decoded only when its stage must run (the pipeline lets go of the samples
    // once analysed); otherwise the pipeline keeps what it made from it.
    inputs.audio = files_.audio(job.audio_path);
    audio_duration_s_ = inputs.audio ? inputs.audio->duration_s() : 0.0;
  } else {
    inputs.same_audio_as_before = !audio_file.isEmpty();
  }
  if (stopped(cancel)) return nullptr;
  inputs.motion = files_.motion(job.motion_path, job.motion_options);
  if (stopped(cancel)) return nullptr;
  inputs.offset_s = job.offset_s;
  inputs.method = job.method;
  inputs.tempo_bpm = job.tempo_bpm;
  inputs.first_beat_s = job.first_beat_s;
  report(0.05);

  const StageKey motion_key = key_for(inputs.motion.get(), {}, job.parameters, Stage::Motion);
  const bool motion_changed = !(motion_key == motion_key_) || (inputs.motion && !speeds_);
  if (motion_changed) {
    speeds_.reset();
    speed_plot_.reset();
    motion_key_ = {};
  }

  pipeline_.set_inputs(inputs);
  pipeline_.set_parameters(job.parameters);
  const double pipeline_share = audio_changed ? 0.85 : 0.95;
  const AnalysisResult& result =
      pipeline_.run([&](double f) { report(0.05 + pipeline_share * f); }, cancel);
  pipeline_.release_audio();  // once analysed (not when cancelled before): 106 MB for 10 minutes
  inputs.audio.reset();
  if (stopped(cancel)) return nullptr;

  auto snapshot = std::make_shared<AnalysisSnapshot>();
  snapshot->generation = generation;
  snapshot->result = std::make_shared<const AnalysisResult>(result);
  snapshot->motion = inputs.motion;
  snapshot->motion_info = files_.motionInfo();

  if (!audio_file.isEmpty()) {
    if (audio_changed) {
      // The power values are released once the pyramid is built from them (the views draw only
      // the pyramid); they come back whenever the audio stage runs again, as a changed audio key
      // always makes it do.
      const AudioAnalysis* full = pipeline_.audio_analysis();
      if (full && !full->spectrogram.power.empty()) {
        audio_ = shape_only(*full);
        auto pyramid = std::make_shared<SpectrogramPyramid>(
            SpectrogramPyramid::build(full->spectrogram, cancel));
        if (stopped(cancel)) return nullptr;
        pyramid_ = std::move(pyramid);
        pipeline_.release_spectrogram_power();
      }
      audio_key_ = audio_key;
    }
    if (audio_ && (!onset_plot_ || onset_plot_->offset_s != result.offset_s))
      onset_plot_ =
          std::make_shared<const OnsetPlotData>(onset_plot_data(audio_->onset, result.offset_s));
    snapshot->audio = audio_;
    snapshot->spectrogram = pyramid_;
    snapshot->onset_plot = onset_plot_;
  }
  if (inputs.motion) {
    if (motion_changed) {
      if (const SpeedCurves* s = pipeline_.speeds()) {
        speeds_ = std::make_shared<SpeedCurves>(*s);
        speed_plot_ = std::make_shared<const SpeedPlotData>(speed_plot_data(*speeds_));
      }
      motion_key_ = motion_key;
    }
    snapshot->speeds = speeds_;
    snapshot->speed_plot = speed_plot_;
  }

  double duration = 0.0;
  if (!audio_file.isEmpty()) duration = std::max(duration, audio_duration_s_ - job.offset_s);
  if (inputs.motion)
    duration = std::max(duration, inputs.motion->start_time_s + inputs.motion->duration_s());
  snapshot->duration_s = duration;
  report(1.0);
  return snapshot;
}

}  // namespace kp::ui
