#pragma once
// Reading a PDF as a user's other tools do, through poppler-utils (pdftotext, pdffonts, pdfinfo,
// pdftoppm): the text on it, its fonts, its pages, and how it renders, optionally with a
// fontconfig that knows only the DejaVu fonts (as on a machine without Japanese fonts).
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "export_fixture.h"

namespace kp::test {

inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline bool has_poppler() {
  return std::system(
             "command -v pdftotext >/dev/null && command -v pdffonts >/dev/null && "
             "command -v pdftoppm >/dev/null && command -v pdfinfo >/dev/null") == 0;
}

// Runs a command; its stdout, or nullopt when it failed.
inline std::optional<std::string> output_of(const std::string& command,
                                            const std::filesystem::path& scratch) {
  const auto out = scratch / "command_output.txt";
  const int status = std::system((command + " >" + quoted(out.string()) + " 2>/dev/null").c_str());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return read_file(out);
}

inline std::string pdf_text(const std::filesystem::path& pdf) {
  return output_of("pdftotext -layout " + quoted(pdf.string()) + " -", pdf.parent_path())
      .value_or("(pdftotext failed)");
}

inline int pdf_pages(const std::filesystem::path& pdf) {
  const std::string info =
      output_of("pdfinfo " + quoted(pdf.string()), pdf.parent_path()).value_or("");
  const std::size_t at = info.find("Pages:");
  return at == std::string::npos ? -1 : std::stoi(info.substr(at + 6));
}

struct PdfFont {
  std::string name;
  bool embedded = false;
  bool subset = false;
};

// pdffonts' table: name type encoding emb sub uni object ID (the name is the first column; emb
// and sub are the 4th and 3rd from the end of each row).
inline std::vector<PdfFont> pdf_fonts(const std::filesystem::path& pdf) {
  std::vector<PdfFont> fonts;
  std::istringstream in(
      output_of("pdffonts " + quoted(pdf.string()), pdf.parent_path()).value_or(""));
  std::string line;
  for (int row = 0; std::getline(in, line); ++row) {
    if (row < 2) continue;  // the header and its underline
    std::vector<std::string> cells;
    std::istringstream words(line);
    for (std::string w; words >> w;) cells.push_back(w);
    if (cells.size() < 7) continue;
    fonts.push_back({cells[0], cells[cells.size() - 5] == "yes", cells[cells.size() - 4] == "yes"});
  }
  return fonts;
}

// Page 1 rendered to a PPM (bytes), at `dpi`; with a fontconfig that has only the DejaVu fonts when
// dejavu_only.
inline std::string render_first_page(const std::filesystem::path& pdf, int dpi, bool dejavu_only) {
  const auto scratch = pdf.parent_path();
  std::string environment;
  if (dejavu_only) {
    const auto conf = scratch / "dejavu-only.conf";
    std::ofstream(conf) << "<?xml version=\"1.0\"?>\n<!DOCTYPE fontconfig SYSTEM \"fonts.dtd\">\n"
                           "<fontconfig>\n  <dir>/usr/share/fonts/truetype/dejavu</dir>\n"
                           "  <cachedir>"
                        << (scratch / "fontconfig-cache").string()
                        << "</cachedir>\n</fontconfig>\n";
    environment = "FONTCONFIG_FILE=" + quoted(conf.string()) + " ";
  }
  const auto out = scratch / (pdf.stem().string() + (dejavu_only ? "-dejavu" : "-normal"));
  const std::string command = environment + "pdftoppm -r " + std::to_string(dpi) +
                              " -f 1 -l 1 -singlefile " + quoted(pdf.string()) + " " +
                              quoted(out.string());
  if (!output_of(command, scratch)) return {};
  return read_file(out.string() + ".ppm");
}

// A binary PPM (P6, 8 bits): its size and the RGB bytes.
struct Pixmap {
  int width = 0, height = 0;
  std::string rgb;
  static Pixmap parse(const std::string& ppm) {
    Pixmap p;
    std::istringstream in(ppm);
    std::string magic;
    int max = 0;
    in >> magic >> p.width >> p.height >> max;
    in.get();
    if (magic != "P6" || max != 255) return {};
    p.rgb = ppm.substr(std::size_t(in.tellg()));
    return p;
  }
  // How many pixels are near (r, g, b).
  int count_near(int r, int g, int b, int tolerance = 40) const {
    int n = 0;
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
      n += std::abs((unsigned char)rgb[i] - r) + std::abs((unsigned char)rgb[i + 1] - g) +
               std::abs((unsigned char)rgb[i + 2] - b) <=
           tolerance;
    return n;
  }
};

}  // namespace kp::test
