#pragma once
// The workspace's document: the one owner of everything the user decides about a performance.
// Its files, the offset between the two clocks, the method and the typed-in tempo, the thresholds
// and the preset they came from, the motion import answers and body mapping, the view state, the
// review (KeyPoseModel: key poses, beats, notes, tombstones) and the one undo stack of all of it.
// Windows and views hold a pointer to it and keep no session state of their own.
//
// Two kinds of state, never mixed (docs/session-state.md):
// - the user's: every setter below is one undo step (a drag of one value is one step: see
//   session_commands.h) and makes the session dirty; it is saved and autosaved;
// - derived: the detection. applyDetection() lays it under the decisions by identity
//   (core/annotation/detection_merge.h): never an undo step, never dirty. What the detection was
//   made from is job(): the runner recomputes it whenever analysisNeeded() says the job changed.
// View state (the timeline's range, the spectrogram's scale) is saved with the session but is
// neither undoable nor dirtying, as in every editor the masters know.
#include <QObject>
#include <QString>

#include "annotation/session_file.h"
#include "runner/analysis_job.h"

class QUndoStack;

namespace kp::ui {

class KeyPoseModel;

class ReviewSession : public QObject {
  Q_OBJECT
public:
  explicit ReviewSession(QObject* parent = nullptr);
  ~ReviewSession() override;

  KeyPoseModel* review() const { return review_; }
  QUndoStack* undoStack() const;

  // ---- the user's state ----
  // Everything but the annotations (those are review()->document()).
  const Session& inputs() const { return inputs_; }
  QString path() const { return path_; }  // absolute; empty: never saved
  QString musicPath() const { return QString::fromStdString(inputs_.music_path); }
  QString motionPath() const { return QString::fromStdString(inputs_.motion_path); }
  double offset() const { return inputs_.offset_s; }
  // The clocks: audio time = offset + motion time * (1 + drift) (analysis/time_mapping.h).
  TimeMapping clocks() const { return {inputs_.offset_s, inputs_.drift_ppm}; }
  // Whether the typed or tapped tempo was given with the music open (Session).
  bool tempoFollowsMusic() const { return inputs_.tempo_follows_music; }
  Method method() const;
  const Parameters& parameters() const { return inputs_.parameters; }
  QString preset() const { return QString::fromStdString(inputs_.preset); }
  const MotionLoadOptions& motionOptions() const { return inputs_.motion_options; }
  const nlohmann::json& bodyMapping() const { return inputs_.body_mapping; }
  // The body mapping dialog's answer (docs/body-mapping.md); none: the name tables' automatic
  // mapping. The session reader checked it, so this never throws.
  std::optional<BodyMapping> mapping() const;
  const nlohmann::json& view() const { return inputs_.view; }
  bool empty() const { return inputs_.music_path.empty() && inputs_.motion_path.empty(); }
  // Unsaved changes: an edit since the last save or open, or a recovery not yet saved.
  bool isDirty() const;
  // What the detection is derived from.
  AnalysisJob job() const;
  // The whole session as a save would write it (the autosave's content).
  Session snapshot() const;

  // ---- files (each throws FileError and leaves the session as it was) ----
  // Opens a session: clean, no undo history.
  void open(const QString& path);
  // A session read elsewhere (a recovery file) as if opened from `path` ("" = never saved). Its
  // edits are not in any saved file yet, so it is dirty until saved.
  void restore(Session session, const QString& path);
  // Writes atomically to `path` (which becomes the session's path), stamps the provenance date,
  // and marks the session clean.
  void save(const QString& path);

  // ---- edits: each one undo step; setting the value it already has does nothing ----
  void setMusic(const QString& path);
  void setMotion(const QString& path);  // a new motion file: its import answers start afresh
  void setOffset(double seconds);
  // Offset and drift together (an estimate applied): one undo step.
  void setClocks(const TimeMapping& clocks);
  void setMethod(Method method);
  void setTempoPrior(std::optional<double> bpm, std::optional<double> first_beat_s);
  // A beat that starts a bar (motion clock; none: the bars the analysis finds).
  void setDownbeat(std::optional<double> downbeat_s);
  // `preset`: the preset chooser's key the values came from or were edited away from.
  void setParameters(const Parameters& parameters, const QString& preset);
  void setMotionImport(const MotionLoadOptions& options, const nlohmann::json& body_mapping);
  // The same with the import options kept; none: back to the automatic mapping.
  void setMapping(const std::optional<BodyMapping>& mapping);

  // A music or motion file that cannot be read, opened by the last step: that step is taken back
  // and forgotten (no redo), so the session keeps the files, and the cleanness, it had. False
  // (and nothing changes) when the last step is not that opening.
  bool withdrawUnreadable(const QString& file);

  // ---- view state: saved, not undoable, not dirtying ----
  void setView(const nlohmann::json& view);

  // ---- derived ----
  void applyDetection(const AnalysisResult& result);

  // Used by the undo commands (session_commands.*): puts these inputs in place and announces
  // what changed.
  void commandSetInputs(const Session& inputs);

signals:
  void analysisNeeded();  // job() changed
  void musicChanged(const QString& path);
  void offsetChanged(double seconds);
  void clocksChanged(const kp::TimeMapping& clocks);  // offset or drift
  void methodChanged(kp::Method method);
  void parametersChanged(const kp::Parameters& parameters, const QString& preset);
  void motionImportChanged();
  void pathChanged(const QString& path);
  void dirtyChanged(bool dirty);
  // A session was opened or restored: views show its inputs and view state afresh.
  void reset();

private:
  void pushInputs(Session after, const QString& text, const QString& merge_key = {});
  void setClocksAs(const TimeMapping& clocks, const QString& text, const QString& merge_key);
  void setRestoredUnsaved(bool unsaved);
  void resetTo(Session session, const QString& path);

  KeyPoseModel* review_;
  Session inputs_;  // annotations stay empty: review_ holds them
  QString path_;
  bool restored_unsaved_ = false;
  bool last_dirty_ = false;
};

}  // namespace kp::ui
