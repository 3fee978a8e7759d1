// Bad input for every reader: real files cut at many points, damaged C3D headers and parameter
// sections, absurd counts. Each load either succeeds (a careful read of what is valid) or throws
// one FileError naming the file; nothing crashes, hangs or allocates without bound.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "common/file_error.h"
#include "motion/c3d_writer.h"
#include "motion/file_bytes.h"
#include "motion/motion_file.h"
#include "motion_test_data.h"

#include "shared_data.h"

namespace kp {
namespace {

using test::shared;

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

// Loads path; returns "ok" or the FileError's message. Anything else fails the test. The error
// names the file loaded, or the skeleton it uses (skeleton_path).
std::string outcome(const std::string& path, const std::string& skeleton_path = "") {
  try {
    const MotionClip clip = load_motion(path);
    EXPECT_GT(clip.frame_count, 0);
    EXPECT_TRUE(clip.has_positions());
    return "ok";
  } catch (const FileError& e) {
    EXPECT_TRUE(e.file() == path || e.file() == skeleton_path) << e.what();
    return e.what();
  }
}

void cut_at_many_points(const std::string& source, const std::string& extension, int cuts) {
  SCOPED_TRACE(source);
  const std::string bytes = read_file_bytes(shared(source));
  const std::string path = test::temp_path("cut" + extension);
  int errors = 0;
  for (int k = 0; k <= cuts; ++k) {
    const std::size_t size = bytes.size() * std::size_t(k) / std::size_t(cuts + 1);
    write_bytes(path, bytes.substr(0, size));
    errors += outcome(path) != "ok";
  }
  EXPECT_GT(errors, 0);  // a cut in the header at least must be refused
  std::remove(path.c_str());
}

TEST(BadInput, TruncatedRealFilesOfEveryFormat) {
  KP_REQUIRE_SHARED_DATA();
  cut_at_many_points("c3d/cmu_08_01_excerpt_motionx/08_01.c3d", ".c3d", 60);
  cut_at_many_points("c3d/ezc3d_testfiles/Vicon.c3d", ".c3d", 30);
  cut_at_many_points("c3d/c3d_org_sample01_format_variants/Eb015vr.c3d", ".c3d", 30);
  cut_at_many_points("bvh/cmu_salsa_pair_60_61_trial12/60_12_scaled.bvh", ".bvh", 25);
  cut_at_many_points("markers_csv/dance1_markers_mm.csv", ".csv", 25);
  // The AMC beside a copy of its skeleton (CMU naming: 60_12.amc -> 60.asf).
  const std::string asf = read_file_bytes(shared("asf_amc/cmu_dance/60.asf"));
  write_bytes(test::temp_path("60.asf"), asf);
  const std::string amc = read_file_bytes(shared("asf_amc/cmu_dance/60_12.amc"));
  for (int k = 0; k <= 20; ++k) {
    write_bytes(test::temp_path("60_12.amc"), amc.substr(0, amc.size() * std::size_t(k) / 21));
    outcome(test::temp_path("60_12.amc"));
  }
  for (int k = 0; k <= 20; ++k) {
    write_bytes(test::temp_path("60.asf"), asf.substr(0, asf.size() * std::size_t(k) / 21));
    outcome(test::temp_path("60_12.amc"), test::temp_path("60.asf"));
  }
}

TEST(BadInput, DamagedC3dHeaderAndParameterBytes) {
  KP_REQUIRE_SHARED_DATA();
  // The header, the parameters and the first frames of a real Vicon file.
  const std::string whole = read_file_bytes(shared("c3d/cmu_08_01_excerpt_motionx/08_01.c3d"));
  const std::size_t data =
      (std::size_t(uint8_t(whole[16])) + 256 * std::size_t(uint8_t(whole[17])) - 1) * 512;
  const std::string original = whole.substr(0, data + 41 * 16 * 10);
  const std::string path = test::temp_path("damaged.c3d");
  // Every third byte of the header and parameter section set to 0x00 and 0xff in turn.
  for (std::size_t i = 0; i < data; i += 3) {
    for (unsigned char value : {0x00, 0xff}) {
      std::string bytes = original;
      bytes[i] = char(value);
      write_bytes(path, bytes);
      outcome(path);
    }
  }
  std::remove(path.c_str());
}

TEST(BadInput, C3dWithAbsurdCountsNanAndZeroFrames) {
  KP_REQUIRE_SHARED_DATA();
  MotionClip clip;
  clip.frame_rate = 100;
  clip.frame_count = 20;
  clip.point_names = {"A", "B"};
  clip.xyz.assign(20 * 2 * 3, 0.5f);
  const std::string path = test::temp_path("absurd.c3d");
  write_c3d(path, clip);
  const std::string good = read_file_bytes(path);
  auto patched = [&](std::size_t at, std::initializer_list<unsigned char> values) {
    std::string bytes = good;
    for (unsigned char v : values) bytes[at++] = char(v);
    write_bytes(path, bytes);
    return outcome(path);
  };
  EXPECT_NE(patched(2, {0, 0}), "ok");                                // no points
  EXPECT_EQ(patched(2, {0xff, 0xff}).find("ok"), std::string::npos);  // 65535 points
  EXPECT_NE(patched(0, {0xff}), "ok");                                // parameters beyond the end
  EXPECT_NE(patched(515, {99}), "ok");                                // unknown processor type
  EXPECT_NE(patched(1, {0x51}), "ok");                                // not a C3D key
  // A NaN coordinate reads as a gap.
  std::string bytes = good;
  const std::size_t data = (std::size_t(static_cast<unsigned char>(good[16])) - 1) * 512;
  const float nan = NAN;
  std::memcpy(bytes.data() + data, &nan, 4);
  write_bytes(path, bytes);
  const MotionClip back = load_motion(path);
  EXPECT_FALSE(back.valid(0, 0));
  EXPECT_TRUE(back.valid(0, 1));
  // Declaring more frames than the file holds: a careful read of those present, with a note.
  MotionFileInfo info;
  bytes = good;
  write_bytes(path, bytes.substr(0, data + 16 * 2 * 7));  // 7 complete frames
  const MotionClip part = load_motion(path, {}, &info);
  EXPECT_EQ(part.frame_count, 7);
  EXPECT_FALSE(info.notes.empty());
  std::remove(path.c_str());
}

TEST(BadInput, UnknownExtensionAndMissingFile) {
  KP_REQUIRE_SHARED_DATA();
  EXPECT_THROW(load_motion(shared("markers_csv/License.txt.mp3")), FileError);
  EXPECT_THROW(load_motion("/nonexistent/take.c3d"), FileError);
  EXPECT_THROW(load_motion("/nonexistent/take.bvh"), FileError);
}

}  // namespace
}  // namespace kp
