// `keypose evaluate` as a subprocess: scoring an analysis of CMU 143_35 (Macarena, motion only)
// against references built from known times, in each reference format.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "keypose_process.h"

#include "shared_data.h"

namespace kp {
namespace {

namespace fs = std::filesystem;

const std::string kMacarena = std::string(KP_SHARED_DATA_DIR) + "/asf_amc/cmu_dance/143_35.amc";

class EvaluateCommand : public test::CommandTest {
protected:
  void SetUp() override {
    CommandTest::SetUp();
    KP_REQUIRE_SHARED_DATA();  // every test reads the analysis of a real capture
    analysis_ = (dir_ / "a.json").string();
    const auto r = run({"analyze", "--motion", kMacarena, "--out", analysis_});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    a_ = nlohmann::json::parse(test::read_text(analysis_));
  }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream((dir_ / name).string(), std::ios::binary) << text;
    return (dir_ / name).string();
  }
  std::vector<double> music() const { return a_["methods"]["music"].get<std::vector<double>>(); }
  std::string analysis_;
  nlohmann::json a_;
};

TEST_F(EvaluateCommand, PerfectReferenceScoresTheMusicMethodFully) {
  KP_REQUIRE_SHARED_DATA();
  const auto k = music();
  ASSERT_GT(k.size(), 2u);
  nlohmann::json ref = {{"keyposes", nlohmann::json::array()}};
  for (double t : k) ref["keyposes"].push_back({{"time_s", t + 0.01}});
  const std::string path = write("ref.json", ref.dump());
  auto r = run({"evaluate", "--analysis", analysis_, "--reference", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("music-aware"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("baseline"), std::string::npos) << r.out;
  std::ostringstream full;
  full << "100.0% (" << k.size() << "/" << k.size() << ")";
  EXPECT_NE(r.out.find(full.str()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("a quarter of the beat period"), std::string::npos) << r.out;

  r = run({"evaluate", "--analysis", analysis_, "--reference", path, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["music"]["hits"], int(k.size()));
  EXPECT_EQ(j["music"]["false_detections"], 0);
  EXPECT_DOUBLE_EQ(j["music"]["f1"].get<double>(), 1.0);
  EXPECT_NEAR(j["tolerance_s"].get<double>(), 0.25 * a_["tempo"]["period_s"].get<double>(), 1e-12);
  EXPECT_EQ(j["motion"]["detected"], a_["methods"]["motion"].size());
}

TEST_F(EvaluateCommand, ToleranceDecidesAndEveryFormatReads) {
  KP_REQUIRE_SHARED_DATA();
  const auto k = music();
  std::ostringstream csv, labels;
  csv << "label,time_s\n";
  for (std::size_t i = 0; i < k.size(); ++i) {
    csv << "k" << i << "," << k[i] + 0.05 << "\n";
    labels << k[i] + 0.05 << "\t" << k[i] + 0.05 << "\tkeypose\n";
  }
  // ELAN, as the studio imports it: one annotation per key pose, a rejected one to skip.
  std::ostringstream eaf;
  eaf << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ANNOTATION_DOCUMENT FORMAT=\"3.0\">\n"
      << "<HEADER TIME_UNITS=\"milliseconds\"/>\n<TIME_ORDER>\n";
  for (std::size_t i = 0; i <= k.size(); ++i)
    eaf << "<TIME_SLOT TIME_SLOT_ID=\"ts" << i << "\" TIME_VALUE=\""
        << std::llround(1000 * (i < k.size() ? k[i] + 0.05 : k.back() + 3.0)) << "\"/>\n";
  eaf << "</TIME_ORDER>\n<TIER TIER_ID=\"keyposes\">\n";
  for (std::size_t i = 0; i <= k.size(); ++i)
    eaf << "<ANNOTATION><ALIGNABLE_ANNOTATION ANNOTATION_ID=\"a" << i << "\" TIME_SLOT_REF1=\"ts"
        << i << "\" TIME_SLOT_REF2=\"ts" << i << "\"><ANNOTATION_VALUE>"
        << (i < k.size() ? "accepted" : "rejected: not a stop")
        << "</ANNOTATION_VALUE></ALIGNABLE_ANNOTATION></ANNOTATION>\n";
  eaf << "</TIER>\n</ANNOTATION_DOCUMENT>\n";
  for (const std::string& path :
       {write("r.csv", csv.str()), write("r.txt", labels.str()), write("r.eaf", eaf.str())}) {
    auto r = run({"evaluate", "--analysis", analysis_, "--reference", path, "--json", "--tolerance",
                  "0.06"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["music"]["hits"], int(k.size())) << path;
    EXPECT_EQ(nlohmann::json::parse(r.out)["music"]["reference"], int(k.size())) << path;
    r = run({"evaluate", "--analysis", analysis_, "--reference", path, "--json", "--tolerance",
             "0.04"});
    EXPECT_EQ(nlohmann::json::parse(r.out)["music"]["hits"], 0) << path;
  }
}

TEST_F(EvaluateCommand, ErrorsAreOneLineWithTheRightStatus) {
  KP_REQUIRE_SHARED_DATA();
  const std::string ref = write("r.json", "[1.0]");
  auto expect = [&](const std::vector<std::string>& args, int status, const std::string& needle) {
    const auto r = run(args);
    EXPECT_EQ(r.exit_code, status) << r.err;
    ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  };
  expect({"evaluate", "--reference", ref}, 2, "--analysis");
  expect({"evaluate", "--analysis", analysis_}, 2, "--reference");
  expect({"evaluate", "--analysis", analysis_, "--reference", ref, "--tolerance", "-1"}, 2,
         "--tolerance");
  expect({"evaluate", "--analysis", ref, "--reference", ref}, 1, "keypose.analysis/1");
  expect({"evaluate", "--analysis", analysis_, "--reference", write("r.xml", "<x/>")}, 1, "r.xml");
  expect({"evaluate", "--analysis", analysis_, "--reference", write("bad.csv", "time\nx\n")}, 1,
         "line 2");
  expect({"evaluate", "--analysis", (dir_ / "none.json").string(), "--reference", ref}, 1,
         "none.json");
}

}  // namespace
}  // namespace kp
