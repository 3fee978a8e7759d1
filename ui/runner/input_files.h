#pragma once
// The performance's files as the worker thread loads them. The motion is read once and kept while
// its path and modification time stay the same (the views draw it). The decoded music is not
// kept here (106 MB for 10 minutes): the analysis decodes it only when its audio stage runs
// (AudioSource) and keeps none of it; audioIdentity() tells whether it is still the same file.
// Worker thread only.
#include <memory>

#include <QDateTime>
#include <QString>

#include "audio/sample_source.h"
#include "motion/motion_clip.h"
#include "motion/motion_file.h"

namespace kp::ui {

class InputFiles {
public:
  // Null for an empty path. Throws FileError when the file cannot be read.
  static std::shared_ptr<const SampleSource> audio(const QString& path);
  // The file's path and modification time; empty for an empty path.
  static QString audioIdentity(const QString& path);
  // Whether an audioIdentity() was made for `path`.
  static bool sameFile(const QString& identity, const QString& path);
  std::shared_ptr<const MotionClip> motion(const QString& path, const MotionLoadOptions& options);
  // What the loader found in the motion file last loaded (up axis, units, rate: stated or guessed).
  std::shared_ptr<const MotionFileInfo> motionInfo() const { return motion_info_; }

private:
  struct Stamp {
    QString path;
    QDateTime modified;
    bool operator==(const Stamp&) const = default;
  };
  static Stamp stamp_of(const QString& path);

  Stamp motion_stamp_;
  MotionLoadOptions motion_options_;
  std::shared_ptr<const MotionClip> motion_;
  std::shared_ptr<const MotionFileInfo> motion_info_;
};

}  // namespace kp::ui
