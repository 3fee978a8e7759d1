#pragma once
// The interface choices remembered between runs (File > Preferences): the language and the size
// of the interface text, kept in QSettings. The command line's --lang wins for its run and is
// not remembered; a value edited by hand into something invalid is ignored.
#include <optional>

#include <QString>

namespace kp::ui {

class InterfacePreferences {
public:
  // The text sizes offered, in percent of the system's normal size.
  static constexpr int kMinTextPercent = 50, kMaxTextPercent = 300;

  // Empty `settings_file`: the application's settings; otherwise that INI file (tests).
  explicit InterfacePreferences(QString settings_file = {});

  std::optional<QString> language() const;  // "en" or "ja"; none when never chosen
  void setLanguage(const QString& code);
  std::optional<int> textPercent() const;  // none when never chosen
  void setTextPercent(int percent);

  // The language to start in: the command line's (empty: not given), else the one chosen last,
  // else the system locale's.
  QString startLanguage(const QString& command_line) const;
  // The text size to start with, in percent (100 when never chosen).
  int startTextPercent() const { return textPercent().value_or(100); }

private:
  QString settings_file_;
};

}  // namespace kp::ui
