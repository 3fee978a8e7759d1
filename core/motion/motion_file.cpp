// load_motion: choose the reader by extension, complete what the file did not state (up axis and
// units guessed from the body's extent), apply the caller's overrides, convert to metres, Z-up.
#include "motion/motion_file.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>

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

struct BodyExtent {
  std::array<double, 3> spread = {0, 0, 0};  // median over frames of the interquartile range
  std::array<double, 3> range = {0, 0, 0};   // median over frames of max - min
};

// Over (up to 200 evenly spaced) frames. The per-frame range (max - min) decides the up axis and
// the units; its median over frames ignores moments when the body lies, turns or reaches out.
// (The interquartile range is kept for diagnostics: it fails on skeletons with many finger
// joints, which crowd the hands' height.)
BodyExtent body_extent(const MotionClip& clip) {
  std::array<std::vector<double>, 3> spreads, ranges;
  std::vector<float> values;
  const int step = std::max(1, clip.frame_count / 200);
  for (int f = 0; f < clip.frame_count; f += step) {
    for (int a = 0; a < 3; ++a) {
      values.clear();
      for (int p = 0; p < clip.point_count(); ++p)
        if (clip.valid(f, p)) values.push_back(clip.position(f, p)[a]);
      if (values.size() < 2) break;
      std::sort(values.begin(), values.end());
      const std::size_t n = values.size();
      spreads[std::size_t(a)].push_back(double(values[(3 * n) / 4] - values[n / 4]));
      ranges[std::size_t(a)].push_back(double(values.back() - values.front()));
    }
  }
  auto median = [](std::vector<double>& v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  BodyExtent e;
  for (std::size_t a = 0; a < 3; ++a)
    e.spread[a] = median(spreads[a]), e.range[a] = median(ranges[a]);
  return e;
}

// A standing person is ~1.5-1.9 m tall; the vertical extent in file units says the unit.
void guess_units(double height, MotionFileInfo& info) {
  if (height > 300)
    info.units_to_metres = 0.001, info.units_label = std::string("mm");
  else if (height > 20)
    info.units_to_metres = 0.01, info.units_label = std::string("cm");
  else
    info.units_to_metres = 1.0, info.units_label = std::string("m");
}

}  // namespace

const std::vector<std::string>& motion_file_extensions() {
  static const std::vector<std::string> extensions = {".c3d", ".bvh", ".amc",
                                                      ".csv", ".tsv", ".txt"};
  return extensions;
}

MotionClip read_bvh_raw(const std::string& path, MotionFileInfo& info) {
  info.format = "bvh";
  const BvhDocument doc = read_bvh_document(path);
  BvhToClipOptions raw;
  raw.up_axis = 'z';  // no rotation: load_motion converts once the up axis is known
  MotionClip clip = bvh_to_clip(doc, raw);
  // Frame Time is printed to a few digits (0.008333): 120.005 fps is 120 fps.
  const double rate = clip.frame_rate, nearest = std::round(rate);
  info.frame_rate = std::fabs(rate - nearest) < 5e-4 * rate ? nearest : rate;
  info.frame_rate_stated = true;
  info.up_axis.assign(1, 'y');  // the BVH convention, not a statement of this file
  return clip;
}

MotionClip load_motion(const std::string& path, const MotionLoadOptions& options,
                       MotionFileInfo* info_out) {
  MotionFileInfo info;
  const std::string ext = lower_extension(path);
  MotionClip clip;
  if (ext == ".c3d")
    clip = read_c3d_raw(path, info);
  else if (ext == ".bvh")
    clip = read_bvh_raw(path, info);
  else if (ext == ".amc")
    clip = read_asf_amc_raw(path, options.skeleton_path, info);
  else if (ext == ".csv" || ext == ".tsv" || ext == ".txt")
    clip = read_marker_table_raw(path, info);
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
  if (!(clip.duration_s() <= kMaxCaptureSeconds)) {
    char why[160];
    std::snprintf(why, sizeof why,
                  "%d frames at %g Hz would last %.3g hours, longer than the 48 hours accepted; "
                  "is the frame rate right?",
                  clip.frame_count, clip.frame_rate, clip.duration_s() / 3600.0);
    throw FileError(path, "", why);
  }
  if (!(std::abs(clip.start_time_s) <= kMaxCaptureSeconds))
    throw FileError(path, "", "the first frame's time lies more than 48 hours from zero");

  const BodyExtent body = body_extent(clip);
  const std::array<double, 3>& extent = body.range;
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
    } else if (current != tallest &&
               extent[std::size_t(current)] < 0.6 * extent[std::size_t(tallest)]) {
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
    guess_units(body.range[std::size_t(info.up_axis[0] - 'x')], info);
  }
  to_world_axes(clip.xyz, info.up_axis[0], info.units_to_metres);
  clip.pack();  // complete: half the memory from here on (motion/packed_points.h)
  if (info_out) *info_out = std::move(info);
  return clip;
}

}  // namespace kp
