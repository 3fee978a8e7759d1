#include "annotation/pdf_writer.h"

#include <cairo-pdf.h>
#include <cairo.h>
#include <glib.h>
#include <pango/pangocairo.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/version.h"

namespace kp {
namespace {

// Latin in DejaVu Sans; what it lacks (Japanese) falls back to Noto Sans CJK JP first.
constexpr const char* kFontFamilies = "DejaVu Sans,Noto Sans CJK JP";

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// Valid UTF-8 for pango (which refuses anything else), bad bytes as U+FFFD.
std::string valid_utf8(std::string_view text) {
  gchar* valid = g_utf8_make_valid(text.data(), gssize(text.size()));
  std::string out(valid);
  g_free(valid);
  return out;
}

}  // namespace

struct PdfWriter::Cairo {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  PangoLayout* layout = nullptr;
  PangoFontDescription* regular = nullptr;
  PangoFontDescription* bold = nullptr;

  ~Cairo() {
    if (bold) pango_font_description_free(bold);
    if (regular) pango_font_description_free(regular);
    if (layout) g_object_unref(layout);
    if (cr) cairo_destroy(cr);
    if (surface) cairo_surface_destroy(surface);
  }

  // The layout holding `text` at `size` points, ready to measure or show.
  PangoLayout* lay_out(std::string_view text, double size, bool is_bold) {
    PangoFontDescription* font = is_bold ? bold : regular;
    pango_font_description_set_absolute_size(font, size * PANGO_SCALE);
    pango_layout_set_font_description(layout, font);
    const std::string valid = valid_utf8(text);
    pango_layout_set_text(layout, valid.data(), int(valid.size()));
    pango_layout_set_single_paragraph_mode(layout, TRUE);  // a line break shows, on one line
    return layout;
  }
};

PdfWriter::PdfWriter() : cairo_(std::make_unique<Cairo>()) {
  Cairo& c = *cairo_;
  c.surface = cairo_pdf_surface_create_for_stream(append_to_string, &bytes_, width_, height_);
  c.cr = cairo_create(c.surface);
  const std::string creator = std::string("Keypose Studio ") + kProgramVersion;
  cairo_pdf_surface_set_metadata(c.surface, CAIRO_PDF_METADATA_CREATOR, creator.c_str());
  c.layout = pango_cairo_create_layout(c.cr);
  // Metrics as the font designs them (no hinting to a screen's pixel grid): a PDF is scaled.
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  PangoContext* context = pango_layout_get_context(c.layout);
  pango_cairo_context_set_font_options(context, options);
  cairo_font_options_destroy(options);
  // Han characters in their Japanese forms wherever a text does not say otherwise.
  PangoLanguage* japanese = pango_language_from_string("ja");
  pango_context_set_language(context, japanese);
  pango_layout_context_changed(c.layout);
  c.regular = pango_font_description_from_string(kFontFamilies);
  c.bold = pango_font_description_copy(c.regular);
  pango_font_description_set_weight(c.bold, PANGO_WEIGHT_BOLD);
  cairo_set_line_cap(c.cr, CAIRO_LINE_CAP_BUTT);
  cairo_set_line_join(c.cr, CAIRO_LINE_JOIN_MITER);
}

PdfWriter::~PdfWriter() = default;

void PdfWriter::set_title(const std::string& title) {
  cairo_pdf_surface_set_metadata(cairo_->surface, CAIRO_PDF_METADATA_TITLE,
                                 valid_utf8(title).c_str());
}

void PdfWriter::set_date(const std::string& iso8601_utc) {
  cairo_pdf_surface_set_metadata(cairo_->surface, CAIRO_PDF_METADATA_CREATE_DATE,
                                 iso8601_utc.c_str());
}

void PdfWriter::new_page(double width, double height) {
  if (pages_ > 0) cairo_show_page(cairo_->cr);
  width_ = width;
  height_ = height;
  cairo_pdf_surface_set_size(cairo_->surface, width, height);
  ++pages_;
}

void PdfWriter::set_line_width(double w) {
  cairo_set_line_width(cairo_->cr, w);
}

void PdfWriter::fill_and_stroke(bool fill, bool stroke) {
  cairo_t* cr = cairo_->cr;
  if (fill) {
    cairo_set_source_rgb(cr, fill_.r, fill_.g, fill_.b);
    cairo_fill_preserve(cr);
  }
  if (stroke) {
    cairo_set_source_rgb(cr, stroke_.r, stroke_.g, stroke_.b);
    cairo_stroke_preserve(cr);
  }
  cairo_new_path(cr);
}

void PdfWriter::line(double x1, double y1, double x2, double y2) {
  cairo_move_to(cairo_->cr, x1, y1);
  cairo_line_to(cairo_->cr, x2, y2);
  fill_and_stroke(false, true);
}

void PdfWriter::rect(double x, double y, double w, double h, bool fill, bool stroke) {
  cairo_rectangle(cairo_->cr, x, y, w, h);
  fill_and_stroke(fill, stroke);
}

void PdfWriter::polygon(const std::vector<std::pair<double, double>>& points, bool fill,
                        bool stroke) {
  if (points.empty()) return;
  for (const auto& [x, y] : points) cairo_line_to(cairo_->cr, x, y);
  cairo_close_path(cairo_->cr);
  fill_and_stroke(fill, stroke);
}

void PdfWriter::circle(double cx, double cy, double radius, bool fill, bool stroke) {
  cairo_new_sub_path(cairo_->cr);
  cairo_arc(cairo_->cr, cx, cy, radius, 0, 2 * std::numbers::pi);
  fill_and_stroke(fill, stroke);
}

void PdfWriter::text(double x, double y, double size, std::string_view utf8, bool bold) {
  cairo_t* cr = cairo_->cr;
  PangoLayout* layout = cairo_->lay_out(utf8, size, bold);
  cairo_set_source_rgb(cr, fill_.r, fill_.g, fill_.b);
  cairo_move_to(cr, x, y - double(pango_layout_get_baseline(layout)) / PANGO_SCALE);
  pango_cairo_show_layout(cr, layout);
  cairo_new_path(cr);
}

double PdfWriter::text_width(std::string_view utf8, double size, bool bold) const {
  PangoRectangle logical;
  pango_layout_get_extents(cairo_->lay_out(utf8, size, bold), nullptr, &logical);
  return double(logical.width) / PANGO_SCALE;
}

std::string PdfWriter::fit(std::string_view utf8, double size, double max_width, bool bold) const {
  const std::string text = valid_utf8(utf8);
  if (text_width(text, size, bold) <= max_width) return text;
  // Cut at character boundaries: the longest prefix that fits with the ellipsis.
  std::vector<std::size_t> ends;
  for (const char* p = text.c_str(); *p; p = g_utf8_next_char(p))
    ends.push_back(std::size_t(g_utf8_next_char(p) - text.c_str()));
  std::size_t lo = 0, hi = ends.size();  // prefixes of ends[i] bytes; find the largest that fits
  while (lo < hi) {
    const std::size_t mid = (lo + hi + 1) / 2;
    if (text_width(text.substr(0, ends[mid - 1]) + "...", size, bold) <= max_width)
      lo = mid;
    else
      hi = mid - 1;
  }
  return (lo == 0 ? std::string() : text.substr(0, ends[lo - 1])) + "...";
}

std::string PdfWriter::finish() {
  if (!cairo_->surface) throw std::runtime_error("the PDF was already finished");
  if (pages_ == 0) new_page();
  cairo_show_page(cairo_->cr);
  cairo_surface_finish(cairo_->surface);
  const cairo_status_t status = cairo_surface_status(cairo_->surface);
  cairo_ = std::make_unique<Cairo>();  // frees the surface; the bytes are complete
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cairo: ") + cairo_status_to_string(status));
  return std::move(bytes_);
}

void PdfWriter::write(const std::string& path) {
  write_text_atomically(path, finish());
}

}  // namespace kp
