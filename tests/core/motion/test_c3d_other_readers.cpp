// The C3D files Keypose writes, read by a second, independent reading of the specification
// (c3d_spec_reading.h, none of the project's reader) with py-c3d's and ezc3d's consistency checks
// as named assertions: a synthetic clip, a clip with events (the events export), primitive clips
// cut from a real capture (CMU 08_01, whose frames start at 496 and which has SUBJECTS, SEG and
// EVENT_CONTEXT groups and a FORCE_PLATFORM group without analog data), and a long clip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "annotation/motion_export.h"
#include "c3d_spec_reading.h"
#include "motion/c3d_writer.h"
#include "motion/file_bytes.h"
#include "motion/motion_file.h"
#include "motion_test_data.h"

#include "shared_data.h"

namespace kp {
namespace {

MotionClip synthetic(int frames, int points) {
  MotionClip clip;
  clip.frame_rate = 120;
  clip.frame_count = frames;
  for (int p = 0; p < points; ++p) clip.point_names.push_back("Dancer:M" + std::to_string(p));
  clip.xyz.resize(std::size_t(frames) * std::size_t(points) * 3);
  for (std::size_t i = 0; i < clip.xyz.size(); ++i)
    clip.xyz[i] = float(0.3 + 0.001 * double(i % 500));
  return clip;
}

std::string written(const MotionClip& clip, const std::string& name) {
  const std::string path = test::temp_path(name);
  write_c3d(path, clip);
  std::string bytes = read_file_bytes(path);
  std::remove(path.c_str());
  return bytes;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += x + "\n";
  return s;
}

TEST(C3dOtherReaders, SyntheticClipPassesEveryCheck) {
  KP_REQUIRE_SHARED_DATA();
  MotionClip clip = synthetic(50, 4);
  clip.xyz[(3 * 4 + 2) * 3] = NAN;  // a gap: an invalid point
  const std::string bytes = written(clip, "synthetic.c3d");
  const test::SpecC3d c = test::read_c3d_by_the_specification(bytes);
  EXPECT_EQ(joined(test::reader_consistency_failures(c, bytes)), "");
  EXPECT_EQ(c.analog_per_frame, 0);
  EXPECT_EQ(c.number("ANALOG", "RATE"), 0.0);  // not the frame rate: py-c3d refused that
  EXPECT_EQ(c.first_frame, 1);
  EXPECT_EQ(c.last_frame, 50);
  EXPECT_EQ(c.strings("POINT", "LABELS")[3], "Dancer:M3");
  // The gap's residual is negative; a valid point's is exactly 0.0.
  const std::size_t data = std::size_t(c.data_start - 1) * 512;
  EXPECT_LT(test::spec_float(bytes, data + (3 * 4 + 2) * 16 + 12), 0.0f);
  EXPECT_EQ(test::spec_float(bytes, data + (3 * 4 + 1) * 16 + 12), 0.0f);
  EXPECT_NEAR(test::spec_float(bytes, data + 16), clip.xyz[3] * 1000.0f, 1e-3);
}

TEST(C3dOtherReaders, TheChecksCatchTheOldAnalogRate) {
  KP_REQUIRE_SHARED_DATA();
  // What the writer did before: ANALOG:RATE = the frame rate with no analog samples per frame.
  std::string bytes = written(synthetic(10, 2), "old.c3d");
  test::SpecC3d c = test::read_c3d_by_the_specification(bytes);
  const test::SpecParameter* rate = c.find("ANALOG", "RATE");
  ASSERT_NE(rate, nullptr);
  const float old_rate = 120.0f;
  std::memcpy(bytes.data() + rate->offset, &old_rate, 4);
  c = test::read_c3d_by_the_specification(bytes);
  const std::string failures = joined(test::reader_consistency_failures(c, bytes));
  EXPECT_NE(failures.find("pyc3d.analog_rate"), std::string::npos) << failures;
  EXPECT_NE(failures.find("ezc3d.analog_rate"), std::string::npos) << failures;
}

TEST(C3dOtherReaders, EventsFilePassesEveryCheck) {
  KP_REQUIRE_SHARED_DATA();
  MotionClip clip = synthetic(240, 3);
  clip.events = {
      {"Keypose", "General", 0.5}, {"Keypose", "General", 1.25}, {"Foot Strike", "Left", 1.5}};
  const std::string bytes = written(clip, "events.c3d");
  const test::SpecC3d c = test::read_c3d_by_the_specification(bytes);
  EXPECT_EQ(joined(test::reader_consistency_failures(c, bytes)), "");
  EXPECT_EQ(c.number("EVENT", "USED"), 3.0);
  EXPECT_EQ(c.strings("EVENT", "CONTEXTS")[2], "Left");
  EXPECT_NEAR(c.number("EVENT", "TIMES", 3), 1.25, 1e-6);  // seconds of the second event
}

TEST(C3dOtherReaders, ClipsOfARealCaptureKeepItsFramesAndTrialGroups) {
  KP_REQUIRE_SHARED_DATA();
  const std::string source_path = test::shared("c3d/cmu_08_01_excerpt_motionx/08_01.c3d");
  const std::string source_bytes = read_file_bytes(source_path);
  const test::SpecC3d source = test::read_c3d_by_the_specification(source_bytes);
  ASSERT_EQ(source.first_frame, 496);
  ASSERT_TRUE(source.has_group("SUBJECTS") && source.has_group("SEG") &&
              source.has_group("EVENT_CONTEXT") && source.has_group("FORCE_PLATFORM"));
  const MotionClip clip = load_motion(source_path);
  EXPECT_EQ(clip.first_frame, 496);
  const MotionClip cut = cut_clip(clip, 10, 109);  // source frames 506-605
  const std::string bytes = written(cut, "cut.c3d");
  const test::SpecC3d c = test::read_c3d_by_the_specification(bytes);
  EXPECT_EQ(joined(test::reader_consistency_failures(c, bytes)), "");
  EXPECT_EQ(c.first_frame, 506);
  EXPECT_EQ(c.last_frame, 605);
  EXPECT_EQ(c.number("TRIAL", "ACTUAL_START_FIELD"), 506.0);
  EXPECT_EQ(c.number("TRIAL", "ACTUAL_END_FIELD"), 605.0);
  EXPECT_EQ(c.strings("SOURCE", "FILE"), std::vector<std::string>{"08_01.c3d"});
  EXPECT_EQ(c.number("SOURCE", "FRAMES", 0), 506.0);
  EXPECT_EQ(c.number("SOURCE", "FRAMES", 1), 605.0);
  EXPECT_FALSE(c.has_group("FORCE_PLATFORM"));  // its analog data is not written
  // Every parameter of the carried groups, byte for byte (the source is Intel too).
  int carried = 0;
  for (const test::SpecParameter& p : source.parameters) {
    const std::string group = source.groups.at(p.group_id);
    if (group != "SUBJECTS" && group != "SEG" && group != "EVENT_CONTEXT") continue;
    SCOPED_TRACE(group + ":" + p.name);
    const test::SpecParameter* copy = c.find(group, p.name);
    ASSERT_NE(copy, nullptr);
    EXPECT_EQ(copy->type, p.type);
    EXPECT_EQ(copy->dims, p.dims);
    EXPECT_EQ(copy->data, p.data);
    ++carried;
  }
  EXPECT_GE(carried, 5);
  EXPECT_EQ(c.strings("SUBJECTS", "NAMES"), source.strings("SUBJECTS", "NAMES"));
  // And the project's reader agrees on the frames and numbering.
  const std::string path = test::temp_path("cut_again.c3d");
  write_c3d(path, cut);
  const MotionClip back = load_motion(path);
  EXPECT_EQ(back.first_frame, 506);
  EXPECT_EQ(back.frame_count, 100);
  EXPECT_NEAR(back.position(0, 0).x(), clip.position(10, 0).x(), 1e-5);
  std::remove(path.c_str());
}

TEST(C3dOtherReaders, LongClipPassesEveryCheck) {
  KP_REQUIRE_SHARED_DATA();
  const MotionClip clip = synthetic(70000, 1);
  const std::string bytes = written(clip, "long.c3d");
  const test::SpecC3d c = test::read_c3d_by_the_specification(bytes);
  EXPECT_EQ(joined(test::reader_consistency_failures(c, bytes)), "");
  EXPECT_EQ(c.last_frame, 65535);
  EXPECT_EQ(c.number("TRIAL", "ACTUAL_END_FIELD", 0), double(int16_t(70000 & 0xffff)));
  EXPECT_EQ(c.number("TRIAL", "ACTUAL_END_FIELD", 1), 1.0);
}

TEST(C3dOtherReaders, TheIndependentReadingAcceptsRealIntelFiles) {
  KP_REQUIRE_SHARED_DATA();
  // The checks themselves are right: files from Vicon Nexus and CMU's Vicon pass them.
  for (const char* file :
       {"c3d/ezc3d_testfiles/Vicon.c3d", "c3d/cmu_08_01_excerpt_motionx/08_01.c3d"}) {
    SCOPED_TRACE(file);
    const std::string bytes = read_file_bytes(test::shared(file));
    const test::SpecC3d c = test::read_c3d_by_the_specification(bytes);
    std::string failures;
    for (const std::string& f : test::reader_consistency_failures(c, bytes))
      if (f.rfind("pyc3d.", 0) == 0) failures += f + "\n";
    EXPECT_EQ(failures, "");
    EXPECT_GT(c.point_count, 40);
  }
}

}  // namespace
}  // namespace kp
