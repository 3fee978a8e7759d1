#include "workspace/file_kinds.h"

#include <QFileInfo>

#include "audio/audio_file.h"
#include "motion/motion_file.h"

namespace kp::ui {

QStringList music_patterns() {
  QStringList out;
  for (const std::string& ext : kp::music_file_extensions())
    out << QStringLiteral("*") + QString::fromStdString(ext);
  return out;
}

QStringList motion_patterns() {
  QStringList out;
  for (const std::string& ext : kp::motion_file_extensions())
    out << QStringLiteral("*") + QString::fromStdString(ext);
  return out;
}

FileKind file_kind(const QString& path) {
  const QString pattern = QStringLiteral("*.") + QFileInfo(path).suffix().toLower();
  if (pattern == QLatin1String("*.json")) return FileKind::Session;
  if (music_patterns().contains(pattern)) return FileKind::Music;
  if (motion_patterns().contains(pattern)) return FileKind::Motion;
  return FileKind::Unknown;
}

}  // namespace kp::ui
