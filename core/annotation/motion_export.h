#pragma once
// Exports that carry the motion itself: the capture as C3D with the key poses in its EVENT group
// (label "Keypose", context "General", beside the events it already had), and one clip per motion
// primitive (the segment between two consecutive active key poses): BVH cut losslessly from the
// original when the capture is a BVH file, C3D otherwise.
#include <string>
#include <vector>

#include "annotation/annotation_document.h"
#include "motion/motion_clip.h"

namespace kp {

inline constexpr const char* kKeyPoseEventLabel = "Keypose";

// The clip with one event per active key pose added (C3D event times count from the first
// frame). The C3D EVENT group holds at most 255 events: a FileError says so rather than dropping
// any silently.
void write_c3d_with_key_poses(const std::string& path, const MotionClip& clip,
                              const AnnotationDocument& document);

// Frames [first, last] of the clip (events inside the range kept, re-timed to the new start).
MotionClip cut_clip(const MotionClip& clip, int first_frame, int last_frame);

// One file per primitive in `directory` (created if needed), named
// "<motion stem>_primitive_<NN>_<start>-<end>.<bvh|c3d>"; returns the paths written.
// `clip` is the loaded motion_path (used for C3D output and frame numbers).
std::vector<std::string> write_primitive_clips(const std::string& directory,
                                               const std::string& motion_path,
                                               const MotionClip& clip,
                                               const AnnotationDocument& document);

}  // namespace kp
