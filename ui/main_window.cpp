#include "main_window.h"

#include <utility>

#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QScreen>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include "action_tooltips.h"
#include "annotation/reference_import.h"
#include "key_reference_dialog.h"
#include "motion/body_model.h"
#include "playback/playback_clock.h"
#include "playback/transport.h"
#include "review/key_pose_model.h"
#include "review_session.h"
#include "runner/analysis_runner.h"
#include "skeleton/skeleton_view.h"
#include "structure/primitives_panel.h"
#include "structure/structure_resolver.h"
#include "time_cursor.h"
#include "timeline/beat_edit_binding.h"
#include "timeline/key_pose_review_binding.h"
#include "timeline/timeline_mouse.h"
#include "timeline/timeline_viewport.h"
#include "timeline/timeline_widget.h"
#include "tuning/parameter_panel.h"
#include "workspace/file_kinds.h"
#include "workspace/key_pose_panel.h"
#include "workspace/message_banner.h"
#include "workspace/offset_control.h"
#include "workspace/recent_files.h"
#include "workspace/remembered_mappings.h"
#include "workspace/session_recovery.h"
#include "workspace/shortcut_focus_guard.h"
#include "workspace/status_summary.h"
#include "workspace/time_readout.h"
#include "workspace/timeline_picture_dialog.h"
#include "workspace/workspace_actions.h"

namespace kp::ui {
namespace {

// The File > Export entries, in menu order (lupdate reads the texts here; retranslate() tr()s
// them).
struct ExportLabel {
  ReviewExport format;
  const char* text;
  const char* tip;
};
constexpr ExportLabel kExportLabels[] = {
    {ReviewExport::Csv, QT_TRANSLATE_NOOP("kp::ui::MainWindow", "Key poses as &CSV..."),
     QT_TRANSLATE_NOOP("kp::ui::MainWindow",
                       "Write the key poses and their review status as a CSV table")},
    {ReviewExport::Json, QT_TRANSLATE_NOOP("kp::ui::MainWindow", "Key poses as &JSON..."),
     QT_TRANSLATE_NOOP("kp::ui::MainWindow", "Write the whole review and the parameters as JSON")},
    {ReviewExport::Audacity, QT_TRANSLATE_NOOP("kp::ui::MainWindow", "&Audacity labels..."),
     QT_TRANSLATE_NOOP("kp::ui::MainWindow", "Write the key poses as an Audacity label track")},
    {ReviewExport::Elan, QT_TRANSLATE_NOOP("kp::ui::MainWindow", "&ELAN .eaf..."),
     QT_TRANSLATE_NOOP("kp::ui::MainWindow",
                       "Write the key poses and beats as ELAN tiers linked to the music")},
    {ReviewExport::C3dEvents,
     QT_TRANSLATE_NOOP("kp::ui::MainWindow", "C3D with key pose e&vents..."),
     QT_TRANSLATE_NOOP("kp::ui::MainWindow",
                       "Write the motion capture as C3D with one event per key pose")},
    {ReviewExport::Clips, QT_TRANSLATE_NOOP("kp::ui::MainWindow", "C&lips per primitive..."),
     QT_TRANSLATE_NOOP("kp::ui::MainWindow",
                       "Write one motion file per motion primitive into a folder")},
    {ReviewExport::KeyPoseSheet,
     QT_TRANSLATE_NOOP("kp::ui::MainWindow", "Key pose &sheet (PDF)..."),
     QT_TRANSLATE_NOOP("kp::ui::MainWindow",
                       "Write a printable PDF sheet of the key poses with stick figures")},
    {ReviewExport::TimelinePng, QT_TRANSLATE_NOOP("kp::ui::MainWindow", "Timeline as &PNG..."),
     QT_TRANSLATE_NOOP("kp::ui::MainWindow",
                       "Save a picture of the timeline at a chosen size, without the cursor")},
    {ReviewExport::TimelineSvg, QT_TRANSLATE_NOOP("kp::ui::MainWindow", "Timeline as S&VG..."),
     QT_TRANSLATE_NOOP("kp::ui::MainWindow",
                       "Save the timeline as an SVG drawing at a chosen size, without the cursor")},
    {ReviewExport::TimelinePdf, QT_TRANSLATE_NOOP("kp::ui::MainWindow", "Timeline as P&DF..."),
     QT_TRANSLATE_NOOP("kp::ui::MainWindow",
                       "Save the timeline as a PDF page at a chosen size, without the cursor")},
};

}  // namespace

struct MainWindow::Menus {
  QMenu* file = nullptr;
  QMenu* view = nullptr;
  QMenu* playback = nullptr;
  QMenu* review = nullptr;
  QMenu* analysis = nullptr;
  QMenu* help = nullptr;
  QAction* open_music = nullptr;
  QAction* open_motion = nullptr;
  QAction* body_mapping = nullptr;
  QAction* open_session = nullptr;
  QAction* save = nullptr;
  QAction* save_as = nullptr;
  QAction* import_reference = nullptr;
  QMenu* export_menu = nullptr;
  std::vector<QAction*> exports;       // in the order of kExportLabels
  QAction* export_rejected = nullptr;  // checked: the key pose lists include the rejected ones
  QAction* preferences = nullptr;
  QAction* quit = nullptr;
  QAction* rerun = nullptr;
  QAction* cancel = nullptr;
  QAction* estimate_offset = nullptr;
  QAction* tap_tempo = nullptr;
  QAction* motion_only = nullptr;
  QAction* keys = nullptr;
  QAction* about = nullptr;
  QToolBar* tools = nullptr;
};

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      cursor_(new TimeCursor(this)),
      viewport_(new TimelineViewport(this)),
      session_(new ReviewSession(this)),
      runner_(new AnalysisRunner(this)),
      transport_(new Transport(cursor_, this)),
      review_(session_->review()),
      menus_(std::make_unique<Menus>()) {
  setAcceptDrops(true);
  timeline_ = new TimelineWidget(cursor_, viewport_, this);
  binding_ = new KeyPoseReviewBinding(review_, timeline_->keyPoseLane(), this);
  timeline_->mouse()->setReviewBinding(binding_);
  connect(binding_, &KeyPoseReviewBinding::changed, timeline_, [this] { timeline_->replotNow(); });
  timeline_->mouse()->setBeatBinding(new BeatEditBinding(review_, timeline_, this));
  skeleton_ = new SkeletonView(this);
  skeleton_->setTimeCursor(cursor_);
  banner_ = new MessageBanner(this);
  status_ = new StatusSummary(this);
  offset_ = new OffsetControl(this);
  time_readout_ = new TimeReadout(cursor_, this);
  statusBar()->addPermanentWidget(status_);

  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(banner_);
  layout->addWidget(timeline_, 1);
  setCentralWidget(central);
  // The dancer and the key pose gallery side by side above the timeline: the lanes keep the
  // window's full width and most of its height, and the figure is not squeezed into a strip.
  skeleton_dock_ = new QDockWidget(this);
  skeleton_dock_->setObjectName(QStringLiteral("skeleton"));
  skeleton_dock_->setWidget(skeleton_);
  addDockWidget(Qt::TopDockWidgetArea, skeleton_dock_);

  parameters_ = new ParameterPanel(this);
  parameters_dock_ = new QDockWidget(this);
  parameters_dock_->setObjectName(QStringLiteral("thresholds"));
  parameters_dock_->setWidget(parameters_);
  addDockWidget(Qt::RightDockWidgetArea, parameters_dock_);
  parameters_dock_->hide();  // View > Thresholds: for researchers, out of a master's way
  connect(parameters_, &ParameterPanel::parametersEdited, session_, &ReviewSession::setParameters);
  connect(session_, &ReviewSession::parametersChanged, parameters_, &ParameterPanel::setParameters);
  // A threshold line dragged on the timeline is an edit in the panel (its controls follow; its
  // throttle paces the re-runs).
  connect(timeline_, &TimelineWidget::thresholdDragged, parameters_, &ParameterPanel::editValue);

  actions_ = new WorkspaceActions(cursor_, transport_, review_, timeline_, this);
  key_poses_ = new KeyPosePanel(
      review_, cursor_, [this] { return actions_->keyPoseAtCursor(); }, this);
  key_poses_dock_ = new QDockWidget(this);
  key_poses_dock_->setObjectName(QStringLiteral("key_poses"));
  key_poses_dock_->setWidget(key_poses_);
  addDockWidget(Qt::TopDockWidgetArea, key_poses_dock_);
  splitDockWidget(skeleton_dock_, key_poses_dock_, Qt::Horizontal);
  resizeDocks({skeleton_dock_, key_poses_dock_}, {420, 980}, Qt::Horizontal);
  resizeDocks({skeleton_dock_}, {290}, Qt::Vertical);  // two rows of thumbnails fit beside it
  // The movement classes of the structure, beside the thresholds (out of the way until asked).
  structure_ = new StructureResolver(session_, this);
  connect(structure_, &StructureResolver::structureChanged, this,
          [this](std::shared_ptr<const DanceStructure> s) { timeline_->setStructure(*s); });
  primitives_ = new PrimitivesPanel(cursor_, structure_, this);
  primitives_dock_ = new QDockWidget(this);
  primitives_dock_->setObjectName(QStringLiteral("primitives"));
  primitives_dock_->setWidget(primitives_);
  addDockWidget(Qt::RightDockWidgetArea, primitives_dock_);
  primitives_dock_->hide();
  connect(this, &MainWindow::analysisFinished, key_poses_,
          [this] { key_poses_->setClip(snapshot_ ? snapshot_->motion : nullptr); });
  recovery_ = new SessionRecovery(session_, this);
  connect(recovery_, &SessionRecovery::failed, this, &MainWindow::showError);
  buildMenus();

  connect(runner_, &AnalysisRunner::progressChanged, status_, &StatusSummary::showProgress);
  connect(runner_, &AnalysisRunner::started, status_, [this] { status_->showProgress(0.0); });
  connect(runner_, &AnalysisRunner::finished, this, &MainWindow::showSnapshot);
  connect(runner_, &AnalysisRunner::failed, this, &MainWindow::showAnalysisFailure);
  connect(runner_, &AnalysisRunner::cancelled, status_, &StatusSummary::hideProgress);
  connect(status_, &StatusSummary::cancelRequested, runner_, &AnalysisRunner::cancel);
  connect(status_, &StatusSummary::tempoFactorRequested, this, &MainWindow::setTempoFactor);
  connect(status_, &StatusSummary::tempoRequested, this, [this](double bpm) {
    if (snapshot_ && snapshot_->result && snapshot_->result->beats.bpm > 0)
      setTempoFactor(bpm / snapshot_->result->beats.bpm);
  });
  connect(status_, &StatusSummary::downbeatRequested, this, &MainWindow::markDownbeat);
  connect(status_, &StatusSummary::detectedBarsRequested, this,
          [this] { session_->setDownbeat(std::nullopt); });
  connect(status_, &StatusSummary::detectedTempoRequested, this, [this] {
    tempo_tapped_ = false;
    session_->setTempoPrior(std::nullopt, std::nullopt);
  });
  tap_timer_ = new QTimer(this);
  tap_timer_->setSingleShot(true);
  tap_timer_->setInterval(2000);
  connect(tap_timer_, &QTimer::timeout, this, &MainWindow::finishTaps);
  connect(session_, &ReviewSession::analysisNeeded, this, &MainWindow::requestAnalysis);
  connect(session_, &ReviewSession::musicChanged, transport_, &Transport::setMusic);
  connect(session_, &ReviewSession::clocksChanged, transport_, &Transport::setClocks);
  connect(session_, &ReviewSession::offsetChanged, offset_, &OffsetControl::setOffset);
  connect(offset_, &OffsetControl::offsetEdited, session_, &ReviewSession::setOffset);
  connect(session_, &ReviewSession::reset, this, [this] {
    view_pending_ = true;
    import_asked_for_.clear();
  });
  connect(session_, &ReviewSession::pathChanged, this, &MainWindow::showSessionTitle);
  connect(session_, &ReviewSession::dirtyChanged, this, &MainWindow::showSessionTitle);
  connect(actions_, &WorkspaceActions::offsetNudged, offset_, &OffsetControl::nudge);
  connect(review_, &KeyPoseModel::reviewedCountChanged, status_,
          [this](int reviewed, int total) { status_->setKeyPoseCounts(total, reviewed); });
  // The beats the master works with: detected ones merged with those added, moved or deleted.
  connect(review_, &KeyPoseModel::beatsChanged, status_,
          [this] { status_->setBeatCount(int(review_->document().beats().size())); });
  for (auto signal : {&KeyPoseModel::referenceChanged, &KeyPoseModel::keyPosesChanged,
                      &KeyPoseModel::documentReset})
    connect(review_, signal, this, &MainWindow::showReferenceScore);
  connect(review_, &KeyPoseModel::keyPoseChanged, this, &MainWindow::showReferenceScore);
  // Where the master looks: the status bar says while playing that no sound can be heard.
  const auto show_playback = [this] {
    const PlaybackClock* clock = transport_->clock();
    if (transport_->playing() && clock->silent())
      statusBar()->showMessage(
          tr("No sound device: playing silently (%1)").arg(clock->silentReason()));
    else if (!transport_->playing())
      statusBar()->clearMessage();
  };
  connect(transport_->clock(), &PlaybackClock::silentChanged, this, show_playback);
  connect(transport_, &Transport::playingChanged, this, show_playback);
  focus_guard_ = new ShortcutFocusGuard(timeline_, this);
  retranslate();
  add_shortcuts_to_tooltips(this);
  // 1400 x 900, or what the screen has room for (a large text or scale factor).
  QSize size(1400, 900);
  if (const QScreen* s = screen()) size = size.boundedTo(s->availableGeometry().size());
  resize(size);
}

MainWindow::~MainWindow() = default;

void MainWindow::buildMenus() {
  Menus& m = *menus_;
  m.file = menuBar()->addMenu(QString());
  m.open_music = m.file->addAction(QString(), this, &MainWindow::openMusicDialog);
  m.open_motion = m.file->addAction(QString(), this, &MainWindow::openMotionDialog);
  m.body_mapping = m.file->addAction(QString(), this, &MainWindow::openBodyMappingDialog);
  m.open_session = m.file->addAction(QString(), this, &MainWindow::openSessionDialog);
  m.open_session->setShortcut(QKeySequence::Open);
  recent_ = new RecentFiles(this);
  m.file->addMenu(recent_);
  connect(recent_, &RecentFiles::openRequested, this, &MainWindow::openFile);
  m.file->addSeparator();
  m.save = m.file->addAction(QString(), this, &MainWindow::save);
  m.save->setShortcut(QKeySequence::Save);
  m.save_as = m.file->addAction(QString(), this, &MainWindow::saveAs);
  // Set explicitly: QKeySequence::SaveAs is empty outside GNOME and macOS.
  m.save_as->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_S);
  m.file->addSeparator();
  m.import_reference = m.file->addAction(QString(), this, &MainWindow::importReferenceDialog);
  m.export_menu = m.file->addMenu(QString());
  for (const ExportLabel& label : kExportLabels)
    m.exports.push_back(m.export_menu->addAction(
        QString(), this, [this, format = label.format] { exportDialog(format); }));
  m.export_menu->addSeparator();
  m.export_rejected = m.export_menu->addAction(QString());
  m.export_rejected->setObjectName(QStringLiteral("exportIncludesRejected"));
  m.export_rejected->setCheckable(true);
  m.export_rejected->setChecked(true);
  m.file->addSeparator();
  m.preferences = m.file->addAction(QString(), this, &MainWindow::preferencesRequested);
  m.preferences->setShortcut(QKeySequence::Preferences);
  m.preferences->setMenuRole(QAction::PreferencesRole);
  m.quit = m.file->addAction(QString(), this, &QWidget::close);
  m.quit->setShortcut(QKeySequence::Quit);

  m.view = menuBar()->addMenu(QString());
  m.view->addActions(actions_->viewActions());
  m.view->addSeparator();
  m.view->addAction(parameters_dock_->toggleViewAction());
  m.view->addAction(key_poses_dock_->toggleViewAction());
  m.view->addAction(skeleton_dock_->toggleViewAction());
  m.view->addAction(primitives_dock_->toggleViewAction());
  key_poses_dock_->toggleViewAction()->setShortcut(Qt::CTRL | Qt::Key_G);
  parameters_dock_->toggleViewAction()->setShortcut(Qt::CTRL | Qt::Key_T);
  m.view->addSeparator();
  m.view->addActions(skeleton_->cameraActions());
  m.playback = menuBar()->addMenu(QString());
  m.playback->addActions(actions_->transportActions());
  m.playback->addSeparator();
  m.playback->addActions(actions_->offsetActions());
  m.playback->addSeparator();
  m.tap_tempo = m.playback->addAction(QString(), this, &MainWindow::tapTempo);
  m.tap_tempo->setObjectName(QStringLiteral("tapTempo"));
  m.tap_tempo->setShortcut(Qt::Key_T);
  m.review = menuBar()->addMenu(QString());
  m.review->addActions(actions_->reviewActions());

  m.analysis = menuBar()->addMenu(QString());
  m.rerun = m.analysis->addAction(QString(), this, &MainWindow::requestAnalysis);
  m.rerun->setShortcut(Qt::Key_F5);
  m.cancel = m.analysis->addAction(QString(), runner_, &AnalysisRunner::cancel);
  m.cancel->setShortcut(Qt::Key_Escape);
  m.estimate_offset = m.analysis->addAction(QString(), this, &MainWindow::estimateOffset);
  m.estimate_offset->setObjectName(QStringLiteral("estimateOffset"));
  m.motion_only = m.analysis->addAction(QString());
  m.motion_only->setCheckable(true);
  connect(m.motion_only, &QAction::toggled, session_,
          [this](bool on) { session_->setMethod(on ? Method::Motion : Method::Music); });
  connect(session_, &ReviewSession::methodChanged, m.motion_only,
          [action = m.motion_only](Method method) {
            const QSignalBlocker quiet(action);
            action->setChecked(method == Method::Motion);
          });

  m.help = menuBar()->addMenu(QString());
  m.keys = m.help->addAction(QString(), this, &MainWindow::showKeyReference);
  m.keys->setShortcut(QKeySequence::HelpContents);
  m.about = m.help->addAction(QString(), this, [this] {
    QMessageBox::about(this, tr("About Keypose Studio"),
                       tr("Keypose Studio finds the key poses of a dance from its music and its "
                          "motion capture (Shiratori, Nakazawa and Ikeuchi)."));
  });

  m.tools = addToolBar(QString());
  m.tools->setObjectName(QStringLiteral("transport"));
  m.tools->addAction(actions_->playAction());
  for (QAction* a : actions_->transportActions())
    if (a->isCheckable() && a != actions_->playAction()) m.tools->addAction(a);
  m.tools->addSeparator();
  m.tools->addWidget(time_readout_);
  m.tools->addSeparator();
  m.tools->addWidget(offset_);
}

void MainWindow::retranslate() {
  Menus& m = *menus_;
  showSessionTitle();
  m.file->setTitle(tr("&File"));
  m.open_music->setText(tr("Open &music..."));
  m.open_motion->setText(tr("Open mo&tion..."));
  m.body_mapping->setText(tr("&Body mapping..."));
  m.body_mapping->setStatusTip(
      tr("Say which markers are the hands, feet, waist, shoulders and head"));
  m.open_session->setText(tr("&Open session..."));
  m.save->setText(tr("&Save session"));
  m.save_as->setText(tr("Save session &as..."));
  m.import_reference->setText(tr("&Import reference..."));
  m.import_reference->setToolTip(
      tr("Load a reference annotation (JSON, CSV, Audacity labels or "
         "ELAN .eaf) to score the key poses against"));
  m.export_menu->setTitle(tr("&Export"));
  for (std::size_t i = 0; i < m.exports.size(); ++i) {
    m.exports[i]->setText(tr(kExportLabels[i].text));
    m.exports[i]->setToolTip(tr(kExportLabels[i].tip));
  }
  m.export_rejected->setText(tr("Include &rejected key poses"));
  m.export_rejected->setToolTip(
      tr("List rejected key poses too, marked as rejected, in CSV, JSON, Audacity and ELAN"));
  m.preferences->setText(tr("&Preferences..."));
  m.quit->setText(tr("&Quit"));
  m.view->setTitle(tr("&View"));
  m.playback->setTitle(tr("&Playback"));
  m.review->setTitle(tr("&Review"));
  m.analysis->setTitle(tr("&Analysis"));
  m.rerun->setText(tr("&Run analysis again"));
  m.cancel->setText(tr("&Cancel analysis"));
  m.estimate_offset->setText(tr("&Estimate offset..."));
  m.tap_tempo->setText(tr("&Tap tempo"));
  m.tap_tempo->setToolTip(
      tr("Tap along with the beat while the music plays (T): after a pause of "
         "two seconds the beats are laid out at the tapped tempo"));
  m.estimate_offset->setToolTip(
      tr("Find the offset and drift that line the dancer's stops up with the music's beats"));
  m.motion_only->setText(tr("&Motion only (baseline)"));
  m.help->setTitle(tr("&Help"));
  m.keys->setText(tr("&Keyboard reference"));
  m.about->setText(tr("&About Keypose Studio"));
  m.tools->setWindowTitle(tr("Transport"));
  parameters_dock_->setWindowTitle(tr("Thresholds"));
  key_poses_dock_->setWindowTitle(tr("Key poses"));
  skeleton_dock_->setWindowTitle(tr("3D view"));
  primitives_dock_->setWindowTitle(tr("Primitives"));
}

void MainWindow::importReferenceDialog() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Import reference"), {},
      tr("References (*.json *.csv *.tsv *.txt *.eaf);;All files (*)"));
  if (!path.isEmpty()) importReference(path);
}

bool MainWindow::importReference(const QString& path) {
  try {
    review_->setReference(import_reference(path.toStdString()));
    return true;
  } catch (const std::exception& e) {
    showError(tr("The reference cannot be imported: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

void MainWindow::showReferenceScore() {
  const AnnotationDocument& document = review_->document();
  // The tuning panel scores both methods against the same reference.
  parameters_->setReference(document.reference ? document.reference->times_s
                                               : std::vector<double>{});
  if (document.reference)
    status_->setReferenceScore(score_against_reference(document));
  else
    status_->setReferenceScore(std::nullopt);
}

void MainWindow::exportDialog(ReviewExport format) {
  TimelinePictureSize picture;
  if (format == ReviewExport::TimelinePng || format == ReviewExport::TimelineSvg ||
      format == ReviewExport::TimelinePdf) {
    TimelinePictureDialog ask(resolved_picture_size(*timeline_, {}),
                              format == ReviewExport::TimelinePng, this);
    if (ask.exec() != QDialog::Accepted) return;
    picture = ask.size();
  }
  QString path;
  if (writes_folder(format)) {
    path = QFileDialog::getExistingDirectory(this, tr("Export clips into"), dialogFolder());
  } else {
    const QString suffix = file_suffix(format);
    const QString name = session_->path().isEmpty()
                             ? QStringLiteral("key-poses")
                             : QFileInfo(session_->path()).completeBaseName();
    const QString folder = dialogFolder();
    path = QFileDialog::getSaveFileName(
        this, tr("Export"), (folder.isEmpty() ? name : folder + "/" + name) + "." + suffix,
        QStringLiteral("*.%1").arg(suffix));
    if (!path.isEmpty() && QFileInfo(path).suffix().isEmpty()) path += "." + suffix;
  }
  if (!path.isEmpty() && exportReview(format, path, picture))
    statusBar()->showMessage(tr("Exported %1").arg(path), 5000);
}

bool MainWindow::exportReview(ReviewExport format, const QString& path,
                              TimelinePictureSize picture) {
  const Session& session = session_->inputs();
  ReviewExportInputs inputs;
  inputs.document = &review_->document();
  inputs.source = {session.music_path, session.motion_path, session.offset_s, session.drift_ppm};
  inputs.clip = snapshot_ ? snapshot_->motion.get() : nullptr;
  inputs.timeline = timeline_;
  inputs.picture = picture;
  inputs.options.include_rejected = menus_->export_rejected->isChecked();
  inputs.title = QFileInfo(session_->path()).completeBaseName().toStdString();
  // The sheet in the interface's language: the translation says which.
  inputs.language = tr("en", "language code of the key pose sheet: en or ja").toStdString();
  try {
    export_review(format, path, inputs);
    return true;
  } catch (const std::exception& e) {
    showError(tr("The export failed: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

void MainWindow::requestAnalysis() {
  if (session_->empty()) return;
  banner_->hide();
  offset_estimate_pending_ = false;  // an edit since: the estimate would be of other inputs
  runner_->request(session_->job());
}

void MainWindow::showSnapshot(std::shared_ptr<const AnalysisSnapshot> snapshot) {
  status_->hideProgress();
  snapshot_ = snapshot;
  if (snapshot->result) {
    {
      // The merge re-marks the key pose lane; its immediate replot would be thrown away at once,
      // as the timeline replots with the whole snapshot next (one full replot, not two).
      const QSignalBlocker no_replot(binding_);
      session_->applyDetection(*snapshot->result);
    }
    parameters_->showResult(*snapshot->result);
  }
  timeline_->setSnapshot(snapshot);
  actions_->setSnapshot(snapshot);
  structure_->setSnapshot(snapshot);
  const bool new_clip = snapshot->motion && snapshot->motion != shown_clip_;
  if (snapshot->motion != shown_clip_ || snapshot->body != shown_body_) {
    shown_clip_ = snapshot->motion;
    shown_body_ = snapshot->body;
    // Without a body the markers are drawn as they are (the raw view), labelled and playing.
    if (shown_clip_) skeleton_->setClip(shown_clip_, shown_body_ ? *shown_body_ : BodyModel());
  }
  bool remapped = false;
  if (shown_clip_ && !session_->mapping() && !snapshot->body_problem.empty() &&
      remembered_for_ != shown_clip_) {
    // A marker set the name tables cannot map, mapped by hand before (another take, another
    // subject name): the motion is analysed again with that mapping.
    remembered_for_ = shown_clip_;
    if (const auto remembered = RememberedMappings().find(*shown_clip_)) {
      session_->setMapping(remembered);
      remapped = true;
    }
  }
  if (remapped)
    banner_->hide();
  else if (!snapshot->body_problem.empty())
    banner_->show(MessageBanner::Kind::Error,
                  tr("The markers are shown as they are, but the motion cannot be analysed: %1. "
                     "Map the markers to the body.")
                      .arg(QString::fromStdString(snapshot->body_problem)),
                  menus_->body_mapping);
  else if (new_clip && snapshot->motion_info && !snapshot->motion_info->notes.empty())
    showMotionFileNotes(*snapshot->motion_info);
  else if (snapshot->result && snapshot->body)
    showMissingRuleInputs(*snapshot->result);
  if (snapshot->result) {
    const BeatTrack& beats = snapshot->result->beats;
    status_->setTempoCandidates(beats.tempo_candidates);
    status_->setTempo(beats.bpm, beats.period_s,
                      QString::fromStdString(snapshot->result->beat_source),
                      tempo_tapped_ && session_->job().tempo_bpm.has_value());
    status_->setBeatCount(int(review_->document().beats().size()));
  }
  status_->setKeyPoseCounts(review_->keyPoseCount(), review_->reviewedCount());
  if (view_pending_) {
    view_pending_ = false;
    restoreViewState();
  }
  emit analysisFinished();
  if (offset_estimate_pending_ && snapshot->result && snapshot->result->offset_estimate) {
    offset_estimate_pending_ = false;
    showOffsetEstimate(*snapshot->result->offset_estimate);
  }
  askMotionImport(*snapshot);
}

void MainWindow::showError(const QString& text) {
  banner_->show(MessageBanner::Kind::Error, text);
}

void MainWindow::showKeyReference() {
  KeyReferenceDialog dialog(this, this);
  dialog.exec();
}

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange && menus_->file) retranslate();
  QMainWindow::changeEvent(event);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  transport_->pause();
  if (!maybeSave()) {
    event->ignore();  // Cancel: the window stays, with everything in it
    return;
  }
  recovery_->windowClosing();
  event->accept();
}

}  // namespace kp::ui
