#pragma once
// The workspace window. It only composes: the timeline, the skeleton view, playback, the
// analysis runner, the review model, the status bar and the menus are each their own class; this
// file wires them together and turns user requests (menus, drops, the command line) into them.
#include <memory>

#include <QMainWindow>

#include "analysis_snapshot.h"
#include "workspace/review_export.h"

class QDockWidget;
class QMenu;

namespace kp::ui {

class AnalysisRunner;
class KeyPoseModel;
class KeyPosePanel;
class KeyPoseReviewBinding;
class MessageBanner;
class OffsetControl;
class OpenPerformance;
class ParameterPanel;
class RecentFiles;
class SessionRecovery;
class SkeletonView;
class StatusSummary;
class TimeCursor;
class TimelineViewport;
class TimelineWidget;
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
  // At start-up (the launcher calls it once the window shows): offers the newest recovery file
  // newer than its session, Recover or Discard.
  void offerRecovery();
  bool restoreRecovery(const QString& recovery_path);
  // File > Import reference and File > Export without their dialogs. Errors go to the banner.
  bool importReference(const QString& path);
  bool exportReview(ReviewExport format, const QString& path);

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
  OpenPerformance* performance() const { return performance_; }
  ParameterPanel* parameterPanel() const { return parameters_; }
  KeyPosePanel* keyPosePanel() const { return key_poses_; }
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
  void showSnapshot(std::shared_ptr<const AnalysisSnapshot> snapshot);
  void showError(const QString& text);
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

  TimeCursor* cursor_;
  TimelineViewport* viewport_;
  OpenPerformance* performance_;
  AnalysisRunner* runner_;
  Transport* transport_;
  KeyPoseModel* review_;
  TimelineWidget* timeline_;
  KeyPoseReviewBinding* binding_;
  SkeletonView* skeleton_;
  StatusSummary* status_;
  MessageBanner* banner_;
  OffsetControl* offset_;
  WorkspaceActions* actions_;
  RecentFiles* recent_;
  SessionRecovery* recovery_;
  ParameterPanel* parameters_;
  QDockWidget* parameters_dock_;
  QDockWidget* skeleton_dock_;
  KeyPosePanel* key_poses_;
  QDockWidget* key_poses_dock_;
  std::shared_ptr<const AnalysisSnapshot> snapshot_;
  std::shared_ptr<const MotionClip> shown_clip_;
  QString import_asked_for_;  // the motion file the import dialog was shown for
  struct Menus;
  std::unique_ptr<Menus> menus_;
};

}  // namespace kp::ui
