// Reading JSON files at a file boundary (common/json_file.h): whatever is wrong is one FileError
// naming the file and, for the text, the line and column; nothing of nlohmann's escapes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/file_error.h"
#include "common/json_file.h"

namespace kp {
namespace {
namespace fs = std::filesystem;

FileError error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const FileError& e) {
    return e;
  }
  ADD_FAILURE() << "no FileError";
  return FileError("", "", "");
}

TEST(JsonFile, NumberBeyondDoubleIsAFileErrorWithItsPosition) {
  // nlohmann throws out_of_range.406 here, not parse_error: the readers used to let it escape.
  const FileError e = error_of([] { parse_json_text("{\"keyposes\": [1e400]}", "ref.json"); });
  EXPECT_EQ(e.file(), "ref.json");
  EXPECT_EQ(e.position(), "line 1, column 15");  // where 1e400 starts
  EXPECT_NE(e.reason().find("1e400"), std::string::npos) << e.what();
  const FileError multi = error_of([] { parse_json_text("{\n  \"x\": -1e999\n}", "a.json"); });
  EXPECT_EQ(multi.position().rfind("line 2, ", 0), 0u) << multi.what();
}

TEST(JsonFile, SyntaxErrorsNameLineAndColumn) {
  const FileError e = error_of([] { parse_json_text("{\"a\": 1,\n \"b\": x}", "s.json"); });
  EXPECT_EQ(e.position(), "line 2, column 7");
  EXPECT_EQ(e.reason().rfind("not valid JSON (", 0), 0u) << e.what();
  const FileError latin1 = error_of([] { parse_json_text("{\"a\": \"caf\xE9\"}", "s.json"); });
  EXPECT_EQ(latin1.reason().rfind("not valid JSON", 0), 0u) << latin1.what();
}

TEST(JsonFile, DirectoriesAndSpecialFilesAreRefusedByName) {
  const fs::path dir = fs::temp_directory_path() / ("kp_json_file_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const FileError folder = error_of([&] { read_json_text_file(dir.string(), 1000); });
  EXPECT_EQ(folder.reason(), "is a folder, not a file");
  const FileError missing = error_of([&] { read_text_file((dir / "none.json").string(), 10); });
  EXPECT_NE(missing.reason().find("cannot open"), std::string::npos);
  const FileError device = error_of([] { read_text_file("/dev/zero", 10); });
  EXPECT_EQ(device.reason(), "is not a regular file");
  std::ofstream(dir / "big.json") << std::string(100, ' ');
  const FileError big =
      error_of([&] { read_text_file((dir / "big.json").string(), 99, "a reference"); });
  EXPECT_NE(big.reason().find("too large for a reference"), std::string::npos) << big.what();
  fs::remove_all(dir);
}

TEST(JsonFile, DeepNestingIsRefusedBeforeAnythingRecursesOnIt) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const FileError e = error_of([&] { parse_json_text(deep, "deep.json"); });
  EXPECT_EQ(e.position(), "line 1, column 513");
  const std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_NO_THROW(parse_json_text(ok, "ok.json"));
  // Brackets inside strings do not count.
  EXPECT_NO_THROW(parse_json_text("[\"" + std::string(5000, '[') + "\\\"\"]", "s.json"));
}

}  // namespace
}  // namespace kp
