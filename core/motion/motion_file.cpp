// load_motion: choose the reader by extension, complete what the file did not state (up axis and
// units guessed from the body's extent), apply the caller's overrides, convert to metres, Z-up.
#include "motion/motion_file.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

#include "common/file_error.h"
#include "motion/bvh_document.h"
#include "motion/motion_readers.h"
#include "motion/world_axes.h"

namespace kp {

namespace {

std::string lower_extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Median over (up to 200 evenly spaced) frames of the points' extent along each axis.
std::array<double, 3> median_extent(const MotionClip& clip) {
  std::array<std::vector<double>, 3> extents;
  const int step = std::max(1, clip.frame_count / 200);
  for (int f = 0; f < clip.frame_count; f += step) {
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int p = 0; p < clip.point_count(); ++p) {
      if (!clip.valid(f, p)) continue;
      const Eigen::Vector3f v = clip.position(f, p);
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v[a]), hi[a] = std::max(hi[a], v[a]);
    }
    if (hi[0] < lo[0]) continue;
    for (int a = 0; a < 3; ++a) extents[std::size_t(a)].push_back(double(hi[a] - lo[a]));
  }
  std::array<double, 3> out = {0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    auto& e = extents[std::size_t(a)];
    if (e.empty()) continue;
    std::nth_element(e.begin(), e.begin() + long(e.size() / 2), e.end());
    out[std::size_t(a)] = e[e.size() / 2];
  }
  return out;
}

// A standing person is ~1.5-1.9 m tall; the vertical extent in file units says the unit.
void guess_units(double height, MotionFileInfo& info) {
  if (height > 300) info.units_to_metres = 0.001, info.units_label = std::string("mm");
  else if (height > 20) info.units_to_metres = 0.01, info.units_label = std::string("cm");
  else info.units_to_metres = 1.0, info.units_label = std::string("m");
}

}  // namespace

const std::vector<std::string>& motion_file_extensions() {
  static const std::vector<std::string> extensions = {".c3d", ".bvh", ".amc", ".csv", ".tsv", ".txt"};
  return extensions;
}

MotionClip read_bvh_raw(const std::string& path, MotionFileInfo& info) {
  info.format = "bvh";
  const BvhDocument doc = read_bvh_document(path);
  BvhToClipOptions raw;
  raw.up_axis = 'z';  // no rotation: load_motion converts once the up axis is known
  MotionClip clip = bvh_to_clip(doc, raw);
  info.frame_rate = clip.frame_rate;
  info.frame_rate_stated = true;
  info.up_axis.assign(1, 'y');  // the BVH convention, not a statement of this file
  return clip;
}

MotionClip load_motion(const std::string& path, const MotionLoadOptions& options,
                       MotionFileInfo* info_out) {
  MotionFileInfo info;
  const std::string ext = lower_extension(path);
  MotionClip clip;
  if (ext == ".c3d") clip = read_c3d_raw(path, info);
  else if (ext == ".bvh") clip = read_bvh_raw(path, info);
  else if (ext == ".amc") clip = read_asf_amc_raw(path, options.skeleton_path, info);
  else if (ext == ".csv" || ext == ".tsv" || ext == ".txt") clip = read_marker_table_raw(path, info);
  else {
    std::string reason = "unknown motion file type \"";
    reason.append(ext).append("\" (expected .c3d, .bvh, .amc, .csv, .tsv or .txt)");
    throw FileError(path, "", reason);
  }
  clip.source_path = path;
  if (clip.frame_count <= 0 || clip.point_count() == 0)
    throw FileError(path, "", "the file has no frames or no points");

  if (options.frame_rate) {
    if (!(*options.frame_rate > 0) || *options.frame_rate > 1e6)
      throw FileError(path, "", "the frame rate given must be a positive number");
    info.frame_rate = *options.frame_rate;
    info.frame_rate_overridden = true;
  }
  if (!(info.frame_rate > 0))
    throw FileError(path, "", "the file does not state its frame rate; please give one");
  clip.frame_rate = info.frame_rate;

  const std::array<double, 3> extent = median_extent(clip);
  // The body is taller than it is wide or deep: the axis of the largest extent is up.
  const int tallest = int(std::max_element(extent.begin(), extent.end()) - extent.begin());
  if (options.up_axis) {
    if (*options.up_axis != "x" && *options.up_axis != "y" && *options.up_axis != "z")
      throw FileError(path, "", "the up axis must be \"x\", \"y\" or \"z\"");
    info.up_axis = *options.up_axis;
    info.up_axis_overridden = true;
  } else if (extent[std::size_t(tallest)] > 0) {
    const int current = info.up_axis[0] - 'x';
    if (!info.up_axis_stated) {
      info.up_axis.assign(1, char('x' + tallest));
    } else if (current != tallest && extent[std::size_t(current)] < 0.6 * extent[std::size_t(tallest)]) {
      info.notes.push_back("the file says " + info.up_axis + " is up, but the body extends along " +
                           std::string(1, char('x' + tallest)) + "; " +
                           std::string(1, char('x' + tallest)) + " is used");
      info.up_axis.assign(1, char('x' + tallest));
      info.up_axis_stated = false;
    }
  }
  if (options.units_to_metres) {
    if (!(*options.units_to_metres > 0) || !std::isfinite(*options.units_to_metres))
      throw FileError(path, "", "the unit scale must be a positive number");
    info.units_to_metres = *options.units_to_metres;
    info.units_label = std::string("custom");
    info.units_overridden = true;
  } else if (!info.units_stated) {
    guess_units(extent[std::size_t(info.up_axis[0] - 'x')], info);
  }
  to_world_axes(clip.xyz, info.up_axis[0], info.units_to_metres);
  if (info_out) *info_out = std::move(info);
  return clip;
}

}  // namespace kp
