#pragma once
// The body mapping dialog (docs/body-mapping.md): which subject is analysed, and for each landmark
// the method needs (hands, feet, waist, shoulders, head) one marker or several whose centroid is
// used. Opens pre-filled with the given mapping or else the suggestion (name tables, then
// geometry); the 3D view beside the lists shows the clip's markers and rings the selected
// landmark's markers; the line under the lists says what is still missing and which speed curves
// that costs, and OK stays off while no curve at all could be measured. Save / Load read and write
// the documented JSON file.
#include <memory>
#include <optional>

#include <QDialog>

#include "motion/body_mapping.h"
#include "motion/motion_clip.h"

class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace kp::ui {

class SkeletonView;

class BodyMappingDialog : public QDialog {
  Q_OBJECT
public:
  BodyMappingDialog(std::shared_ptr<const MotionClip> clip,
                    const std::optional<BodyMapping>& current, QWidget* parent = nullptr);

  BodyMapping mapping() const { return mapping_; }
  void setMapping(const BodyMapping& mapping);

  // The pieces, for tests and accessibility.
  QComboBox* subjectBox() const { return subjects_; }
  QListWidget* landmarkList() const { return landmarks_; }
  QListWidget* markerList() const { return markers_; }
  SkeletonView* view() const { return view_; }
  QString validationText() const;
  bool canAccept() const;

  // Saves / loads the mapping as a JSON file; false (and a message in the dialog) on failure.
  bool saveTo(const QString& path);
  bool loadFrom(const QString& path);

private:
  void fillMarkers();
  void showLandmark();
  void markerToggled();
  void subjectChosen();
  void suggest();
  void validate();
  Landmark currentLandmark() const;

  std::shared_ptr<const MotionClip> clip_;
  BodyMapping mapping_;
  QComboBox* subjects_;
  QListWidget* landmarks_;
  QListWidget* markers_;
  SkeletonView* view_;
  QLabel* validation_;
  QPushButton* ok_ = nullptr;
  bool filling_ = false;
};

}  // namespace kp::ui
