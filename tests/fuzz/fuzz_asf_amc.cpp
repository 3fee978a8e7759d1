// ASF and AMC: the fuzzed file is the skeleton (KP_FUZZ_ASF) or the motion (KP_FUZZ_AMC); the
// other one is a small valid file, so that the reader gets past it to the fuzzed one.
#include "fuzz_input.h"
#include "motion/motion_file.h"

namespace {

constexpr const char* kSkeleton =
    ":version 1.10\n:name fuzz\n:units\n  mass 1.0\n  length 0.45\n  angle deg\n"
    ":documentation\n  a small skeleton for fuzzing\n"
    ":root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n  position 0 0 0\n  orientation 0 0 0\n"
    ":bonedata\n"
    "  begin\n    id 1\n    name lhipjoint\n    direction 0.6 -0.7 0.3\n    length 2.4\n"
    "    axis 0 0 0 XYZ\n  end\n"
    "  begin\n    id 2\n    name lfemur\n    direction 0.3 -0.9 0\n    length 7.1\n"
    "    axis 0 0 20 XYZ\n    dof rx ry rz\n    limits (-160.0 20.0)\n (-70.0 70.0)\n"
    " (-60.0 70.0)\n  end\n"
    "  begin\n    id 3\n    name lowerback\n    direction 0 1 0\n    length 2.0\n"
    "    axis 0 0 0 XYZ\n    dof rx ry rz\n  end\n"
    ":hierarchy\n  begin\n    root lhipjoint lowerback\n    lhipjoint lfemur\n  end\n";

constexpr const char* kMotion =
    "#!OML:ASF fuzz.asf\n:FULLY-SPECIFIED\n:DEGREES\n"
    "1\nroot 0 10 0 0 0 0\nlfemur 10 0 0\nlowerback 0 0 5\n"
    "2\nroot 0 10 1 0 5 0\nlfemur 20 0 0\nlowerback 0 0 10\n"
    "3\nroot 0 10 2 0 10 0\nlfemur 30 5 0\nlowerback 0 5 10\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string_view input = kp::fuzz::as_text(data, size);
#if defined(KP_FUZZ_ASF)
  const std::string asf = kp::fuzz::write_input("fuzz.asf", input);
  const std::string amc = kp::fuzz::write_input("fuzz_01.amc", kMotion);
#elif defined(KP_FUZZ_AMC)
  const std::string asf = kp::fuzz::write_input("fuzz.asf", kSkeleton);
  const std::string amc = kp::fuzz::write_input("fuzz_01.amc", input);
#else
#error "define KP_FUZZ_ASF or KP_FUZZ_AMC"
#endif
  kp::MotionLoadOptions options;
  options.skeleton_path = asf;
  return kp::fuzz::expect_file_error_only([&] {
    const kp::MotionClip clip = kp::load_motion(amc, options);
    kp::fuzz::require(clip.frame_count > 0, "a clip read without error has frames");
    kp::fuzz::require(clip.has_positions(), "every frame has its points' positions");
  });
}
