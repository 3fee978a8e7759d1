// The CSV export read as a user's other tools read it, with no options: Debian's python3-pandas
// (pandas.read_csv(path)) and R's read.csv(path). Each test skips, saying why, when its reader is
// not installed (scripts/dependencies.sh installs both for CI).
#include <sys/wait.h>

#include <cstdlib>

#include <gtest/gtest.h>

#include "export_fixture.h"

namespace kp {
namespace {
namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs a shell command; its stdout, or nullopt when it failed.
std::optional<std::string> run(const std::string& command, const fs::path& out) {
  const int status = std::system((command + " >" + quoted(out.string()) + " 2>&1").c_str());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    ADD_FAILURE() << command << "\n" << test::read_file(out);
    return std::nullopt;
  }
  return test::read_file(out);
}

// Debian's own python3 (a python3 earlier on PATH, e.g. pyenv's, may lack Debian's pandas).
std::string debian_python() {
  return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

bool has_pandas() {
  return std::system((debian_python() + " -c 'import pandas' >/dev/null 2>&1").c_str()) == 0;
}

// The reviewed document with a note that holds a line break, a comma and a quote.
fs::path exported_csv(const std::string& name) {
  const fs::path dir = test::fresh_directory(name) / "会津";
  fs::create_directories(dir);
  AnnotationDocument d = test::reviewed_document();
  KeyPose k = d.key_poses().front();
  k.note = "first line,\n\"second\" line";
  d.replace_key_pose(k);
  const fs::path csv = dir / "会津磐梯山.csv";
  write_key_poses_csv(csv.string(), d, test::reviewed_source());
  return csv;
}

TEST(CsvReaders, PandasReadsItWithNoOptions) {
  if (!has_pandas()) GTEST_SKIP() << "python3-pandas is not installed (Debian: python3-pandas)";
  const fs::path csv = exported_csv("pandas");
  const std::string script =
      "import pandas, sys\n"
      "t = pandas.read_csv(sys.argv[1])\n"
      "print(list(t.columns))\n"
      "print(len(t), t['time_s'].dtype, t['detected_time_s'].dtype, t['id'].dtype)\n"
      "print(' '.join('%.3f' % x for x in t['time_s']))\n"
      "print(' '.join(t['status']))\n"
      "print(repr(t['note'][0]))\n"
      "print(' '.join(str(x) for x in t['primitive_class']), t['primitive_class_name'][0])\n";
  const auto out = run(debian_python() + " -c " + quoted(script) + " " + quoted(csv.string()),
                       csv.parent_path() / "pandas.txt");
  ASSERT_TRUE(out);
  EXPECT_EQ(*out,
            "['id', 'time_s', 'frame', 'status', 'detected_time_s', 'parts', 'note', "
            "'primitive_class', 'primitive_class_name']\n"
            "5 float64 float64 int64\n"
            "0.512 1.216 1.920 2.624 3.100\n"
            "accepted moved rejected detected added\n"
            "'first line,\\n\"second\" line'\n"
            "A B nan A' nan 手拍子\n");
}

TEST(CsvReaders, RReadsItWithNoOptions) {
  if (std::system("command -v Rscript >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "R is not installed (Debian: r-base-core)";
  const fs::path csv = exported_csv("r");
  const std::string script =
      "t <- read.csv(commandArgs(TRUE)[1]); "
      "cat(names(t), '\\n'); cat(nrow(t), class(t$time_s), class(t$frame), '\\n'); "
      "cat(sprintf('%.3f', t$time_s), '\\n'); cat(t$status, '\\n')";
  const auto out =
      run("Rscript -e " + quoted(script) + " " + quoted(csv.string()), csv.parent_path() / "r.txt");
  ASSERT_TRUE(out);
  EXPECT_EQ(*out,
            "id time_s frame status detected_time_s parts note primitive_class "
            "primitive_class_name \n"
            "5 numeric integer \n"
            "0.512 1.216 1.920 2.624 3.100 \n"
            "accepted moved rejected detected added \n");
}

}  // namespace
}  // namespace kp
