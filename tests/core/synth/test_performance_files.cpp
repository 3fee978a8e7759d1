// The files of a performance read back with the project's own readers: the C3D markers (mm on
// disk) and gaps, the BVH skeleton's forward kinematics, the WAV, and truth.json.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <unistd.h>
#include <fstream>

#include "audio/audio_file.h"
#include "common/file_error.h"
#include "motion/motion_file.h"
#include "synth/performance_synth.h"
#include "synth/truth_file.h"

namespace kp::synth {
namespace {

namespace fs = std::filesystem;

class PerformanceFiles : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    SynthSettings s;
    s.seed = 77;
    s.duration_s = 10.0;
    s.fps = 150.0;
    s.sample_rate = 32000.0;
    s.noise_mm = 0.3;
    s.gaps = 5;
    s.offset_s = 0.1;
    s.dance.decoys = 0;
    performance_ = new Performance(synthesize_performance(s));
    // One folder per process: ctest runs these tests as parallel processes of their own.
    dir_ = (fs::temp_directory_path() / ("kp_synth_files_test_" + std::to_string(::getpid())))
               .string();
    fs::remove_all(dir_);
    files_ = write_performance(*performance_, dir_, MotionFormat::Both);
  }
  static void TearDownTestSuite() {
    fs::remove_all(dir_);
    delete performance_;
  }
  static Performance* performance_;
  static std::string dir_;
  static WrittenFiles files_;
};
Performance* PerformanceFiles::performance_ = nullptr;
std::string PerformanceFiles::dir_;
WrittenFiles PerformanceFiles::files_;

TEST_F(PerformanceFiles, WritesEveryFileIntoTheFolder) {
  for (const char* name : {"music.wav", "motion.c3d", "motion.bvh", "truth.json"})
    EXPECT_TRUE(fs::is_regular_file(fs::path(dir_) / name)) << name;
}

TEST_F(PerformanceFiles, C3dReadsBackAsTheSameMarkersAndGaps) {
  const Performance& p = *performance_;
  MotionFileInfo info;
  const MotionClip clip = load_motion(files_.c3d, {}, &info);
  EXPECT_EQ(info.format, "c3d");
  EXPECT_EQ(clip.frame_rate, p.settings.fps);
  ASSERT_EQ(clip.frame_count, p.markers.frame_count);
  ASSERT_EQ(clip.point_names, p.markers.point_names);
  for (int f = 0; f < clip.frame_count; ++f)
    for (int m = 0; m < clip.point_count(); ++m) {
      ASSERT_EQ(clip.valid(f, m), p.markers.valid(f, m)) << "frame " << f << " marker " << m;
      if (clip.valid(f, m)) {
        ASSERT_LT((clip.position(f, m) - p.markers.position(f, m)).norm(), 1e-5f);
      }
    }
}

TEST_F(PerformanceFiles, BvhForwardKinematicsGivesTheSkeletonsJointPositions) {
  const Performance& p = *performance_;
  MotionFileInfo info;
  const MotionClip clip = load_motion(files_.bvh, {}, &info);
  EXPECT_EQ(info.format, "bvh");
  EXPECT_NEAR(clip.frame_rate, p.settings.fps, 1e-6);
  ASSERT_EQ(clip.frame_count, p.joints.frame_count);
  for (const std::string& name : p.joints.point_names) {
    const int q = clip.find_point(name);
    ASSERT_GE(q, 0) << name;
    const int r = p.joints.find_point(name);
    for (int f = 0; f < clip.frame_count; f += 11)
      ASSERT_LT((clip.position(f, q) - p.joints.position(f, r)).norm(), 1e-4f)
          << name << " frame " << f;
  }
}

TEST_F(PerformanceFiles, WavReadsBackAtItsRate) {
  const AudioBuffer audio = load_audio(files_.music);
  EXPECT_EQ(audio.sample_rate, 32000.0);
  EXPECT_EQ(audio.samples.size(), performance_->music.samples.size());
}

TEST_F(PerformanceFiles, TruthRoundTripsOnTheMotionClock) {
  const Performance& p = *performance_;
  const SynthTruth t = read_synth_truth(files_.truth);
  EXPECT_EQ(t.offset_s, 0.1);
  EXPECT_EQ(t.frame_rate, 150.0);
  EXPECT_EQ(t.beats_s, p.beats_s);
  ASSERT_EQ(t.key_poses.size(), p.dance.key_poses.size());
  for (std::size_t i = 0; i < t.key_poses.size(); ++i) {
    EXPECT_DOUBLE_EQ(t.key_poses[i].time_s, p.motion_time(p.dance.key_poses[i].time_s));
    EXPECT_EQ(t.key_poses[i].parts, p.dance.key_poses[i].parts);
    EXPECT_EQ(t.key_poses[i].sloppy_part, p.dance.key_poses[i].sloppy_part);
  }
  ASSERT_EQ(t.gaps.size(), p.gaps.size());
  EXPECT_EQ(t.gaps[0].marker, p.gaps[0].marker);
  EXPECT_EQ(t.generator["seed"], 77);
}

TEST(TruthFile, MalformedFilesGiveOneFileErrorNamingTheFile) {
  const auto path = (fs::temp_directory_path() / "kp_bad_truth.json").string();
  const auto expect_error = [&](const std::string& text, const std::string& fragment) {
    std::ofstream(path) << text;
    try {
      read_synth_truth(path);
      ADD_FAILURE() << "no error for " << text;
    } catch (const FileError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_error("{", "JSON");
  expect_error("{\"schema\": \"keypose.session/1\"}", "schema");
  expect_error("{\"schema\": \"keypose.synth-truth/1\"}", "clocks");
  expect_error(R"({"schema": "keypose.synth-truth/1", "clocks": {"offset_s": 0},
                   "motion": {"fps": 100, "duration_s": 5}, "tempo": {"map": []}, "beats": [],
                   "keyposes": [{"time_s": "x"}]})",
               "keyposes[0]");
  fs::remove(path);
  EXPECT_THROW(read_synth_truth("/nonexistent/truth.json"), FileError);
}

TEST(PerformanceFilesErrors, UnwritableFolderGivesAFileError) {
  SynthSettings s;
  s.duration_s = 4.0;
  const Performance p = synthesize_performance(s);
  EXPECT_THROW(write_performance(p, "/proc/kp_no_such_place/x", MotionFormat::C3d), FileError);
}

}  // namespace
}  // namespace kp::synth
