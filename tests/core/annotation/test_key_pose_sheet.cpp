// The PDF writer and the key pose sheet, read as a user's other tools read them (poppler-utils:
// pdftotext, pdffonts, pdftoppm): the text on it in English and Japanese, every font embedded as a
// subset, the same picture on a machine that has only the DejaVu fonts, stick figures from a
// real capture, and pages enough for every key pose. Skipped, saying why, without poppler-utils.
#include <gtest/gtest.h>

#include "annotation/key_pose_sheet.h"
#include "annotation/pdf_writer.h"
#include "export_fixture.h"
#include "motion/motion_file.h"
#include "pdf_tools.h"

#include "shared_data.h"

namespace kp {
namespace {
namespace fs = std::filesystem;

#define REQUIRE_POPPLER() \
  if (!test::has_poppler()) GTEST_SKIP() << "poppler-utils is not installed (pdftotext, pdffonts)"

fs::path written(const std::string& dir_name, const std::string& file, const std::string& bytes) {
  const fs::path path = test::fresh_directory(dir_name) / file;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// Whitespace-insensitive: pdftotext lays text out with spaces of its own.
bool has_text(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

TEST(PdfWriter, WidthsFitAndBadUtf8) {
  PdfWriter pdf;
  EXPECT_GT(pdf.text_width("Wi", 10), pdf.text_width("ii", 10));
  EXPECT_NEAR(pdf.text_width("手足", 10), 20.0, 0.5);  // CJK characters are one em wide
  EXPECT_NEAR(pdf.text_width("Key", 20), 2 * pdf.text_width("Key", 10), 0.01);
  EXPECT_GT(pdf.text_width("Key", 10, true), pdf.text_width("Key", 10, false));
  EXPECT_EQ(pdf.fit("abcdef", 10, pdf.text_width("abc...", 10) + 0.01), "abc...");
  EXPECT_EQ(pdf.fit("abcdef", 10, 1000), "abcdef");
  EXPECT_EQ(pdf.fit("手足手足", 10, pdf.text_width("手...", 10) + 0.01), "手...");
  pdf.new_page();
  pdf.text(10, 20, 10, std::string("bad \xFF\xC3 utf8", 12));  // shown as U+FFFD, no failure
  const std::string bytes = pdf.finish();
  EXPECT_EQ(bytes.rfind("%PDF-", 0), 0u);
  EXPECT_THROW(pdf.finish(), std::runtime_error);
}

TEST(KeyPoseSheet, TextInEnglishAndJapaneseWithEveryFontEmbedded) {
  REQUIRE_POPPLER();
  const AnnotationDocument d = test::reviewed_document();
  SheetOptions options;
  options.title = "会津磐梯山 (female)";
  const fs::path en =
      written("sheet_en", "en.pdf", key_pose_sheet_pdf(d, test::reviewed_source(), options));
  const std::string text = test::pdf_text(en);
  for (const char* what : {"会津磐梯山 (female)", "1.216", "146", "moved", "rejected",
                           "left_hand, com", "Reviewed: 4 / 5", "手を合わせる", "not a stop"})
    EXPECT_TRUE(has_text(text, what)) << what << " not in\n" << text;
  EXPECT_EQ(test::pdf_pages(en), 1);
  options.language = "ja";
  const fs::path ja =
      written("sheet_ja", "ja.pdf", key_pose_sheet_pdf(d, test::reviewed_source(), options));
  const std::string text_ja = test::pdf_text(ja);
  for (const char* what :
       {"会津磐梯山 (female)", "却下", "承認", "確認済み", "時刻 (秒)", "手を合わせる"})
    EXPECT_TRUE(has_text(text_ja, what)) << what << " not in\n" << text_ja;
  for (const fs::path& pdf : {en, ja}) {
    const auto fonts = test::pdf_fonts(pdf);
    ASSERT_GE(fonts.size(), 2u) << pdf;  // a Latin font and a Japanese one at least
    bool japanese = false;
    for (const test::PdfFont& f : fonts) {
      EXPECT_TRUE(f.embedded) << f.name << " in " << pdf;
      EXPECT_TRUE(f.subset) << f.name << " in " << pdf;
      japanese |= f.name.find("CJK") != std::string::npos;
    }
    EXPECT_TRUE(japanese) << "no Japanese font in " << pdf;
  }
}

// The same picture whichever fonts the printing machine has: rendered with every font installed
// and with a fontconfig that knows only DejaVu, the pages are identical. The control, a PDF whose
// Japanese font is not embedded (as the former writer made them), renders differently, so the
// comparison can tell.
TEST(KeyPoseSheet, PrintsTheSameWithOnlyDejaVuInstalled) {
  KP_REQUIRE_SHARED_DATA();
  REQUIRE_POPPLER();
  SheetOptions options;
  options.title = "会津磐梯山 (female)";
  for (const char* language : {"en", "ja"}) {
    options.language = language;
    const fs::path pdf =
        written(std::string("sheet_dejavu_") + language, "sheet.pdf",
                key_pose_sheet_pdf(test::reviewed_document(), test::reviewed_source(), options));
    const std::string normal = test::render_first_page(pdf, 72, false);
    const std::string dejavu = test::render_first_page(pdf, 72, true);
    ASSERT_FALSE(normal.empty());
    EXPECT_TRUE(normal == dejavu) << language << ": the renders differ";
  }
  // The control: 手 in the standard CID font HeiseiKakuGo-W5, not embedded.
  std::string control = "%PDF-1.4\n";
  std::vector<std::size_t> offsets;
  const auto object = [&](const std::string& body) {
    offsets.push_back(control.size());
    control += std::to_string(offsets.size()) + " 0 obj\n" + body + "\nendobj\n";
  };
  const std::string content = "BT /F1 72 Tf 20 20 Td <624B> Tj ET";
  object("<< /Type /Catalog /Pages 2 0 R >>");
  object("<< /Type /Pages /Kids [3 0 R] /Count 1 >>");
  object(
      "<< /Type /Page /Parent 2 0 R /MediaBox [0 0 120 120] /Resources << /Font << /F1 4 0 R "
      ">> >> /Contents 6 0 R >>");
  object(
      "<< /Type /Font /Subtype /Type0 /BaseFont /HeiseiKakuGo-W5 /Encoding /UniJIS-UCS2-H "
      "/DescendantFonts [5 0 R] >>");
  object(
      "<< /Type /Font /Subtype /CIDFontType0 /BaseFont /HeiseiKakuGo-W5 /CIDSystemInfo << "
      "/Registry (Adobe) /Ordering (Japan1) /Supplement 2 >> /DW 1000 >>");
  object("<< /Length " + std::to_string(content.size()) + " >>\nstream\n" + content +
         "\nendstream");
  const std::size_t xref = control.size();
  control += "xref\n0 7\n0000000000 65535 f \n";
  for (std::size_t o : offsets) {
    char entry[21];
    std::snprintf(entry, sizeof entry, "%010zu 00000 n \n", o);
    control += entry;
  }
  control += "trailer\n<< /Size 7 /Root 1 0 R >>\nstartxref\n" + std::to_string(xref) + "\n%%EOF\n";
  const fs::path pdf = written("sheet_dejavu_control", "control.pdf", control);
  const std::string normal = test::render_first_page(pdf, 72, false);
  ASSERT_FALSE(normal.empty());
  EXPECT_FALSE(normal == test::render_first_page(pdf, 72, true))
      << "the control renders the same without Japanese fonts: the comparison cannot tell";
}

TEST(KeyPoseSheet, StickFiguresFromARealCaptureAndPagesForManyKeyPoses) {
  KP_REQUIRE_SHARED_DATA();
  REQUIRE_POPPLER();
  const std::string bvh = std::string(KP_SHARED_DATA_DIR) +
                          "/bvh/bandai_namco_dataset1/dataset-1_dance-short_normal_001.bvh";
  if (!fs::exists(bvh)) GTEST_SKIP() << "the shared test data is not there: " << bvh;
  const MotionClip clip = load_motion(bvh);
  AnnotationDocument d = test::reviewed_document();
  d.frame_rate = clip.frame_rate;
  SheetOptions options;
  options.clip = &clip;
  const fs::path dir = test::fresh_directory("sheet_figures");
  write_key_pose_sheet((dir / "会津磐梯山.pdf").string(), d, {"", bvh, 0}, options);
  const std::string without = key_pose_sheet_pdf(d, {"", bvh, 0}, {});
  std::ofstream(dir / "without.pdf", std::ios::binary) << without;
  // The figures' bones: the dancer's left red, right green (core/annotation/key_pose_sheet.cpp).
  const auto with_px =
      test::Pixmap::parse(test::render_first_page(dir / "会津磐梯山.pdf", 100, false));
  const auto without_px =
      test::Pixmap::parse(test::render_first_page(dir / "without.pdf", 100, false));
  ASSERT_GT(with_px.width, 0);
  EXPECT_GT(with_px.count_near(217, 38, 38), without_px.count_near(217, 38, 38) + 5 * 20);
  EXPECT_GT(with_px.count_near(26, 153, 51), without_px.count_near(26, 153, 51) + 5 * 20);
  EXPECT_TRUE(has_text(test::pdf_text(dir / "会津磐梯山.pdf"), "Pose"));
  // Many key poses go on to further pages.
  AnnotationDocument many = d;
  for (int i = 0; i < 120; ++i) {
    KeyPose k;
    k.time_s = 10 + i * 0.7;
    many.insert_key_pose(k);
  }
  std::ofstream(dir / "many.pdf", std::ios::binary) << key_pose_sheet_pdf(many, {}, {});
  EXPECT_GE(test::pdf_pages(dir / "many.pdf"), 3);
  EXPECT_TRUE(has_text(test::pdf_text(dir / "many.pdf"), "93.300"));  // the last one is there
}

}  // namespace
}  // namespace kp
