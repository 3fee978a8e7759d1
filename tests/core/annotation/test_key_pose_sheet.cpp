// The PDF writer and the key pose sheet: a structurally valid PDF (every cross-reference offset
// points at its object), the text that must be on it, Japanese text through the CID font, and
// stick figures from a real capture.
#include <regex>

#include <gtest/gtest.h>

#include "annotation/key_pose_sheet.h"
#include "annotation/pdf_writer.h"
#include "export_fixture.h"
#include "motion/motion_file.h"

namespace kp {
namespace {

// Checks the cross-reference table against the objects, as a reader does when it opens the file.
void expect_valid_pdf(const std::string& pdf) {
  ASSERT_EQ(pdf.rfind("%PDF-1.4\n", 0), 0u);
  ASSERT_EQ(pdf.substr(pdf.size() - 6), "%%EOF\n");
  const std::size_t sx = pdf.rfind("startxref\n");
  ASSERT_NE(sx, std::string::npos);
  const std::size_t xref = std::stoul(pdf.substr(sx + 10));
  ASSERT_EQ(pdf.compare(xref, 5, "xref\n"), 0);
  std::size_t pos = xref + 5;
  const int first = std::stoi(pdf.substr(pos));
  const int count = std::stoi(pdf.substr(pdf.find(' ', pos) + 1));
  EXPECT_EQ(first, 0);
  pos = pdf.find('\n', pos) + 1 + 20;  // skip the free entry
  for (int n = 1; n < count; ++n, pos += 20) {
    const std::size_t offset = std::stoul(pdf.substr(pos, 10));
    const std::string header = std::to_string(n) + " 0 obj\n";
    EXPECT_EQ(pdf.compare(offset, header.size(), header), 0) << "object " << n;
  }
  EXPECT_NE(pdf.find("/Size " + std::to_string(count)), std::string::npos);
  // Every stream's /Length is its real length.
  const std::regex stream("/Length (\\d+) >>\nstream\n");
  for (auto it = std::sregex_iterator(pdf.begin(), pdf.end(), stream); it != std::sregex_iterator();
       ++it) {
    const std::size_t start = std::size_t(it->position() + it->length());
    const std::size_t length = std::stoul((*it)[1]);
    EXPECT_EQ(pdf.compare(start + length, 9, "endstream"), 0);
  }
}

TEST(PdfWriter, TextRunsFontsAndWidths) {
  PdfWriter pdf;
  pdf.set_title("会津磐梯山");
  pdf.text(10, 20, 10, "Key (1) \\ 手 end é");
  const std::string bytes = pdf.bytes();
  expect_valid_pdf(bytes);
  EXPECT_NE(bytes.find("(Key \\(1\\) \\\\ ) Tj"), std::string::npos);
  EXPECT_NE(bytes.find("<624B> Tj"), std::string::npos);        // 手 = U+624B in the CID font
  EXPECT_NE(bytes.find("( end \\351) Tj"), std::string::npos);  // é in WinAnsi
  EXPECT_NE(bytes.find("/Title <FEFF4F1A6D2578D068AF5C71>"), std::string::npos);
  EXPECT_NE(bytes.find("50.57 821.89 Td"), std::string::npos);  // x advanced; y from the top
  EXPECT_DOUBLE_EQ(PdfWriter::text_width("Wi", 10), (944 + 222) / 100.0);
  EXPECT_DOUBLE_EQ(PdfWriter::text_width("手足", 10), 20.0);
  EXPECT_EQ(PdfWriter::fit("abcdef", 10, PdfWriter::text_width("abc...", 10)), "abc...");
  EXPECT_EQ(PdfWriter::fit("手足手足", 10, 25), "手...");
  // Broken UTF-8 does not stop it.
  pdf.text(0, 0, 10, std::string("\xFF\xC3", 2));
  expect_valid_pdf(pdf.bytes());
}

TEST(KeyPoseSheet, HeaderTableAndStrips) {
  const AnnotationDocument d = test::reviewed_document();
  SheetOptions options;
  options.title = "Aizu-bandaisan";
  const std::string pdf = key_pose_sheet_pdf(d, test::reviewed_source(), options);
  expect_valid_pdf(pdf);
  for (const char* text : {"(Aizu-bandaisan) Tj", "(1.216) Tj", "(146) Tj", "(moved) Tj",
                           "(rejected) Tj", "(left_hand, com) Tj", "(Reviewed: 4 / 5   "})
    EXPECT_NE(pdf.find(text), std::string::npos) << text;
  EXPECT_NE(pdf.find("<624B30925408308F305B308B> Tj"), std::string::npos);  // 手を合わせる
  EXPECT_EQ(pdf.find("/Count 1 "), pdf.find("/Count"));                     // one page
  // Japanese labels.
  options.language = "ja";
  const std::string ja = key_pose_sheet_pdf(d, test::reviewed_source(), options);
  expect_valid_pdf(ja);
  EXPECT_NE(ja.find("<53744E0B> Tj"), std::string::npos);  // 却下 (rejected)
  // Many key poses go on to further pages, each valid.
  AnnotationDocument many = d;
  for (int i = 0; i < 120; ++i) {
    KeyPose k;
    k.time_s = 10 + i * 0.7;
    many.insert_key_pose(k);
  }
  const std::string long_sheet = key_pose_sheet_pdf(many, test::reviewed_source(), {});
  expect_valid_pdf(long_sheet);
  EXPECT_EQ(long_sheet.find("/Count 1 "), std::string::npos);
}

TEST(KeyPoseSheet, StickFiguresFromARealCapture) {
  const std::string bvh = std::string(KP_SHARED_DATA_DIR) +
                          "/bvh/bandai_namco_dataset1/dataset-1_dance-short_normal_001.bvh";
  const MotionClip clip = load_motion(bvh);
  AnnotationDocument d = test::reviewed_document();
  d.frame_rate = clip.frame_rate;
  SheetOptions options;
  options.clip = &clip;
  const std::string with = key_pose_sheet_pdf(d, {"", bvh, 0}, options);
  const std::string without = key_pose_sheet_pdf(d, {"", bvh, 0}, {});
  expect_valid_pdf(with);
  // Each of the five key poses adds its bones (left red, right green) to the page.
  const auto count = [](const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_GE(count(with, "0.85 0.15 0.15 RG") - count(without, "0.85 0.15 0.15 RG"), 5u * 4u);
  EXPECT_GE(count(with, "0.10 0.60 0.20 RG") - count(without, "0.10 0.60 0.20 RG"), 5u * 4u);
  EXPECT_NE(with.find("(Pose) Tj"), std::string::npos);
  const auto dir = test::fresh_directory("sheet");
  write_key_pose_sheet((dir / "会津磐梯山.pdf").string(), d, {"", bvh, 0}, options);
  EXPECT_EQ(test::read_file(dir / "会津磐梯山.pdf"), with);
}

}  // namespace
}  // namespace kp
