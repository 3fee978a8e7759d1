#include "guarded_application.h"

#include <cstdio>
#include <exception>
#include <new>

#include "common/path_json.h"
#include "main_window.h"
#include "workspace/message_banner.h"

namespace kp::ui {

GuardedApplication::GuardedApplication(int& argc, char** argv) : QApplication(argc, argv) {}

bool GuardedApplication::notify(QObject* receiver, QEvent* event) {
  try {
    return QApplication::notify(receiver, event);
  } catch (const std::bad_alloc&) {
    report(tr("Out of memory: the last action could not be completed."));
  } catch (const std::exception& e) {
    report(tr("Unexpected error: %1").arg(QString::fromStdString(readable_text(e.what()))));
  } catch (...) {
    report(tr("Unexpected error."));
  }
  return false;
}

void GuardedApplication::report(const QString& message) {
  last_caught_ = message;
  std::fprintf(stderr, "keypose-studio: %s\n", qPrintable(message));
  // Every workspace window shows it: the user sees that the last action did not happen.
  for (QWidget* w : topLevelWidgets())
    if (auto* window = qobject_cast<MainWindow*>(w))
      window->banner()->show(MessageBanner::Kind::Error, message);
  emit exceptionCaught(message);
}

}  // namespace kp::ui
