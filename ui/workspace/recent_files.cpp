#include "workspace/recent_files.h"

#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QSettings>

namespace kp::ui {

namespace {
const QString kKey = QStringLiteral("recentFiles");
}

RecentFiles::RecentFiles(QWidget* parent) : QMenu(parent) {
  paths_ = QSettings().value(kKey).toStringList();
  rebuild();
}

void RecentFiles::add(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  paths_.removeAll(absolute);
  paths_.prepend(absolute);
  while (paths_.size() > kMaximum) paths_.removeLast();
  QSettings().setValue(kKey, paths_);
  rebuild();
}

void RecentFiles::remove(const QString& path) {
  if (paths_.removeAll(QFileInfo(path).absoluteFilePath()) == 0) return;
  QSettings().setValue(kKey, paths_);
  rebuild();
}

void RecentFiles::rebuild() {
  clear();
  setTitle(tr("Open &Recent"));
  for (const QString& p : paths_) {
    QAction* a = addAction(QFileInfo(p).fileName());
    a->setToolTip(QDir::toNativeSeparators(p));
    a->setStatusTip(QDir::toNativeSeparators(p));
    connect(a, &QAction::triggered, this, [this, p] { emit openRequested(p); });
  }
  setEnabled(!paths_.isEmpty());
}

void RecentFiles::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) rebuild();
  QMenu::changeEvent(event);
}

}  // namespace kp::ui
