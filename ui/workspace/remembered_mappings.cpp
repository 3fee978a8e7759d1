#include "workspace/remembered_mappings.h"

#include <exception>
#include <memory>

#include <QCryptographicHash>
#include <QSettings>
#include <QVariantMap>

#include <nlohmann/json.hpp>

namespace kp::ui {

namespace {
const QString kKey = QStringLiteral("motion/body_mappings");

std::unique_ptr<QSettings> open(const QString& file) {
  if (file.isEmpty()) return std::make_unique<QSettings>();
  return std::make_unique<QSettings>(file, QSettings::IniFormat);
}

// The marker set's key, hashed: a set of 200 labels is a long key otherwise.
QString key_of(const MotionClip& clip) {
  const std::string key = marker_set_key(clip);
  return QString::fromLatin1(
      QCryptographicHash::hash(QByteArray::fromStdString(key), QCryptographicHash::Sha1).toHex());
}
}  // namespace

RememberedMappings::RememberedMappings(QString settings_file)
    : settings_file_(std::move(settings_file)) {}

std::optional<BodyMapping> RememberedMappings::find(const MotionClip& clip) const {
  const QVariantMap map = open(settings_file_)->value(kKey).toMap();
  const auto it = map.find(key_of(clip));
  if (it == map.end()) return std::nullopt;
  try {
    BodyMapping mapping =
        body_mapping_from_json(nlohmann::json::parse(it->toString().toStdString()));
    // The subject of this file with the remembered labels: the one whose labels they are.
    for (const CaptureSubject& s : capture_subjects(clip)) {
      mapping.subject = s.prefix;
      try {
        body_from_mapping(mapping, clip);
        return mapping;
      } catch (const std::invalid_argument&) {
      }
    }
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

void RememberedMappings::remember(const MotionClip& clip, const BodyMapping& mapping) {
  auto settings = open(settings_file_);
  QVariantMap map = settings->value(kKey).toMap();
  BodyMapping stored = mapping;
  stored.subject.clear();
  map[key_of(clip)] = QString::fromStdString(body_mapping_to_json(stored).dump());
  settings->setValue(kKey, map);
}

}  // namespace kp::ui
