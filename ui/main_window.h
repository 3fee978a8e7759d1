#pragma once
// The workspace window. It only composes: the session (ReviewSession: the one owner of the
// user's state and its undo stack), the timeline, the skeleton view, playback, the analysis
// runner, the status bar and the menus are each their own class; this file wires them together
// and turns user requests (menus, drops, the command line) into calls on the session. It keeps
// no session state of its own. Its session-file flows (open, save, recovery) are in
// main_window_session.cpp.
#include <memory>
#include <vector>

#include <QMainWindow>
#include <nlohmann/json.hpp>

#include "analysis_snapshot.h"
#include "workspace/review_export.h"

class QDockWidget;
class QTimer;
class QMenu;

namespace kp::ui {

class AnalysisRunner;
class KeyPoseModel;
class KeyPosePanel;
class KeyPoseReviewBinding;
class MessageBanner;
class OffsetControl;
class ParameterPanel;
class PrimitivesPanel;
class StructureResolver;
class RecentFiles;
class ReviewSession;
class ShortcutFocusGuard;
class SessionRecovery;
class SkeletonView;
class StatusSummary;
class TimeCursor;
class TimelineViewport;
class TimelineWidget;
class TimeReadout;
class Transport;
class WorkspaceActions;

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // What the command line asks for: a session, or music and/or motion. Errors go to the banner.
  void openFromCommandLine(const QString& session, const QString& music, const QString& motion);
  void openFile(const QString& path);  // by kind (music, motion, session)
  // At a plain start (the launcher calls it once the window shows): offers the newest recovery
  // file newer than its session, Recover or Discard. Opening a session offers its own.
  void offerRecovery();
  bool restoreRecovery(const QString& recovery_path);
  // With unsaved changes: asks Save / Discard / Cancel. True when it is fine to go on (saved,
  // discarded, or nothing unsaved).
  bool maybeSave();
  // File > Import reference and File > Export without their dialogs. Errors go to the banner.
  bool importReference(const QString& path);
  // picture: the size of a timeline picture (zeros: as on screen); other formats ignore it.
  bool exportReview(ReviewExport format, const QString& path, TimelinePictureSize picture = {});

  // The parts, for tests and benchmarks.
  TimeCursor* cursor() const { return cursor_; }
  TimelineViewport* viewport() const { return viewport_; }
  TimelineWidget* timeline() const { return timeline_; }
  Transport* transport() const { return transport_; }
  AnalysisRunner* runner() const { return runner_; }
  KeyPoseModel* review() const { return review_; }
  StatusSummary* statusSummary() const { return status_; }
  MessageBanner* banner() const { return banner_; }
  SessionRecovery* recovery() const { return recovery_; }
  WorkspaceActions* workspaceActions() const { return actions_; }
  ReviewSession* session() const { return session_; }
  ParameterPanel* parameterPanel() const { return parameters_; }
  KeyPosePanel* keyPosePanel() const { return key_poses_; }
  SkeletonView* skeletonView() const { return skeleton_; }
  PrimitivesPanel* primitivesPanel() const { return primitives_; }
  StructureResolver* structure() const { return structure_; }
  std::shared_ptr<const AnalysisSnapshot> snapshot() const { return snapshot_; }

signals:
  void analysisFinished();  // a snapshot was shown (also after a failure: analysisFailed)
  void analysisFailed(const QString& message);
  void
  preferencesRequested();  // File > Preferences: the launcher, which owns the Language, opens it

protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void changeEvent(QEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

private:
  void buildMenus();
  void retranslate();
  void requestAnalysis();
  // Analysis > Estimate offset: one run that also estimates the clocks; the answer is asked.
  void estimateOffset();
  // The tempo button's corrections and T (tap tempo): a tempo prior, one undo step each.
  void setTempoFactor(double factor);
  // The beat nearest the cursor starts a bar (one undo step; the bars are drawn on the timeline).
  void markDownbeat();
  void tapTempo();
  void finishTaps();
  double beatAtCursor() const;
  void showOffsetEstimate(const OffsetEstimate& estimate);
  void showSnapshot(std::shared_ptr<const AnalysisSnapshot> snapshot);
  void showError(const QString& text);
  // The analysis failed; `file` is the input it could not read, if that was the reason.
  void showAnalysisFailure(const QString& message, const QString& file);
  void showMissingRuleInputs(const AnalysisResult& result);
  void showMotionFileNotes(const MotionFileInfo& info);  // what reading it repaired or skipped
  void openBodyMappingDialog();
  void openMusicDialog();
  void openMotionDialog();
  void openSessionDialog();
  void openSession(const QString& path);
  bool save();
  bool saveAs();
  void showKeyReference();
  void importReferenceDialog();
  void exportDialog(ReviewExport format);
  void showReferenceScore();
  void askMotionImport(const AnalysisSnapshot& snapshot);
  void showSessionTitle();
  bool askToRecover(const QString& text);  // true: Recover
  void restoreViewState();
  nlohmann::json viewState() const;
  QString dialogFolder() const;

  TimeCursor* cursor_;
  TimelineViewport* viewport_;
  ReviewSession* session_;
  AnalysisRunner* runner_;
  Transport* transport_;
  KeyPoseModel* review_;
  TimelineWidget* timeline_;
  KeyPoseReviewBinding* binding_;
  SkeletonView* skeleton_;
  StatusSummary* status_;
  MessageBanner* banner_;
  OffsetControl* offset_;
  TimeReadout* time_readout_;
  ShortcutFocusGuard* focus_guard_;
  WorkspaceActions* actions_;
  RecentFiles* recent_;
  SessionRecovery* recovery_;
  ParameterPanel* parameters_;
  QDockWidget* parameters_dock_;
  QDockWidget* skeleton_dock_;
  KeyPosePanel* key_poses_;
  QDockWidget* key_poses_dock_;
  StructureResolver* structure_;
  PrimitivesPanel* primitives_;
  QDockWidget* primitives_dock_;
  std::shared_ptr<const AnalysisSnapshot> snapshot_;
  std::shared_ptr<const MotionClip> shown_clip_;
  std::shared_ptr<const BodyModel> shown_body_;
  std::shared_ptr<const MotionClip>
      remembered_for_;                    // the clip a remembered mapping was sought for
  QString import_asked_for_;              // the motion file the import dialog was shown for
  bool view_pending_ = false;             // a session's view state waits for its first analysis
  bool offset_estimate_pending_ = false;  // the next result's estimate is shown
  std::vector<double> taps_;              // motion times of the taps so far
  QTimer* tap_timer_ = nullptr;           // the pause that ends the taps
  bool tempo_tapped_ = false;             // the tempo prior came from taps
  struct Menus;
  std::unique_ptr<Menus> menus_;
};

}  // namespace kp::ui
