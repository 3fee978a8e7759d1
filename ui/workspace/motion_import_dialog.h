#pragma once
// Asked when a motion file leaves its up axis, units or frame rate unclear: shows what the loader
// found or guessed, lets the user correct it, and previews the first frame with the choice applied
// (a front view with a one-metre grid and the figure's height), so a dancer lying on the floor or
// ten metres tall is seen before any analysis runs.
#include <memory>

#include <QDialog>

#include "motion/motion_clip.h"
#include "motion/motion_file.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace kp::ui {

class MotionPreview;

class MotionImportDialog : public QDialog {
  Q_OBJECT
public:
  MotionImportDialog(std::shared_ptr<const MotionClip> clip, const MotionFileInfo& info,
                     QWidget* parent = nullptr);

  // What to load the file with (each field set, so the loader stops guessing).
  MotionLoadOptions options() const;
  // Whether a MotionFileInfo leaves anything unclear enough to ask.
  static bool needsAsking(const MotionFileInfo& info);

signals:
  // The "Body mapping..." button: which markers are the hands, feet, waist, shoulders, head.
  void bodyMappingRequested();

private:
  void updatePreview();

  std::shared_ptr<const MotionClip> clip_;
  MotionFileInfo info_;
  QComboBox* up_axis_;
  QComboBox* units_;
  QDoubleSpinBox* rate_;
  QLabel* found_;
  MotionPreview* preview_;
};

}  // namespace kp::ui
