#pragma once
// Runs the real `keypose` binary (KP_BIN_DIR/keypose) as a subprocess, as scripts do, and
// captures its exit status, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace kp::test {

struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
  std::vector<std::string> err_lines() const {
    std::vector<std::string> lines;
    std::istringstream in(err);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
  }
};

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q.append("'\\''");
    else
      q.push_back(c);
  }
  q.push_back('\'');
  return q;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline ProcessResult run_keypose(const std::vector<std::string>& args,
                                 const std::filesystem::path& scratch) {
  std::filesystem::create_directories(scratch);
  const auto out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  std::string cmd = shell_quote(std::string(KP_BIN_DIR) + "/keypose");
  for (const auto& a : args) cmd.append(" ").append(shell_quote(a));
  cmd.append(" >").append(shell_quote(out.string()));
  cmd.append(" 2>").append(shell_quote(err.string())).append(" </dev/null");
  const int status = std::system(cmd.c_str());
  ProcessResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

// The fixture every command's tests share: a scratch folder of the test's own (removed after),
// `run` for the command line, and the error contract of README.md (exit status, one stderr line).
class CommandTest : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // The process id keeps two runs of the suite (two worktrees on one machine) apart.
    dir_ = std::filesystem::temp_directory_path() /
           ("kp_cli_" + std::to_string(::getpid()) + "_" + info->test_suite_name()) / info->name();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::filesystem::remove_all(dir_);
    std::error_code ignored;  // the suite's folder, once its last test is gone
    std::filesystem::remove(dir_.parent_path(), ignored);
  }
  virtual ProcessResult run(const std::vector<std::string>& args) {
    return run_keypose(args, dir_ / "io");
  }
  // A failure: the given status and exactly one line on stderr containing `needle`.
  ProcessResult expect_failure(const std::vector<std::string>& args, int status,
                               const std::string& needle) {
    const ProcessResult r = run(args);
    EXPECT_EQ(r.exit_code, status) << r.err;
    EXPECT_EQ(r.err_lines().size(), 1u) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    return r;
  }
  std::filesystem::path dir_;
};

}  // namespace kp::test
