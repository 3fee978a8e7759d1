#pragma once
// Printable PDF pages through cairo (drawing, the PDF file) and pango (text layout and shaping),
// the well-kept libraries Debian ships (libcairo2, libpango-1.0), so that core needs no Qt.
// Coordinates are points (1/72 in) from the page's top-left corner, y downwards, like a screen.
//
// Text is set in DejaVu Sans, with Noto Sans CJK JP (Debian's fonts-noto-cjk) for Japanese;
// pango shapes it (harfbuzz) and cairo embeds a subset of every font used, so the file prints
// the same on a machine without those fonts. The creation date is the caller's (set_date), so
// the same inputs give the same file.
#include <memory>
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

  PdfWriter();
  ~PdfWriter();
  PdfWriter(const PdfWriter&) = delete;
  PdfWriter& operator=(const PdfWriter&) = delete;

  void set_title(const std::string& title);
  void set_date(const std::string& iso8601_utc);  // e.g. "2026-12-14T10:00:00Z"
  void new_page(double width = kA4Width, double height = kA4Height);
  double page_width() const { return width_; }
  double page_height() const { return height_; }
  int page_count() const { return pages_; }

  void set_stroke(PdfColor c) { stroke_ = c; }
  void set_fill(PdfColor c) { fill_ = c; }
  void set_line_width(double w);
  void line(double x1, double y1, double x2, double y2);
  void rect(double x, double y, double w, double h, bool fill, bool stroke);
  void polygon(const std::vector<std::pair<double, double>>& points, bool fill, bool stroke);
  void circle(double cx, double cy, double radius, bool fill, bool stroke);
  // Text in the fill colour with its baseline at y (invalid UTF-8 is shown as U+FFFD).
  void text(double x, double y, double size, std::string_view utf8, bool bold = false);
  // Width of the text as text() sets it.
  double text_width(std::string_view utf8, double size, bool bold = false) const;
  // The longest prefix of utf8 (whole characters) that fits max_width, with "..." when cut.
  std::string fit(std::string_view utf8, double size, double max_width, bool bold = false) const;

  // Ends the document and returns the whole file; nothing can be drawn afterwards. Throws
  // std::runtime_error when cairo failed.
  std::string finish();
  void write(const std::string& path);  // finish(), then atomically; FileError on failure

private:
  struct Cairo;
  void fill_and_stroke(bool fill, bool stroke);
  std::unique_ptr<Cairo> cairo_;
  std::string bytes_;
  PdfColor stroke_, fill_;
  double width_ = kA4Width, height_ = kA4Height;
  int pages_ = 0;
};

}  // namespace kp
