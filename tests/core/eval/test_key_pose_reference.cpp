#include "eval/key_pose_reference.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/file_error.h"

namespace kp {
namespace {

class KeyPoseReferenceTest : public ::testing::Test {
protected:
  std::string write(const std::string& name, const std::string& text) {
    const auto path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() /
        ("kp_ref_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(KeyPoseReferenceTest, JsonShapes) {
  auto r = read_key_pose_reference(write("a.json", R"({"tempo": {"period_s": 0.5},
      "keyposes": [{"time_s": 2.0}, {"time_s": 1.0, "parts": []}, {"time": 3.0, "status": "rejected"}]})"));
  EXPECT_EQ(r.times_s, (std::vector<double>{1.0, 2.0}));
  ASSERT_TRUE(r.beat_period_s);
  EXPECT_DOUBLE_EQ(*r.beat_period_s, 0.5);
  r = read_key_pose_reference(write("b.json", "[0.5, 1.5]"));
  EXPECT_EQ(r.times_s, (std::vector<double>{0.5, 1.5}));
  r = read_key_pose_reference(write("c.JSON", R"({"key_poses": [4, 3], "beat_period_s": 0.6})"));
  EXPECT_EQ(r.times_s, (std::vector<double>{3.0, 4.0}));
  EXPECT_DOUBLE_EQ(*r.beat_period_s, 0.6);
}

TEST_F(KeyPoseReferenceTest, CsvWithAndWithoutHeader) {
  EXPECT_EQ(read_key_pose_reference(write("a.csv", "label,time_s\nk1,1.5\r\nk2,0.5\n")).times_s,
            (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(read_key_pose_reference(write("b.csv", "# truth\n2.25\n1.0\n")).times_s,
            (std::vector<double>{1.0, 2.25}));
  EXPECT_EQ(read_key_pose_reference(write("c.tsv", "time\tname\n3\ta\n")).times_s,
            (std::vector<double>{3.0}));
}

// A reviewed export: quoted notes (with the separator, quotes and a line break inside) and a
// status column whose rejected rows are no truth.
TEST_F(KeyPoseReferenceTest, CsvQuotedCellsAndRejectedRows) {
  const auto r = read_key_pose_reference(write("r.csv",
                                               "id,time_s,status,note\n"
                                               "1,0.5,accepted,\"arms \"\"high\"\", then\ndown\"\n"
                                               "2,1.0,rejected,not a stop\n"
                                               "3,1.5,added,\"a, b\"\n"));
  EXPECT_EQ(r.times_s, (std::vector<double>{0.5, 1.5}));
  // The line numbers count the physical lines, a quoted line break included.
  try {
    read_key_pose_reference(write("s.csv", "time_s,note\n1,\"x\ny\"\nbad,z\n"));
    ADD_FAILURE();
  } catch (const FileError& e) {
    EXPECT_EQ(e.position(), "line 4");
  }
}

TEST_F(KeyPoseReferenceTest, AudacityLabels) {
  const auto r = read_key_pose_reference(
      write("l.txt",
            "1.250000\t1.250000\tkeypose 1\n\\\t100\t2000\n0.5\t0.7\tkeypose 0\n"
            "2.0\t2.0\trejected: not a stop\n3.0\t3.0\trejected\n4.0\t4.0\trejectedness\n"));
  EXPECT_EQ(r.format, "audacity");
  EXPECT_EQ(r.times_s, (std::vector<double>{0.5, 1.25, 4.0}));
}

TEST(RejectedLabel, OnlyTheStatusKeyAndItsNote) {
  EXPECT_TRUE(is_rejected_label("rejected"));
  EXPECT_TRUE(is_rejected_label(" rejected: not a stop"));
  EXPECT_FALSE(is_rejected_label("accepted: rejected before"));
  EXPECT_FALSE(is_rejected_label("rejectedness"));
  EXPECT_FALSE(is_rejected_label(""));
}

TEST_F(KeyPoseReferenceTest, BadFilesNameFileAndPosition) {
  auto expect_error = [](const std::string& path, const std::string& position) {
    try {
      read_key_pose_reference(path);
      ADD_FAILURE() << path;
    } catch (const FileError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.position(), position) << e.what();
      EXPECT_FALSE(e.reason().empty());
    }
  };
  expect_error(write("a.json", "{\"keyposes\": [1, "), "line 1, column 18");
  expect_error(write("b.json", R"({"keyposes": [1, {"t": 2}]})"), "keyposes[1]");
  expect_error(write("c.json", R"({"beats": []})"), "");
  expect_error(write("d.csv", "time\n1.0\nabc\n"), "line 3");
  expect_error(write("e.txt", "1.0\t2.0\tx\nhello\n"), "line 2");
  expect_error(write("f.csv", "time\n-5\n"), "line 2");
  expect_error(write("g.xml", "<x/>"), "");
  expect_error((dir_ / "missing.json").string(), "");
}

}  // namespace
}  // namespace kp
