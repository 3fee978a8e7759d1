// `keypose-studio`: the desktop application. All the work is in keypose_ui. The command line is
// parsed before the QApplication exists, so --help and --version need no display.
#include <QFile>

#include "guarded_application.h"
#include "studio_launcher.h"

int main(int argc, char** argv) {
  QStringList arguments;
  for (int i = 0; i < argc; ++i) arguments << QFile::decodeName(argv[i]);
  kp::ui::StudioArguments parsed;
  if (const auto done = kp::ui::parse_studio_arguments(arguments, parsed)) return *done;
  // Exceptions that escape a slot show in the window instead of ending the program.
  kp::ui::GuardedApplication app(argc, argv);
  return kp::ui::run_studio(app, parsed);
}
