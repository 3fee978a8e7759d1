#pragma once
// Snapping for drags on the timeline (docs/architecture.md: snap to beats and subdivisions, other
// key poses and frames, with a visible guide line; Shift disables). The caller converts its pixel
// tolerance to seconds at the current zoom and passes whether Shift is held; the answer says where
// to put the item and what it snapped to, so the timeline can draw the guide line at target.time_s.
//
// Order: the nearest beat, subdivision or other key pose within the tolerance wins (beats win a
// tie, then key poses, then subdivisions); only when none is in reach does the time snap to the
// nearest motion frame (frames are too dense to compete with the musical targets).
#include "annotation/annotation_document.h"

namespace kp::ui {

enum class SnapKind { None, Beat, Subdivision, KeyPose, Frame };

struct SnapTarget {
  double time_s = 0.0;
  SnapKind kind = SnapKind::None;
  int id = 0;           // the beat's or key pose's id (Beat, KeyPose); 0 otherwise
  int subdivision = 0;  // Subdivision: which part of the beat (1..n-1 of n)
  bool snapped() const { return kind != SnapKind::None; }
};

struct SnapOptions {
  bool beats = true;
  int subdivisions = 0;  // 0 or 1: none; 2, 3, 4: halves, thirds, quarters of each beat interval
  bool key_poses = true;
  bool frames = true;
};

class SnapModel {
public:
  explicit SnapModel(const AnnotationDocument* document = nullptr) : document_(document) {}
  void setDocument(const AnnotationDocument* document) { document_ = document; }
  void setOptions(const SnapOptions& options) { options_ = options; }
  const SnapOptions& options() const { return options_; }

  // time_s: where the pointer puts the item; tolerance_s: the pixel tolerance in seconds;
  // free_move: Shift held (no snapping at all). exclude_*: the item being dragged, which must not
  // snap to itself.
  SnapTarget snap(double time_s, double tolerance_s, bool free_move, int exclude_key_pose_id = 0,
                  int exclude_beat_id = 0) const;

private:
  const AnnotationDocument* document_ = nullptr;
  SnapOptions options_;
};

}  // namespace kp::ui
