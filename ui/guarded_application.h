#pragma once
// The application object of keypose-studio: a QApplication whose event dispatch catches what a
// slot or event handler lets escape. An exception that reaches Qt's event loop ends the program
// (std::terminate), taking the user's unsaved work with it; here it becomes an error in the main
// window's banner instead, and the program goes on. The slots that read or write files catch
// their own errors and say what failed; this is the net under everything else.
#include <QApplication>

namespace kp::ui {

class GuardedApplication : public QApplication {
  Q_OBJECT
public:
  GuardedApplication(int& argc, char** argv);
  bool notify(QObject* receiver, QEvent* event) override;

  // What was caught last ("" = nothing yet), for tests.
  QString lastCaught() const { return last_caught_; }

signals:
  void exceptionCaught(const QString& message);

private:
  void report(const QString& message);
  QString last_caught_;
};

}  // namespace kp::ui
