#include "runner/input_files.h"

#include <QFileInfo>

#include "audio/audio_file.h"
#include "audio/sample_source.h"

namespace kp::ui {

InputFiles::Stamp InputFiles::stamp_of(const QString& path) {
  return {path, QFileInfo(path).lastModified()};
}

std::shared_ptr<const SampleSource> InputFiles::audio(const QString& path) {
  if (path.isEmpty()) return nullptr;
  return open_audio_samples(path.toStdString());
}

QString InputFiles::audioIdentity(const QString& path) {
  if (path.isEmpty()) return {};
  return path + QLatin1Char('\n') + QFileInfo(path).lastModified().toString(Qt::ISODateWithMs);
}

bool InputFiles::sameFile(const QString& identity, const QString& path) {
  return !path.isEmpty() && identity.startsWith(path + QLatin1Char('\n'));
}

namespace {
bool same_options(const MotionLoadOptions& a, const MotionLoadOptions& b) {
  return a.up_axis == b.up_axis && a.units_to_metres == b.units_to_metres &&
         a.frame_rate == b.frame_rate && a.skeleton_path == b.skeleton_path;
}
}  // namespace

std::shared_ptr<const MotionClip> InputFiles::motion(const QString& path,
                                                     const MotionLoadOptions& options) {
  if (path.isEmpty()) {
    motion_stamp_ = {};
    motion_.reset();
    motion_info_.reset();
    return nullptr;
  }
  const Stamp s = stamp_of(path);
  if (motion_ && s == motion_stamp_ && same_options(options, motion_options_)) return motion_;
  motion_.reset();
  motion_info_.reset();
  auto info = std::make_shared<MotionFileInfo>();
  motion_ =
      std::make_shared<const MotionClip>(load_motion(path.toStdString(), options, info.get()));
  motion_info_ = std::move(info);
  motion_stamp_ = s;
  motion_options_ = options;
  return motion_;
}

}  // namespace kp::ui
