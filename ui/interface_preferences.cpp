#include "interface_preferences.h"

#include <memory>

#include <QSettings>

#include "language.h"

namespace kp::ui {

namespace {
const QString kLanguage = QStringLiteral("interface/language");
const QString kTextPercent = QStringLiteral("interface/text_percent");

std::unique_ptr<QSettings> open(const QString& file) {
  if (file.isEmpty()) return std::make_unique<QSettings>();
  return std::make_unique<QSettings>(file, QSettings::IniFormat);
}
}  // namespace

InterfacePreferences::InterfacePreferences(QString settings_file)
    : settings_file_(std::move(settings_file)) {}

std::optional<QString> InterfacePreferences::language() const {
  const QString code = open(settings_file_)->value(kLanguage).toString();
  if (code == QLatin1String("en") || code == QLatin1String("ja")) return code;
  return std::nullopt;
}

void InterfacePreferences::setLanguage(const QString& code) {
  open(settings_file_)->setValue(kLanguage, code);
}

std::optional<int> InterfacePreferences::textPercent() const {
  bool ok = false;
  const int percent = open(settings_file_)->value(kTextPercent).toInt(&ok);
  if (!ok || percent < kMinTextPercent || percent > kMaxTextPercent) return std::nullopt;
  return percent;
}

void InterfacePreferences::setTextPercent(int percent) {
  open(settings_file_)->setValue(kTextPercent, percent);
}

QString InterfacePreferences::startLanguage(const QString& command_line) const {
  if (!command_line.isEmpty()) return command_line;
  return language().value_or(Language::system_default());
}

}  // namespace kp::ui
