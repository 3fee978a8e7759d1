#include "annotation/motion_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "annotation/annotation_export.h"
#include "common/file_error.h"
#include "motion/bvh_document.h"
#include "motion/c3d_writer.h"

namespace kp {
namespace fs = std::filesystem;
namespace {

int frame_in(const MotionClip& clip, double time_s) {
  const int f = int(std::lround((time_s - clip.start_time_s) * clip.frame_rate));
  return std::clamp(f, 0, std::max(0, clip.frame_count - 1));
}

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

void write_c3d_with_key_poses(const std::string& path, const MotionClip& clip,
                              const AnnotationDocument& document) {
  MotionClip out = clip;
  for (const KeyPose& k : document.key_poses())
    if (k.active())
      out.events.push_back({kKeyPoseEventLabel, "General", k.time_s - clip.start_time_s});
  if (out.events.size() > 255)
    throw FileError(
        path, "EVENT",
        "C3D holds at most 255 events; this clip would need " + std::to_string(out.events.size()));
  write_c3d(path, out);
}

MotionClip cut_clip(const MotionClip& clip, int first_frame, int last_frame) {
  first_frame = std::clamp(first_frame, 0, std::max(0, clip.frame_count - 1));
  last_frame = std::clamp(last_frame, first_frame, std::max(0, clip.frame_count - 1));
  MotionClip out = clip.without_positions();  // not a copy of the whole capture per cut
  out.frame_count = clip.frame_count > 0 ? last_frame - first_frame + 1 : 0;
  out.start_time_s = 0.0;
  out.first_frame = clip.first_frame + first_frame;  // the source's own frame numbers
  out.xyz.resize(std::size_t(out.frame_count) * std::size_t(clip.point_count()) * 3);
  if (out.frame_count > 0 && clip.has_positions())
    clip.read_frames(first_frame, out.frame_count, 0, clip.point_count(), out.xyz.data());
  // Events are counted from the clip's first frame; keep those inside the cut, re-timed.
  const double from = first_frame / clip.frame_rate, to = last_frame / clip.frame_rate;
  for (MotionEvent e : clip.events) {
    if (e.time_s < from - 1e-9 || e.time_s > to + 1e-9) continue;
    e.time_s -= from;
    out.events.push_back(std::move(e));
  }
  return out;
}

std::vector<std::string> write_primitive_clips(const std::string& directory,
                                               const std::string& motion_path,
                                               const MotionClip& clip,
                                               const AnnotationDocument& document) {
  if (!(clip.frame_rate > 0) || clip.frame_count <= 0)
    throw FileError(motion_path, "", "no frames to cut into motion primitives");
  std::error_code ec;
  fs::create_directories(fs::path(directory), ec);
  if (ec) throw FileError(directory, "", "cannot create the folder: " + ec.message());
  const bool bvh = lower_extension(motion_path) == ".bvh";
  std::optional<BvhDocument> source;
  if (bvh) source = read_bvh_document(motion_path);
  const std::string stem = fs::path(motion_path).stem().string();
  std::vector<std::string> written;
  for (const Primitive& p : motion_primitives(document)) {
    const int first = frame_in(clip, p.start_s), last = frame_in(clip, p.end_s);
    char number[16];
    std::snprintf(number, sizeof number, "%02d", p.index + 1);
    const std::string name = stem + "_primitive_" + number + "_" + format_decimal(p.start_s, 3) +
                             "-" + format_decimal(p.end_s, 3) + (bvh ? ".bvh" : ".c3d");
    const std::string path = (fs::path(directory) / name).string();
    if (bvh)
      write_bvh_document(path, *source, first, last - first + 1);
    else
      write_c3d(path, cut_clip(clip, first, last));
    written.push_back(path);
  }
  return written;
}

}  // namespace kp
