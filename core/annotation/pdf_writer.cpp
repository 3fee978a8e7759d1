#include "annotation/pdf_writer.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "annotation/annotation_export.h"
#include "common/atomic_file.h"
#include "common/version.h"

namespace kp {
namespace {

// Helvetica advance widths for ASCII 32..126 in 1/1000 em (Adobe's Helvetica AFM, WinAnsi).
constexpr std::array<int, 95> kHelvetica = {
    278,  278, 355, 556, 556, 889, 667, 191, 333, 333, 389, 584, 278, 333, 278, 278,  // ' '../
    556,  556, 556, 556, 556, 556, 556, 556, 556, 556, 278, 278, 584, 584, 584, 556,  // 0..?
    1015, 667, 667, 722, 722, 667, 611, 778, 722, 278, 500, 667, 556, 833, 722, 778,  // @..O
    667,  778, 722, 667, 611, 722, 667, 944, 667, 667, 611, 278, 278, 278, 469, 556,  // P.._
    333,  556, 556, 500, 556, 556, 278, 556, 556, 222, 222, 500, 222, 833, 556, 556,  // `..o
    556,  556, 333, 500, 278, 556, 500, 722, 500, 500, 500, 334, 260, 334, 584};      // p..~
constexpr double kBoldFactor = 1.06;  // Helvetica-Bold is about this much wider on average

// Decodes UTF-8; malformed bytes become U+FFFD, so no input can stop the writer.
std::vector<uint32_t> code_points(std::string_view s) {
  std::vector<uint32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = s[i];
    int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (extra < 0 || (extra > 0 && i + extra >= s.size())) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    uint32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const unsigned char cc = s[i + k];
      if ((cc & 0xC0) != 0x80) ok = false;
      cp = (cp << 6) | (cc & 0x3F);
    }
    out.push_back(ok ? cp : 0xFFFD);
    i += ok ? extra + 1 : 1;
  }
  return out;
}

bool latin(uint32_t cp) {
  return (cp >= 0x20 && cp < 0x7F) || (cp >= 0xA0 && cp <= 0xFF);
}

double glyph_width(uint32_t cp, bool bold) {
  if (cp >= 0x20 && cp < 0x7F) return kHelvetica[cp - 0x20] * (bold ? kBoldFactor : 1.0);
  if (latin(cp)) return 556;
  return 1000;  // CID font: DW 1000, right for kana and kanji
}

std::string number(double v) {
  return format_decimal(v, 2);
}

std::string latin_string(const std::vector<uint32_t>& run) {
  std::string out = "(";
  for (uint32_t cp : run) {
    if (cp == '(' || cp == ')' || cp == '\\') {
      out += '\\';
      out += char(cp);
    } else if (cp < 0x80) {
      out += char(cp);
    } else {
      char octal[16];
      std::snprintf(octal, sizeof octal, "\\%03o", unsigned(cp));
      out += octal;
    }
  }
  return out + ")";
}

std::string ucs2_hex(const std::vector<uint32_t>& run) {
  std::string out = "<";
  char hex[16];
  for (uint32_t cp : run) {
    std::snprintf(hex, sizeof hex, "%04X",
                  unsigned(cp > 0xFFFF ? 0xFF1F : cp));  // a full-width "?"
    out += hex;
  }
  return out + ">";
}

std::string utf16_text_string(std::string_view utf8) {
  std::string out = "<FEFF";
  char hex[16];
  for (uint32_t cp : code_points(utf8)) {
    if (cp > 0xFFFF) {
      cp -= 0x10000;
      std::snprintf(hex, sizeof hex, "%04X", unsigned(0xD800 + (cp >> 10)));
      out += hex;
      cp = 0xDC00 + (cp & 0x3FF);
    }
    std::snprintf(hex, sizeof hex, "%04X", unsigned(cp));
    out += hex;
  }
  return out + ">";
}

}  // namespace

PdfWriter::Page& PdfWriter::page() {
  if (pages_.empty()) new_page();
  return pages_.back();
}

void PdfWriter::new_page(double width, double height) {
  pages_.push_back({width, height, {}});
}

void PdfWriter::set_stroke(PdfColor c) {
  page().content += number(c.r) + " " + number(c.g) + " " + number(c.b) + " RG\n";
}
void PdfWriter::set_fill(PdfColor c) {
  page().content += number(c.r) + " " + number(c.g) + " " + number(c.b) + " rg\n";
}
void PdfWriter::set_line_width(double w) {
  page().content += number(w) + " w\n";
}

void PdfWriter::line(double x1, double y1, double x2, double y2) {
  page().content +=
      number(x1) + " " + number(flip(y1)) + " m " + number(x2) + " " + number(flip(y2)) + " l S\n";
}

static const char* paint_operator(bool fill, bool stroke) {
  return fill && stroke ? "B" : fill ? "f" : stroke ? "S" : "n";
}

void PdfWriter::rect(double x, double y, double w, double h, bool fill, bool stroke) {
  page().content += number(x) + " " + number(flip(y + h)) + " " + number(w) + " " + number(h) +
                    " re " + paint_operator(fill, stroke) + "\n";
}

void PdfWriter::polygon(const std::vector<std::pair<double, double>>& points, bool fill,
                        bool stroke) {
  if (points.size() < 2) return;
  std::string& c = page().content;
  for (std::size_t i = 0; i < points.size(); ++i)
    c += number(points[i].first) + " " + number(flip(points[i].second)) + (i ? " l " : " m ");
  c += std::string("h ") + paint_operator(fill, stroke) + "\n";
}

void PdfWriter::circle(double cx, double cy, double r, bool fill, bool stroke) {
  // Four cubic Béziers; k = 4/3 (sqrt 2 - 1) puts the midpoints on the circle.
  const double k = 0.5523 * r, y = flip(cy);
  std::string& c = page().content;
  c += number(cx + r) + " " + number(y) + " m ";
  c += number(cx + r) + " " + number(y + k) + " " + number(cx + k) + " " + number(y + r) + " " +
       number(cx) + " " + number(y + r) + " c ";
  c += number(cx - k) + " " + number(y + r) + " " + number(cx - r) + " " + number(y + k) + " " +
       number(cx - r) + " " + number(y) + " c ";
  c += number(cx - r) + " " + number(y - k) + " " + number(cx - k) + " " + number(y - r) + " " +
       number(cx) + " " + number(y - r) + " c ";
  c += number(cx + k) + " " + number(y - r) + " " + number(cx + r) + " " + number(y - k) + " " +
       number(cx + r) + " " + number(y) + " c ";
  c += std::string(paint_operator(fill, stroke)) + "\n";
}

void PdfWriter::text(double x, double y, double size, std::string_view utf8, bool bold) {
  const std::vector<uint32_t> cps = code_points(utf8);
  std::string& c = page().content;
  double pen = x;
  // Runs of one font each: Helvetica for Latin, the CID font for everything else.
  for (std::size_t i = 0; i < cps.size();) {
    const bool is_latin = latin(cps[i]) || cps[i] < 0x20;
    std::vector<uint32_t> run;
    double width = 0;
    for (; i < cps.size() && (latin(cps[i]) || cps[i] < 0x20) == is_latin; ++i) {
      const uint32_t cp = cps[i] < 0x20 ? ' ' : cps[i];  // control characters print as spaces
      run.push_back(cp);
      width += glyph_width(cp, bold) * size / 1000.0;
    }
    const char* font = is_latin ? (bold ? "/F2" : "/F1") : "/F3";
    c += std::string("BT ") + font + " " + number(size) + " Tf " + number(pen) + " " +
         number(flip(y)) + " Td " + (is_latin ? latin_string(run) : ucs2_hex(run)) + " Tj ET\n";
    pen += width;
  }
}

double PdfWriter::text_width(std::string_view utf8, double size, bool bold) {
  double w = 0;
  for (uint32_t cp : code_points(utf8)) w += glyph_width(cp < 0x20 ? ' ' : cp, bold);
  return w * size / 1000.0;
}

std::string PdfWriter::fit(std::string_view utf8, double size, double max_width, bool bold) {
  if (text_width(utf8, size, bold) <= max_width) return std::string(utf8);
  const double budget = max_width - text_width("...", size, bold);
  double w = 0;
  std::size_t end = 0;
  for (std::size_t i = 0; i < utf8.size();) {
    std::size_t next = i + 1;
    while (next < utf8.size() && (static_cast<unsigned char>(utf8[next]) & 0xC0) == 0x80) ++next;
    const auto cps = code_points(utf8.substr(i, next - i));
    w += glyph_width(cps.empty() ? ' ' : cps[0], bold) * size / 1000.0;
    if (w > budget) break;
    end = next;
    i = next;
  }
  return std::string(utf8.substr(0, end)) + "...";
}

std::string PdfWriter::bytes() const {
  std::string out = "%PDF-1.4\n%\xE2\xE3\xCF\xD3\n";
  std::vector<std::size_t> offsets;  // of objects 1..n
  auto object = [&](const std::string& body) {
    offsets.push_back(out.size());
    out += std::to_string(offsets.size()) + " 0 obj\n" + body + "\nendobj\n";
  };
  const int pages = std::max<int>(1, int(pages_.size()));
  const int first_page_object = 9;
  std::string kids;
  for (int i = 0; i < pages; ++i) kids += std::to_string(first_page_object + 2 * i) + " 0 R ";
  object("<< /Type /Catalog /Pages 2 0 R >>");
  object("<< /Type /Pages /Kids [" + kids + "] /Count " + std::to_string(pages) + " >>");
  // The producer is ASCII: a plain string (PDFDocEncoding), readable in the file.
  object("<< /Title " + utf16_text_string(title_) + " /Producer (" + kProgramName + " " +
         kProgramVersion + ") >>");
  object("<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica /Encoding /WinAnsiEncoding >>");
  object("<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica-Bold /Encoding /WinAnsiEncoding >>");
  object(
      "<< /Type /Font /Subtype /Type0 /BaseFont /HeiseiKakuGo-W5 /Encoding /UniJIS-UCS2-H "
      "/DescendantFonts [7 0 R] >>");
  object(
      "<< /Type /Font /Subtype /CIDFontType0 /BaseFont /HeiseiKakuGo-W5 /CIDSystemInfo "
      "<< /Registry (Adobe) /Ordering (Japan1) /Supplement 2 >> /FontDescriptor 8 0 R "
      "/DW 1000 >>");
  object(
      "<< /Type /FontDescriptor /FontName /HeiseiKakuGo-W5 /Flags 4 /FontBBox [-92 -250 1010 "
      "922] /ItalicAngle 0 /Ascent 752 /Descent -221 /CapHeight 737 /StemV 114 >>");
  for (int i = 0; i < pages; ++i) {
    const Page blank;
    const Page& p = i < int(pages_.size()) ? pages_[i] : blank;
    object("<< /Type /Page /Parent 2 0 R /MediaBox [0 0 " + number(p.width) + " " +
           number(p.height) + "] /Resources << /Font << /F1 4 0 R /F2 5 0 R /F3 6 0 R >> >> " +
           "/Contents " + std::to_string(first_page_object + 2 * i + 1) + " 0 R >>");
    object("<< /Length " + std::to_string(p.content.size()) + " >>\nstream\n" + p.content +
           "endstream");
  }
  const std::size_t xref = out.size();
  out += "xref\n0 " + std::to_string(offsets.size() + 1) + "\n0000000000 65535 f \n";
  char entry[32];
  for (std::size_t offset : offsets) {
    std::snprintf(entry, sizeof entry, "%010zu 00000 n \n", offset);
    out += entry;
  }
  out += "trailer\n<< /Size " + std::to_string(offsets.size() + 1) +
         " /Root 1 0 R /Info 3 0 R >>\nstartxref\n" + std::to_string(xref) + "\n%%EOF\n";
  return out;
}

void PdfWriter::write(const std::string& path) const {
  write_text_atomically(path, bytes());
}

}  // namespace kp
