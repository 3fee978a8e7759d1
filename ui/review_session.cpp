#include "review_session.h"

#include <algorithm>

#include <QFileInfo>
#include <QUndoStack>

#include "analysis/time_mapping.h"
#include "annotation/detection_merge.h"
#include "review/key_pose_model.h"
#include "session_commands.h"

namespace kp::ui {
namespace {

QString absolute(const QString& path) {
  return path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
}

// What the analysis reads of the inputs: a change here needs a new detection.
bool same_job_inputs(const Session& a, const Session& b) {
  const MotionLoadOptions &x = a.motion_options, &y = b.motion_options;
  return a.music_path == b.music_path && a.motion_path == b.motion_path &&
         a.offset_s == b.offset_s && a.drift_ppm == b.drift_ppm && a.method == b.method &&
         a.tempo_bpm == b.tempo_bpm && a.first_beat_s == b.first_beat_s &&
         a.downbeat_s == b.downbeat_s && a.parameters == b.parameters && x.up_axis == y.up_axis &&
         x.units_to_metres == y.units_to_metres && x.frame_rate == y.frame_rate &&
         x.skeleton_path == y.skeleton_path && a.body_mapping == b.body_mapping;
}

// The thresholds that differ between two parameter sets, as a merge key ("a,b").
QString changed_keys(const Parameters& a, const Parameters& b) {
  QStringList keys;
  for (const auto& [key, value] : b.values())
    if (a.get(key) != value) keys << QString::fromStdString(key);
  return keys.join(',');
}

}  // namespace

ReviewSession::ReviewSession(QObject* parent) : QObject(parent), review_(new KeyPoseModel(this)) {
  connect(undoStack(), &QUndoStack::cleanChanged, this,
          [this] { setRestoredUnsaved(restored_unsaved_); });
}

ReviewSession::~ReviewSession() = default;

QUndoStack* ReviewSession::undoStack() const {
  return review_->undoStack();
}

Method ReviewSession::method() const {
  return inputs_.method == "motion" ? Method::Motion : Method::Music;
}

bool ReviewSession::isDirty() const {
  return restored_unsaved_ || !review_->undoStack()->isClean();
}

AnalysisJob ReviewSession::job() const {
  AnalysisJob job;
  job.audio_path = musicPath();
  job.motion_path = motionPath();
  job.motion_options = inputs_.motion_options;
  job.offset_s = inputs_.offset_s;
  job.drift_ppm = inputs_.drift_ppm;
  job.method = method();
  job.tempo_bpm = inputs_.tempo_bpm;
  job.first_beat_s = inputs_.first_beat_s;
  job.downbeat_s = inputs_.downbeat_s;
  job.parameters = inputs_.parameters;
  job.body_mapping = mapping();
  return job;
}

Session ReviewSession::snapshot() const {
  Session s = inputs_;
  s.annotations = review_->document();
  return s;
}

// ---- files ----

void ReviewSession::open(const QString& path) {
  Session session = read_session(path.toStdString());  // throws before anything changes
  session.recovery_of.reset();
  resetTo(std::move(session), path);
  setRestoredUnsaved(false);
}

void ReviewSession::restore(Session session, const QString& path) {
  session.recovery_of.reset();
  resetTo(std::move(session), path);
  setRestoredUnsaved(true);
}

void ReviewSession::resetTo(Session session, const QString& path) {
  review_->resetDocument(std::move(session.annotations));  // clears the undo history
  session.annotations = {};
  inputs_ = std::move(session);
  path_ = absolute(path);
  emit pathChanged(path_);
  emit reset();
  emit musicChanged(musicPath());
  emit offsetChanged(inputs_.offset_s);
  emit clocksChanged(clocks());
  emit methodChanged(method());
  emit parametersChanged(inputs_.parameters, preset());
  emit motionImportChanged();
  emit analysisNeeded();
}

void ReviewSession::save(const QString& path) {
  Session s = snapshot();
  // The date says when this set of key poses was written down, not when a re-run happened.
  s.annotations.provenance.date = utc_now_iso8601();
  write_session(path.toStdString(), s);  // atomically; throws leaving the old file
  const QString saved = absolute(path);
  if (saved != path_) {
    path_ = saved;
    emit pathChanged(path_);
  }
  review_->undoStack()->setClean();
  setRestoredUnsaved(false);
}

void ReviewSession::setRestoredUnsaved(bool unsaved) {
  restored_unsaved_ = unsaved;
  const bool dirty = isDirty();
  if (dirty == last_dirty_) return;
  last_dirty_ = dirty;
  emit dirtyChanged(dirty);
}

// ---- edits ----

void ReviewSession::pushInputs(Session after, const QString& text, const QString& merge_key) {
  if (same_job_inputs(after, inputs_) && after.preset == inputs_.preset &&
      after.tempo_follows_music == inputs_.tempo_follows_music &&
      after.downbeat_follows_music == inputs_.downbeat_follows_music)
    return;
  review_->cancelDrag();
  review_->undoStack()->push(
      new SessionInputsCommand(this, inputs_, std::move(after), text, merge_key));
}

void ReviewSession::commandSetInputs(const Session& inputs) {
  const Session before = std::exchange(inputs_, inputs);
  inputs_.annotations = {};
  inputs_.view = before.view;  // view state keeps no history
  inputs_.recovery_of.reset();
  if (before.music_path != inputs_.music_path) emit musicChanged(musicPath());
  if (before.offset_s != inputs_.offset_s) emit offsetChanged(inputs_.offset_s);
  if (before.offset_s != inputs_.offset_s || before.drift_ppm != inputs_.drift_ppm)
    emit clocksChanged(clocks());
  if (before.method != inputs_.method) emit methodChanged(method());
  if (before.parameters != inputs_.parameters || before.preset != inputs_.preset)
    emit parametersChanged(inputs_.parameters, preset());
  if (before.motion_path != inputs_.motion_path ||
      before.motion_options.up_axis != inputs_.motion_options.up_axis ||
      before.motion_options.units_to_metres != inputs_.motion_options.units_to_metres ||
      before.motion_options.frame_rate != inputs_.motion_options.frame_rate ||
      before.motion_options.skeleton_path != inputs_.motion_options.skeleton_path ||
      before.body_mapping != inputs_.body_mapping)
    emit motionImportChanged();
  if (!same_job_inputs(before, inputs_)) emit analysisNeeded();
}

void ReviewSession::setMusic(const QString& path) {
  Session after = inputs_;
  after.music_path = absolute(path).toStdString();
  pushInputs(std::move(after), tr("Open music"));
}

bool ReviewSession::withdrawUnreadable(const QString& file) {
  QUndoStack* stack = review_->undoStack();
  if (file.isEmpty() || stack->index() == 0) return false;
  // The stack hands out its commands as const; this one is ours (pushInputs made it).
  auto* last = dynamic_cast<SessionInputsCommand*>(
      const_cast<QUndoCommand*>(stack->command(stack->index() - 1)));
  if (!last || !last->opens(file.toStdString())) return false;
  last->withdrawOnUndo();
  stack->undo();
  return true;
}

void ReviewSession::setMotion(const QString& path) {
  Session after = inputs_;
  after.motion_path = absolute(path).toStdString();
  if (after.motion_path != inputs_.motion_path) {
    after.motion_options = {};
    after.body_mapping = nullptr;
  }
  pushInputs(std::move(after), tr("Open motion"));
}

// The clocks a session file takes (annotation/session_file.cpp refuses more): whatever is typed
// or estimated is kept within them, so that what is saved always opens again.
void ReviewSession::setOffset(double seconds) {
  if (!std::isfinite(seconds)) return;
  setClocksAs({std::clamp(seconds, -kMaxOffsetS, kMaxOffsetS), inputs_.drift_ppm},
              tr("Change offset"), QStringLiteral("offset"));
}

void ReviewSession::setClocks(const TimeMapping& clocks) {
  if (!std::isfinite(clocks.offset_s) || !std::isfinite(clocks.drift_ppm)) return;
  setClocksAs({std::clamp(clocks.offset_s, -kMaxOffsetS, kMaxOffsetS),
               std::clamp(clocks.drift_ppm, -kMaxDriftPpm, kMaxDriftPpm)},
              tr("Apply estimated offset"), QString());
}

// A tempo, beat or downbeat given with the music open is the music's (tapped while it played, or
// one of its beats chosen): it keeps its place in the music when the clocks move, in the same
// undo step. Session keeps them on the motion clock (analysis/pipeline.h), so they move on that
// clock. One given without music is the dancer's and stays where it is.
void ReviewSession::setClocksAs(const TimeMapping& clocks, const QString& text,
                                const QString& merge_key) {
  Session after = inputs_;
  after.offset_s = clocks.offset_s;
  after.drift_ppm = clocks.drift_ppm;
  const TimeMapping before = this->clocks();
  const auto follow = [&](std::optional<double>& mark) {
    if (!mark) return;
    const double moved = clocks.motion_time(before.audio_time(*mark));
    if (std::isfinite(moved)) mark = moved;
  };
  const bool music = !after.music_path.empty();
  if (music && after.tempo_follows_music) {
    follow(after.first_beat_s);
    // The music's tempo on the motion clock: a motion second is rate() music seconds.
    if (after.tempo_bpm && clocks.rate() != before.rate())
      after.tempo_bpm = *after.tempo_bpm * clocks.rate() / before.rate();
  }
  if (music && after.downbeat_follows_music) follow(after.downbeat_s);
  pushInputs(std::move(after), text, merge_key);
}

void ReviewSession::setMethod(Method method) {
  Session after = inputs_;
  after.method = method == Method::Motion ? "motion" : "music";
  pushInputs(std::move(after), tr("Change method"));
}

void ReviewSession::setTempoPrior(std::optional<double> bpm, std::optional<double> first_beat_s) {
  Session after = inputs_;
  after.tempo_bpm = bpm;
  after.first_beat_s = first_beat_s;
  after.tempo_follows_music = bpm && !after.music_path.empty();
  pushInputs(std::move(after), tr("Set tempo"));
}

void ReviewSession::setDownbeat(std::optional<double> downbeat_s) {
  Session after = inputs_;
  after.downbeat_s = downbeat_s;
  after.downbeat_follows_music = downbeat_s && !after.music_path.empty();
  pushInputs(std::move(after), downbeat_s ? tr("Mark the bars") : tr("Use the detected bars"));
}

void ReviewSession::setParameters(const Parameters& parameters, const QString& preset) {
  Session after = inputs_;
  after.parameters = parameters;
  after.preset = preset.toStdString();
  const QString keys = changed_keys(inputs_.parameters, parameters);
  // A preset chosen is a step of its own; a value dragged or typed merges with its own last
  // change (one drag, one step).
  const bool one_value = !keys.isEmpty() && !keys.contains(',') && after.preset == inputs_.preset;
  pushInputs(std::move(after), tr("Change thresholds"),
             one_value ? QStringLiteral("parameters:") + keys : QString());
}

void ReviewSession::setMotionImport(const MotionLoadOptions& options,
                                    const nlohmann::json& body_mapping) {
  Session after = inputs_;
  after.motion_options = options;
  after.body_mapping = body_mapping;
  pushInputs(std::move(after), tr("Change motion import"));
}

std::optional<BodyMapping> ReviewSession::mapping() const {
  if (inputs_.body_mapping.is_null()) return std::nullopt;
  return body_mapping_from_json(inputs_.body_mapping);
}

void ReviewSession::setMapping(const std::optional<BodyMapping>& mapping) {
  setMotionImport(inputs_.motion_options,
                  mapping ? body_mapping_to_json(*mapping) : nlohmann::json());
}

void ReviewSession::setView(const nlohmann::json& view) {
  inputs_.view = view;
}

// ---- derived ----

void ReviewSession::applyDetection(const AnalysisResult& result) {
  review_->applyDetection(result);
}

}  // namespace kp::ui
