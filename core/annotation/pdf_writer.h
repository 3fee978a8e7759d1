#pragma once
// A small PDF 1.4 writer for printable sheets (no Qt in core): pages of lines, rectangles,
// polygons, circles and text. Coordinates are points (1/72 in) from the page's TOP-left corner,
// y downwards, like a screen; the writer converts to PDF's bottom-left origin.
//
// Text: Latin (ASCII and Latin-1) is set in the standard Helvetica fonts; everything else
// (Japanese notes, titles) in the Adobe-Japan1 CID font HeiseiKakuGo-W5 through the predefined
// UniJIS-UCS2-H CMap, which PDF readers map to an installed Japanese font without embedding one
// (PDF 1.4 reference, 5.6.4 and 5.9). Content streams are not compressed: the files stay small
// and readable, and no compression library is needed.
#include <string>
#include <string_view>
#include <vector>

namespace kp {

struct PdfColor {
  double r = 0, g = 0, b = 0;  // 0..1
};

class PdfWriter {
public:
  static constexpr double kA4Width = 595.276, kA4Height = 841.890;

  void set_title(std::string title) { title_ = std::move(title); }
  void new_page(double width = kA4Width, double height = kA4Height);
  double page_width() const { return pages_.empty() ? kA4Width : pages_.back().width; }
  double page_height() const { return pages_.empty() ? kA4Height : pages_.back().height; }
  int page_count() const { return int(pages_.size()); }

  void set_stroke(PdfColor c);
  void set_fill(PdfColor c);
  void set_line_width(double w);
  void line(double x1, double y1, double x2, double y2);
  void rect(double x, double y, double w, double h, bool fill, bool stroke);
  void polygon(const std::vector<std::pair<double, double>>& points, bool fill, bool stroke);
  void circle(double cx, double cy, double radius, bool fill, bool stroke);
  // Text with its baseline at y. Characters outside the Basic Multilingual Plane become '?'.
  void text(double x, double y, double size, std::string_view utf8, bool bold = false);
  // Width of the text as text() sets it (Helvetica's metrics; 1 em for CJK characters).
  static double text_width(std::string_view utf8, double size, bool bold = false);
  // The longest prefix of utf8 (whole characters) that fits max_width, with "..." when cut.
  static std::string fit(std::string_view utf8, double size, double max_width, bool bold = false);

  std::string bytes() const;                  // the whole file
  void write(const std::string& path) const;  // atomically; FileError on failure

private:
  struct Page {
    double width = kA4Width, height = kA4Height;
    std::string content;  // the page's content stream
  };
  Page& page();
  double flip(double y) { return page().height - y; }
  std::string title_;
  std::vector<Page> pages_;
};

}  // namespace kp
