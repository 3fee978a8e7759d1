#include "tuning/user_presets.h"

#include <exception>
#include <memory>

#include <QSettings>
#include <QVariantMap>

namespace kp::ui {

namespace {
const QString kKey = QStringLiteral("tuning/user_presets");

std::unique_ptr<QSettings> open(const QString& file) {
  if (file.isEmpty()) return std::make_unique<QSettings>();
  return std::make_unique<QSettings>(file, QSettings::IniFormat);
}
}  // namespace

UserPresets::UserPresets(QString settings_file) : settings_file_(std::move(settings_file)) {}

QStringList UserPresets::names() const {
  QStringList list = open(settings_file_)->value(kKey).toMap().keys();
  list.sort(Qt::CaseInsensitive);
  return list;
}

std::optional<Parameters> UserPresets::load(const QString& name) const {
  const QVariantMap map = open(settings_file_)->value(kKey).toMap();
  const auto it = map.find(name);
  if (it == map.end()) return std::nullopt;
  try {
    return Parameters::from_json(nlohmann::json::parse(it->toString().toStdString()));
  } catch (const std::exception&) {
    return std::nullopt;  // edited by hand or from another version: not offered as valid
  }
}

void UserPresets::save(const QString& name, const Parameters& parameters) {
  auto settings = open(settings_file_);
  QVariantMap map = settings->value(kKey).toMap();
  map.insert(name, QString::fromStdString(parameters.to_json().dump()));
  settings->setValue(kKey, map);
}

void UserPresets::remove(const QString& name) {
  auto settings = open(settings_file_);
  QVariantMap map = settings->value(kKey).toMap();
  map.remove(name);
  settings->setValue(kKey, map);
}

}  // namespace kp::ui
