#pragma once
// The File > Open Recent menu: the last files opened (sessions, music, motion), newest first,
// kept in the application's QSettings.
#include <QMenu>
#include <QStringList>

namespace kp::ui {

class RecentFiles : public QMenu {
  Q_OBJECT
public:
  explicit RecentFiles(QWidget* parent = nullptr);
  void add(const QString& path);
  void remove(const QString& path);  // a file that turned out not to open
  QStringList paths() const { return paths_; }
  static constexpr int kMaximum = 10;

signals:
  void openRequested(const QString& path);

protected:
  void changeEvent(QEvent* event) override;

private:
  void rebuild();
  QStringList paths_;
};

}  // namespace kp::ui
