// Golden files: every text exporter's output for a fixed document, byte for byte. To regenerate
// after a deliberate format change: KP_UPDATE_GOLDEN=1 ./test_annotation, then review the diff.
#include <clocale>
#include <cstdlib>
#include <locale>

#include <gtest/gtest.h>

#include "common/version.h"
#include "export_fixture.h"

namespace kp {
namespace {

const std::filesystem::path kGolden = std::filesystem::path(KP_SOURCE_DIR) / "tests/core/annotation/golden";
constexpr const char* kVersionToken = "@PROGRAM_VERSION@";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size())
    text.replace(at, from.size(), to);
  return text;
}

void expect_golden(const std::string& name, const std::string& actual) {
  const auto path = kGolden / name;
  if (std::getenv("KP_UPDATE_GOLDEN")) {
    std::ofstream(path, std::ios::binary) << replaced(actual, kProgramVersion, kVersionToken);
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const std::string expected = replaced(test::read_file(path), kVersionToken, kProgramVersion);
  EXPECT_EQ(actual, expected) << "golden file " << path;
}

TEST(ExportGolden, Csv) { expect_golden("keyposes.csv", key_poses_csv(test::reviewed_document())); }

TEST(ExportGolden, Json) {
  expect_golden("keyposes.json", key_poses_json(test::reviewed_document(), test::reviewed_source()));
}

TEST(ExportGolden, AudacityLabels) {
  expect_golden("keyposes_audacity.txt", audacity_labels(test::reviewed_document()));
}

TEST(ExportGolden, Elan) {
  expect_golden("keyposes.eaf", elan_eaf(test::reviewed_document(), test::reviewed_source()));
}

// A decimal comma in the C++ global locale (and in the C locale, where one is installed) must not
// change a byte.
struct DecimalComma : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

TEST(ExportGolden, DecimalPointIgnoresTheLocale) {
  const AnnotationDocument d = test::reviewed_document();
  const std::string csv = key_poses_csv(d), json = key_poses_json(d, test::reviewed_source());
  const std::string labels = audacity_labels(d), eaf = elan_eaf(d, test::reviewed_source());
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8"})
    if (std::setlocale(LC_ALL, name)) break;
  std::locale::global(std::locale(std::locale::classic(), new DecimalComma));
  EXPECT_EQ(key_poses_csv(d), csv);
  EXPECT_EQ(audacity_labels(d), labels);
  EXPECT_EQ(elan_eaf(d, test::reviewed_source()), eaf);
  EXPECT_EQ(key_poses_json(d, test::reviewed_source()), json);
  EXPECT_EQ(format_decimal(1234.5, 3), "1234.500");
  EXPECT_EQ(format_decimal(-0.0000001, 3), "0.000");
  std::setlocale(LC_ALL, "C");
  std::locale::global(std::locale::classic());
}

}  // namespace
}  // namespace kp
