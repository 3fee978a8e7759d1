#pragma once
// keypose-studio's command line: parsed before any window exists (so --help and --version work
// with no display), then the language, the main window, the files it names (each by its kind:
// music, motion, session) and, with --screenshot, a picture of the window once analysed.
#include <optional>

#include <QString>
#include <QStringList>

class QApplication;

namespace kp::ui {

class MainWindow;

struct StudioArguments {
  QStringList files;  // positional: music, motion or session files, opened by their kind
  QString audio, motion;
  QString lang;        // empty: the preference
  QString screenshot;  // empty: no screenshot
};

// `arguments` as in argv (the program's name first). Returns the exit status when the run ends
// here: 0 after printing --help or --version on stdout, 2 after one line on stderr for bad
// arguments; nullopt when the application should start with `parsed`.
std::optional<int> parse_studio_arguments(const QStringList& arguments, StudioArguments& parsed);

// --audio, --motion, then each file by its kind (MainWindow::openFile).
void open_studio_files(MainWindow& window, const StudioArguments& arguments);

int run_studio(QApplication& app, const StudioArguments& arguments);

}  // namespace kp::ui
