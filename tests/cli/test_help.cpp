// `keypose --help`, `--version` and every command's --help as a subprocess: exit status 0, the
// text on stdout and nothing on stderr; and the contract for arguments CLI11 refuses (its own
// exit codes are 100 and up): status 2 with one line on stderr naming the command.
#include <filesystem>
#include <map>
#include <regex>

#include <gtest/gtest.h>

#include "keypose_process.h"

namespace kp {
namespace {

class Help : public test::CommandTest {
protected:
  // Runs `args`, expects success with the text on stdout only, and returns it.
  std::string help_of(const std::vector<std::string>& args) {
    const auto r = run(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    return r.out;
  }
};

const std::vector<std::string> kCommands = {"analyze", "evaluate", "export", "synth",
                                            "mapping", "compare",  "batch"};

TEST_F(Help, TopLevelListsEveryCommand) {
  for (const char* flag : {"--help", "-h"}) {
    const std::string out = help_of({flag});
    EXPECT_NE(out.find("Usage: keypose"), std::string::npos) << out;
    for (const std::string& c : kCommands) EXPECT_NE(out.find(c), std::string::npos) << c;
    EXPECT_NE(out.find("Exit status"), std::string::npos) << out;
  }
}

TEST_F(Help, VersionNamesTheProgram) {
  const std::string out = help_of({"--version"});
  EXPECT_EQ(out.rfind("keypose ", 0), 0u) << out;
  EXPECT_EQ(out.back(), '\n');
}

TEST_F(Help, EveryCommandDescribesItsOptions) {
  const std::map<std::string, std::vector<std::string>> options = {
      {"analyze",
       {"--audio", "--motion", "--skeleton", "--offset", "--method", "--tempo", "--first-beat",
        "--params", "--out", "--mapping", "--tap-times"}},
      {"mapping", {"--motion", "--skeleton", "--subject", "--out"}},
      {"compare", {"--a", "--b", "--out", "--differences"}},
      {"batch",
       {"--in", "--manifest", "--out", "--jobs", "--params", "--offset", "--force", "--shard",
        "--merge-summaries"}},
      {"evaluate", {"--analysis", "--reference", "--tolerance", "--json"}},
      {"export", {"--session", "--analysis", "--format", "--out", "--lang", "c3d-events"}},
      {"synth", {"--out", "--seed", "--duration", "--bpm", "--fps", "--drift", "--set"}}};
  for (const std::string& c : kCommands) {
    const std::string out = help_of({c, "--help"});
    EXPECT_NE(out.find("Usage: keypose " + c), std::string::npos) << out;
    for (const std::string& o : options.at(c)) EXPECT_NE(out.find(o), std::string::npos) << c << o;
    // Help wins over missing required options and over the other arguments.
    EXPECT_EQ(help_of({c, "--out", "x", "-h"}), out) << c;
  }
}

// Every option a --help text names is described in the manual page (docs/man/keypose.1), where
// roff writes each '-' as "\-".
TEST_F(Help, TheManualPageDescribesEveryOptionOfTheHelp) {
  const std::string man =
      test::read_text(std::filesystem::path(KP_SOURCE_DIR) / "docs/man/keypose.1");
  ASSERT_FALSE(man.empty());
  std::vector<std::vector<std::string>> helps = {{"--help"}};
  for (const std::string& c : kCommands) helps.push_back({c, "--help"});
  for (const auto& args : helps) {
    const std::string out = help_of(args);
    const std::regex option("--[a-z0-9][a-z0-9-]*");
    for (auto it = std::sregex_iterator(out.begin(), out.end(), option);
         it != std::sregex_iterator(); ++it) {
      std::string roff;
      for (char ch : it->str()) roff += ch == '-' ? std::string("\\-") : std::string(1, ch);
      EXPECT_NE(man.find(roff), std::string::npos) << args[0] << ": " << it->str();
    }
  }
}

TEST_F(Help, ParseErrorsExitTwoWithOneLineNamingTheCommand) {
  expect_failure(
      {}, 2,
      "keypose: give a command: analyze, evaluate, export, synth, mapping, compare or batch");
  expect_failure({"frobnicate"}, 2, "unknown command 'frobnicate'");
  expect_failure({"--frobnicate"}, 2, "--frobnicate");
  for (const std::string& c : kCommands) {
    const auto r = expect_failure({c, "--no-such-option"}, 2, "--no-such-option");
    EXPECT_EQ(r.err.rfind("keypose " + c + ": ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("(try keypose " + c + " --help)"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  // A value missing, one that is not a number, one not in the list, one out of range.
  expect_failure({"analyze", "--audio"}, 2, "--audio");
  expect_failure({"evaluate", "--analysis", "a.json", "--reference", "r.csv", "--tolerance", "x"},
                 2, "--tolerance");
  expect_failure({"evaluate", "--analysis", "a.json", "--reference", "r.csv", "--tolerance", "nan"},
                 2, "--tolerance");
  expect_failure({"export", "--session", "s.json", "--format", "xls", "--out", "o"}, 2, "xls");
  expect_failure({"analyze", "--motion", "m.c3d", "--offset", "4000"}, 2, "--offset");
  expect_failure({"synth", "--out", "o", "--set", "0"}, 2, "--set");
  expect_failure({"evaluate", "--reference", "r.csv"}, 2, "--analysis is required");
}

TEST_F(Help, NegativeNumbersAreValuesNotOptions) {
  // --offset -1.5 reaches the command (which then fails on the missing file, status 1).
  const auto r = expect_failure(
      {"analyze", "--motion", (dir_ / "none.c3d").string(), "--offset", "-1.5"}, 1, "none.c3d");
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace kp
