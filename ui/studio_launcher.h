#pragma once
// Parses keypose-studio's command line, sets the language, opens the main window and, with
// --screenshot, saves a picture of it once the first analysis has finished, then exits.
class QApplication;

namespace kp::ui {

int run_studio(QApplication& app);

}  // namespace kp::ui
