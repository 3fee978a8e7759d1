// One capture reader through load_motion (the path the command line and the application take):
// the input is the file. KP_FUZZ_MOTION_NAME names it (its extension chooses the reader):
// fuzz_c3d, fuzz_bvh, fuzz_csv (and fuzz_tsv) build this file with different names.
#include <cmath>

#include "fuzz_input.h"
#include "motion/motion_file.h"

#ifndef KP_FUZZ_MOTION_NAME
#error "KP_FUZZ_MOTION_NAME (e.g. \"in.c3d\") must be defined"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path =
      kp::fuzz::write_input(KP_FUZZ_MOTION_NAME, kp::fuzz::as_text(data, size));
  return kp::fuzz::expect_file_error_only([&] {
    const kp::MotionClip clip = kp::load_motion(path);
    kp::fuzz::require(clip.frame_count > 0, "a clip read without error has frames");
    kp::fuzz::require(clip.has_positions(), "every frame has its points' positions");
    kp::fuzz::require(std::isfinite(clip.frame_rate) && clip.frame_rate > 0,
                      "a clip read without error has a positive frame rate");
  });
}
