// `keypose-studio`: the desktop application. All the work is in keypose_ui.
#include <QApplication>

#include "studio_launcher.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  return kp::ui::run_studio(app);
}
