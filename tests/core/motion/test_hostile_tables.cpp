// Marker tables that once crashed or misled the reader, at their exact bytes: a line of only
// blanks (it read cells[0] of an empty row: SIGSEGV) and rows of infinities (reported as "a
// header but no data rows").
#include <gtest/gtest.h>

#include "common/file_error.h"
#include "motion/motion_file.h"
#include "motion_test_data.h"

namespace kp {
namespace {

std::string load_error(const std::string& name, const std::string& text) {
  const std::string path = test::temp_path(name);
  test::write_text(path, text);
  try {
    load_motion(path);
  } catch (const FileError& e) {
    EXPECT_EQ(e.file(), path);
    return e.what();
  }
  return "no error";
}

TEST(HostileTables, BlankLinesAreSkippedNotRead) {
  EXPECT_NE(load_error("space.csv", " ").find("no header and no data found"), std::string::npos);
  EXPECT_NE(load_error("blanks.tsv", " \t \n\t\n").find("no header"), std::string::npos);
  // Blank lines between a header and data, and inside the data, of a space-separated table.
  const std::string path = test::temp_path("spaced.txt");
  test::write_text(path, "# 50 Hz\nA_x A_y A_z\n   \n1 2 3\n \t \n4 5 6\n  \n");
  const MotionClip clip = load_motion(path);
  EXPECT_EQ(clip.frame_count, 2);
  EXPECT_NE(load_error("header_blank.txt", "A_x A_y A_z\n \n").find("header but no data"),
            std::string::npos);
}

TEST(HostileTables, InfinitiesSayWhatTheyAre) {
  const std::string e = load_error("inf.csv", "A_x,A_y,A_z\ninf,inf,inf\ninf,inf,inf\n");
  EXPECT_NE(e.find("(line 2, column 1): not a finite number: \"inf\""), std::string::npos) << e;
  EXPECT_NE(load_error("big.csv", "A_x,A_y,A_z\n1e39,0,0\n").find("not a finite number"),
            std::string::npos);
  EXPECT_NE(load_error("neg.csv", "A_x,A_y,A_z\n0,-Infinity,0\n").find("not a finite number"),
            std::string::npos);
  // A units row is still recognised as one.
  const std::string path = test::temp_path("units.csv");
  test::write_text(path, "# 60 Hz\nA_x,A_y,A_z\nmm,mm,mm\n1,2,3\n");
  EXPECT_EQ(load_motion(path).frame_count, 1);
}

}  // namespace
}  // namespace kp
