#pragma once
// The format readers behind load_motion. Each returns the clip in the FILE's units and axes and
// records in info what the file stated (units, up axis, rate); load_motion then fills in what was
// not stated, applies the caller's overrides and converts to metres, Z-up.
#include <string>

#include "motion/motion_clip.h"
#include "motion/motion_file.h"

namespace kp {

MotionClip read_c3d_raw(const std::string& path, MotionFileInfo& info);
MotionClip read_bvh_raw(const std::string& path, MotionFileInfo& info);
// asf_path empty: CMU naming (143_35.amc -> 143.asf beside it, else the only .asf there).
MotionClip read_asf_amc_raw(const std::string& amc_path, const std::string& asf_path,
                            MotionFileInfo& info);
// Marker tables: CSV, TSV or whitespace text, with "Name_x" / "Name X" / "Name:X" headers.
MotionClip read_marker_table_raw(const std::string& path, MotionFileInfo& info);

}  // namespace kp
