// `keypose batch` as an archivist runs it, as a subprocess on generated performances: a folder
// with a good pair, a broken capture and a lone music file (the summary lists each, the exit
// status says one failed, and the pair's analysis is the one `keypose analyze` gives); a re-run
// skips what is up to date and redoes what changed; a batch killed part-way resumes where it
// stopped with no half-written file; shards and their merged summary; a manifest.
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "keypose_process.h"

namespace kp {
namespace {

namespace fs = std::filesystem;

class BatchCommand : public test::CommandTest {
protected:
  // A generated performance as NAME.wav and NAME.c3d in `folder`.
  void performance(const fs::path& folder, const std::string& name, int seed,
                   double seconds = 8.0) {
    const fs::path tmp = dir_ / ("synth_" + name);
    const test::ProcessResult r =
        run({"synth", "--out", tmp.string(), "--seed", std::to_string(seed), "--duration",
             std::to_string(seconds), "--format", "c3d", "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    fs::create_directories(folder);
    fs::copy_file(tmp / "music.wav", folder / (name + ".wav"));
    fs::copy_file(tmp / "motion.c3d", folder / (name + ".c3d"));
  }
  // The summary's rows by performance: its cells by column name.
  static std::map<std::string, std::map<std::string, std::string>> summary(const fs::path& csv) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    for (std::size_t at = 0; at <= line.size();) {
      const std::size_t comma = std::min(line.find(',', at), line.size());
      header.push_back(line.substr(at, comma - at));
      at = comma + 1;
    }
    std::map<std::string, std::map<std::string, std::string>> rows;
    while (std::getline(in, line)) {
      std::vector<std::string> cells(1);
      bool quoted = false;
      for (std::size_t i = 0; i < line.size(); ++i) {
        if (line[i] == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') {
          cells.back() += '"';
          ++i;
        } else if (line[i] == '"') {
          quoted = !quoted;
        } else if (line[i] == ',' && !quoted) {
          cells.emplace_back();
        } else {
          cells.back() += line[i];
        }
      }
      EXPECT_EQ(cells.size(), header.size()) << line;
      auto& row = rows[cells[0]];
      for (std::size_t c = 0; c < header.size() && c < cells.size(); ++c) row[header[c]] = cells[c];
    }
    return rows;
  }
  static nlohmann::json json_of(const fs::path& p) {
    return nlohmann::json::parse(test::read_text(p));
  }
};

TEST_F(BatchCommand, FolderWithABrokenFileALoneFileAndAGoodPair) {
  const fs::path in = dir_ / "archive";
  performance(in / "day1", "aizu", 3);
  fs::create_directories(in);
  std::ofstream(in / "broken.c3d") << "not a capture";
  fs::copy_file(in / "day1" / "aizu.wav", in / "lonely.wav");
  const fs::path out = dir_ / "out";
  const test::ProcessResult r = run({"batch", "--in", in.string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;  // one failed
  EXPECT_NE(r.err.find("broken.c3d"), std::string::npos) << r.err;
  const auto rows = summary(out / "summary.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows.at("day1/aizu").at("status"), "analysed");
  EXPECT_EQ(rows.at("broken").at("status"), "failed");
  EXPECT_NE(rows.at("broken").at("error").find("broken.c3d"), std::string::npos);
  EXPECT_EQ(rows.at("lonely").at("status"), "analysed");
  EXPECT_NE(rows.at("lonely").at("notes").find("no motion"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "broken.analysis.json"));

  // The pair's analysis is what `keypose analyze` writes for it (with the batch's record).
  const nlohmann::json batch = json_of(out / "day1" / "aizu.analysis.json");
  const test::ProcessResult single = run({"analyze", "--audio", (in / "day1" / "aizu.wav").string(),
                                          "--motion", (in / "day1" / "aizu.c3d").string()});
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const nlohmann::json alone = nlohmann::json::parse(single.out);
  EXPECT_EQ(batch["keyposes"], alone["keyposes"]);
  EXPECT_EQ(batch["beats"], alone["beats"]);
  EXPECT_FALSE(batch["keyposes"].empty());
  EXPECT_EQ(rows.at("day1/aizu").at("key_poses"), std::to_string(batch["keyposes"].size()));
}

TEST_F(BatchCommand, ARerunSkipsWhatIsUpToDateAndRedoesWhatChanged) {
  const fs::path in = dir_ / "archive", out = dir_ / "out";
  performance(in, "one", 4);
  performance(in, "two", 5);
  ASSERT_EQ(run({"batch", "--in", in.string(), "--out", out.string()}).exit_code, 0);
  const auto written = fs::last_write_time(out / "one.analysis.json");
  ASSERT_EQ(run({"batch", "--in", in.string(), "--out", out.string()}).exit_code, 0);
  auto rows = summary(out / "summary.csv");
  EXPECT_EQ(rows.at("one").at("status"), "up to date");
  EXPECT_EQ(rows.at("two").at("status"), "up to date");
  EXPECT_EQ(fs::last_write_time(out / "one.analysis.json"), written);
  EXPECT_NE(rows.at("one").at("key_poses"), "");  // the figures come from the file kept
  // A changed input, and other parameters, are analysed again; --force redoes everything.
  fs::last_write_time(in / "two.c3d",
                      fs::last_write_time(in / "two.c3d") + std::chrono::seconds(5));
  ASSERT_EQ(run({"batch", "--in", in.string(), "--out", out.string()}).exit_code, 0);
  rows = summary(out / "summary.csv");
  EXPECT_EQ(rows.at("one").at("status"), "up to date");
  EXPECT_EQ(rows.at("two").at("status"), "analysed");
  std::ofstream(dir_ / "p.json") << R"({"hands.stop_ratio": 0.3})";
  ASSERT_EQ(run({"batch", "--in", in.string(), "--out", out.string(), "--params",
                 (dir_ / "p.json").string()})
                .exit_code,
            0);
  EXPECT_EQ(summary(out / "summary.csv").at("one").at("status"), "analysed");
  ASSERT_EQ(run({"batch", "--in", in.string(), "--out", out.string(), "--params",
                 (dir_ / "p.json").string(), "--force"})
                .exit_code,
            0);
  EXPECT_EQ(summary(out / "summary.csv").at("one").at("status"), "analysed");
}

TEST_F(BatchCommand, TwoFoldersOfOneNameAndTheOutputInsideTheInput) {
  const fs::path a = dir_ / "x" / "data", b = dir_ / "y" / "data";
  performance(a, "take", 7);
  performance(b, "take", 8);
  const fs::path out = a / "results";  // inside the first folder
  ASSERT_EQ(
      run({"batch", "--in", a.string() + "/", "--in", b.string(), "--out", out.string()}).exit_code,
      0);
  auto rows = summary(out / "summary.csv");
  ASSERT_EQ(rows.size(), 2u);  // each folder's own pair, never paired across
  EXPECT_EQ(rows.at("data/take").at("status"), "analysed");
  EXPECT_EQ(rows.at("data-2/take").at("status"), "analysed");
  // The summary and the analyses under --out are no inputs of the next run; the method is part of
  // what an output was made from.
  ASSERT_EQ(run({"batch", "--in", a.string(), "--in", b.string(), "--out", out.string()}).exit_code,
            0);
  rows = summary(out / "summary.csv");
  EXPECT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows.at("data/take").at("status"), "up to date");
  ASSERT_EQ(run({"batch", "--in", a.string(), "--in", b.string(), "--out", out.string(), "--method",
                 "motion"})
                .exit_code,
            0);
  EXPECT_EQ(summary(out / "summary.csv").at("data/take").at("status"), "analysed");
}

TEST_F(BatchCommand, AKilledBatchResumesWithNoHalfWrittenFile) {
  const fs::path in = dir_ / "archive", out = dir_ / "out";
  for (int i = 0; i < 5; ++i) performance(in, "take" + std::to_string(i), 20 + i, 45.0);
  // One at a time, killed (SIGKILL: no chance to tidy up) once the first analysis is written.
  const std::string cmd = test::shell_quote(std::string(KP_BIN_DIR) + "/keypose") +
                          " batch --jobs 1 --in " + test::shell_quote(in.string()) + " --out " +
                          test::shell_quote(out.string()) + " >/dev/null 2>&1 & echo $!";
  FILE* shell = ::popen(cmd.c_str(), "r");
  ASSERT_NE(shell, nullptr);
  int pid = 0;
  ASSERT_EQ(std::fscanf(shell, "%d", &pid), 1);
  ::pclose(shell);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(out / "take0.analysis.json") && !fs::exists(out / "take1.analysis.json") &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  // Whatever is there is whole.
  int before = 0;
  for (const auto& e : fs::directory_iterator(out))
    if (e.path().extension() == ".json") {
      EXPECT_NO_THROW(json_of(e.path())) << e.path();
      ++before;
    }
  ASSERT_GE(before, 1);
  const test::ProcessResult r = run({"batch", "--in", in.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = summary(out / "summary.csv");
  ASSERT_EQ(rows.size(), 5u);
  int up_to_date = 0;
  for (const auto& [name, row] : rows) {
    EXPECT_NE(row.at("status"), "failed") << name;
    up_to_date += row.at("status") == "up to date";
    EXPECT_NO_THROW(json_of(out / (name + ".analysis.json"))) << name;
  }
  EXPECT_EQ(up_to_date, before);  // what was finished is not analysed again
}

TEST_F(BatchCommand, ShardsWriteTheirOwnSummariesThatMergeIntoOne) {
  const fs::path in = dir_ / "archive", out = dir_ / "out";
  for (int i = 0; i < 3; ++i) performance(in, "p" + std::to_string(i), 30 + i);
  for (const char* shard : {"1/2", "2/2"})
    ASSERT_EQ(
        run({"batch", "--in", in.string(), "--out", out.string(), "--shard", shard}).exit_code, 0);
  EXPECT_EQ(summary(out / "summary-1-of-2.csv").size(), 2u);  // p0, p2
  EXPECT_EQ(summary(out / "summary-2-of-2.csv").size(), 1u);  // p1
  const test::ProcessResult merged = run({"batch", "--merge-summaries", out.string()});
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  const auto rows = summary(out / "summary.csv");
  EXPECT_EQ(rows.size(), 3u);
  for (const char* name : {"p0", "p1", "p2"}) EXPECT_EQ(rows.at(name).at("status"), "analysed");
  expect_failure({"batch", "--in", in.string(), "--out", out.string(), "--shard", "3/2"}, 2,
                 "--shard");
  expect_failure({"batch", "--out", out.string()}, 2, "--in");
}

TEST_F(BatchCommand, AManifestNamesItsFilesRelativeToItself) {
  const fs::path in = dir_ / "archive", out = dir_ / "out";
  performance(in, "solo", 6);
  std::ofstream(in / "list.csv") << "\xEF\xBB\xBFname,music,motion,offset\n"  // as Excel saves
                                    "first,solo.wav,solo.c3d,0\n"
                                    "\"second, late\",solo.wav,solo.c3d,0.25\n"
                                    "missing,,nothing.c3d,\n";
  const test::ProcessResult r =
      run({"batch", "--manifest", (in / "list.csv").string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto rows = summary(out / "summary.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows.at("first").at("status"), "analysed");
  EXPECT_EQ(rows.at("second, late").at("offset_s"), "0.250");
  EXPECT_EQ(rows.at("missing").at("status"), "failed");
  EXPECT_NE(rows.at("missing").at("error").find("nothing.c3d"), std::string::npos);
  std::ofstream(in / "late.csv") << "music,motion,offset\nsolo.wav,solo.c3d,soon\n";
  ASSERT_EQ(
      run({"batch", "--manifest", (in / "late.csv").string(), "--out", out.string()}).exit_code, 1);
  EXPECT_NE(summary(out / "summary.csv").at("solo").at("error").find("\"soon\""),
            std::string::npos);
  std::ofstream(in / "up.csv") << "name,music\n../../escape,solo.wav\n";
  expect_failure({"batch", "--manifest", (in / "up.csv").string(), "--out", out.string()}, 1,
                 "outside --out");
  std::ofstream(in / "bad.csv") << "music,colour\nsolo.wav,red\n";
  expect_failure({"batch", "--manifest", (in / "bad.csv").string(), "--out", out.string()}, 1,
                 "colour");
}

}  // namespace
}  // namespace kp
