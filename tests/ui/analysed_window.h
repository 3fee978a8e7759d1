#pragma once
// A workspace window for tests, on a synthetic performance: no dialogs, autosaves into the test's
// own folder (never the user's), music and motion opened and the first analysis finished.
#include <QAction>
#include <QSignalSpy>
#include <QString>

#include "main_window.h"
#include "synthetic_performance.h"
#include "workspace/session_recovery.h"

// False when the analysis did not finish within timeout_ms.
inline bool open_analysed(kp::ui::MainWindow& window, const SyntheticPerformance& performance,
                          const QString& recovery_dir, int timeout_ms = 180000) {
  window.setProperty("noDialogs", true);
  window.recovery()->autosave()->setRecoveryDirectory(recovery_dir);
  QSignalSpy finished(&window, &kp::ui::MainWindow::analysisFinished);
  window.openFromCommandLine({}, performance.music, performance.motion);
  return finished.wait(timeout_ms);
}

// The window's action on that key (the documented keys are actions, in the window or its
// menus), or null.
inline QAction* action_with(QWidget* window, const QKeySequence& key) {
  for (QAction* a : window->actions())
    if (a->shortcuts().contains(key)) return a;
  for (QAction* a : window->findChildren<QAction*>())
    if (a->shortcuts().contains(key)) return a;
  return nullptr;
}
