#include "annotation/key_pose_sheet.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include "annotation/key_pose_status_style.h"
#include "annotation/pdf_writer.h"
#include "annotation/reference_import.h"
#include "annotation/stick_figure.h"
#include "common/atomic_file.h"
#include "common/version.h"
#include "motion/body_model.h"

namespace kp {
namespace {

constexpr double kMargin = 36.0;
constexpr double kFigureBox = 40.0;

struct Labels {
  const char* title;
  const char* music;
  const char* motion;
  const char* none;
  const char* detected_by;
  const char* beat_period;
  const char* reviewed;
  const char* reference;
  const char* score;
  const char* structure;
  std::array<const char*, 7> columns;
  std::array<const char*, kKeyPoseStatusCount> statuses;
};

const Labels kEnglish = {"Key poses",
                         "Music",
                         "Motion",
                         "(none)",
                         "Detected by",
                         "Beat period",
                         "Reviewed",
                         "Reference",
                         "detection rate %1, false detections %2, F1 %3",
                         "Structure",
                         {"#", "Pose", "Time (s)", "Frame", "Status", "Parts", "Note"},
                         {"detected", "accepted", "moved", "rejected", "added"}};
const Labels kJapanese = {"キーポーズ一覧",
                          "音楽",
                          "モーション",
                          "(なし)",
                          "検出",
                          "拍の周期",
                          "確認済み",
                          "正解データ",
                          "検出率 %1、過検出 %2、F1 %3",
                          "構造",
                          {"番号", "姿勢", "時刻 (秒)", "フレーム", "状態", "部位", "メモ"},
                          {"未確認", "承認", "移動", "却下", "追加"}};

PdfColor pdf_color(StatusRgb c) {
  return {c.r / 255.0, c.g / 255.0, c.b / 255.0};
}

// The status's mark as core/annotation/key_pose_status_style.h draws it everywhere: its own shape
// as well as its colour, so the sheet reads in black and white.
void marker(PdfWriter& pdf, KeyPoseStatus s, double x, double y, double r) {
  const KeyPoseStatusStyle& style = key_pose_status_style(s);
  pdf.set_stroke(pdf_color(style.colour));
  pdf.set_fill(pdf_color(style.fill));
  pdf.set_line_width(1.2);
  switch (style.shape) {
    case StatusMarkShape::Ring:  // filled white
    case StatusMarkShape::Disc:
      pdf.circle(x, y, r, true, true);
      break;
    case StatusMarkShape::Diamond:
      pdf.polygon({{x, y - r * 1.15}, {x + r * 1.15, y}, {x, y + r * 1.15}, {x - r * 1.15, y}},
                  true, true);
      break;
    case StatusMarkShape::Square:
      pdf.rect(x - r * 0.9, y - r * 0.9, r * 1.8, r * 1.8, true, true);
      break;
    case StatusMarkShape::Cross:
      pdf.set_line_width(1.5);
      pdf.line(x - r, y - r, x + r, y + r);
      pdf.line(x - r, y + r, x + r, y - r);
      break;
  }
}

std::string replace_args(std::string text, const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string token = "%" + std::to_string(i + 1);
    const std::size_t at = text.find(token);
    if (at != std::string::npos) text.replace(at, token.size(), args[i]);
  }
  return text;
}

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

double sheet_duration(const AnnotationDocument& d) {
  double end = d.duration_s;
  for (const KeyPose& k : d.key_poses()) end = std::max(end, k.time_s);
  for (const Beat& b : d.beats()) end = std::max(end, b.time_s);
  return std::max(1.0, std::ceil(end));
}

class SheetLayout {
public:
  SheetLayout(const AnnotationDocument& d, const ExportSource& source, const SheetOptions& o)
      : d_(d), source_(source), options_(o), l_(o.language == "ja" ? kJapanese : kEnglish) {
    pdf_.set_title(o.title.empty() ? l_.title : o.title);
    // The same inputs give the same file: the date is the detection's, not the export's.
    pdf_.set_date(d.provenance.date.empty() ? "1970-01-01T00:00:00Z" : d.provenance.date);
    prepare_figures();
  }

  std::string build() {
    pdf_.new_page();
    header();
    strips();
    table();
    return pdf_.finish();
  }

private:
  void prepare_figures() {
    if (!options_.clip || options_.clip->frame_rate <= 0) return;
    try {
      const BodyModel body = BodyModel::detect(*options_.clip);
      for (const KeyPose& k : d_.key_poses()) {
        const int frame =
            int(std::lround((k.time_s - options_.clip->start_time_s) * options_.clip->frame_rate));
        figures_.push_back(stick_figure_at(*options_.clip, body, frame));
        if (figures_.back())
          extent_ = std::max({extent_, figures_.back()->max_u - figures_.back()->min_u,
                              figures_.back()->max_v - figures_.back()->min_v});
      }
    } catch (const std::exception&) {
      figures_.clear();  // no body model: a sheet without figures, not no sheet
    }
  }

  void header() {
    y_ = kMargin + 16;
    pdf_.set_fill({0, 0, 0});
    pdf_.text(kMargin, y_, 16, options_.title.empty() ? l_.title : options_.title, true);
    y_ += 18;
    auto info = [&](const std::string& line) {
      pdf_.text(kMargin, y_, 8.5, pdf_.fit(line, 8.5, pdf_.page_width() - 2 * kMargin));
      y_ += 11;
    };
    info(std::string(l_.music) + ": " +
         (source_.music_path.empty() ? l_.none : source_.music_path));
    info(std::string(l_.motion) + ": " +
         (source_.motion_path.empty() ? l_.none : source_.motion_path) +
         (d_.frame_rate > 0 ? "  (" + format_decimal(d_.frame_rate, 1) + " fps)" : ""));
    info(std::string(l_.detected_by) + ": " + d_.provenance.method + ", Keypose Studio " +
         d_.provenance.program_version + ", " + d_.provenance.date + "   " + l_.beat_period + ": " +
         format_decimal(d_.beat_period_s, 3) + " s" +
         (d_.beat_period_s > 0 ? " (" + format_decimal(60.0 / d_.beat_period_s, 1) + " BPM)" : ""));
    std::string counts = std::string(l_.reviewed) + ": " + std::to_string(d_.reviewed_count()) +
                         " / " + std::to_string(d_.key_poses().size()) + "   ";
    for (int s = 0; s < kKeyPoseStatusCount; ++s) {
      const auto n = std::count_if(d_.key_poses().begin(), d_.key_poses().end(),
                                   [&](const KeyPose& k) { return int(k.status) == s; });
      counts += std::string(l_.statuses[s]) + " " + std::to_string(n) + "  ";
    }
    info(counts);
    if (d_.reference) {
      const KeyPoseScore score = score_against_reference(d_);
      info(std::string(l_.reference) + ": " +
           std::filesystem::path(d_.reference->source_path).filename().string() + "  " +
           replace_args(
               l_.score,
               {format_decimal(100 * score.detection_rate, 0) + "% (" + std::to_string(score.hits) +
                    "/" + std::to_string(score.reference_count) + ")",
                std::to_string(score.false_detections), format_decimal(score.f1, 2)}));
    }
    if (!d_.structure.empty()) {
      // The structure string, then each class the master named: "A 手拍子".
      std::string line = std::string(l_.structure) + ": " + structure_text(d_.structure);
      std::vector<std::string> named;
      for (const StructurePrimitive& p : d_.structure) {
        const std::string title = p.label + " " + p.name;
        if (!p.name.empty() && std::find(named.begin(), named.end(), title) == named.end())
          named.push_back(title);
      }
      for (const std::string& n : named) line += "   " + n;
      info(line);
    }
    // Legend: every status with its shape.
    double x = kMargin;
    y_ += 4;
    for (int s = 0; s < kKeyPoseStatusCount; ++s) {
      marker(pdf_, KeyPoseStatus(s), x + 4, y_ - 3, 3.5);
      pdf_.set_fill({0, 0, 0});
      pdf_.text(x + 11, y_, 8.5, l_.statuses[s]);
      x += 20 + pdf_.text_width(l_.statuses[s], 8.5);
    }
    y_ += 14;
  }

  void strips() {
    const double duration = sheet_duration(d_), per = std::max(1.0, options_.seconds_per_strip);
    const int rows = int(std::ceil(duration / per));
    const double x0 = kMargin + 4, width = pdf_.page_width() - 2 * kMargin - 8;
    for (int r = 0; r < rows; ++r) {
      if (y_ + 40 > pdf_.page_height() - kMargin) {
        pdf_.new_page();
        y_ = kMargin + 10;
      }
      const double t0 = r * per, axis = y_ + 20;
      auto x_of = [&](double t) { return x0 + (t - t0) / per * width; };
      pdf_.set_stroke({0.75, 0.75, 0.75});
      pdf_.set_line_width(0.5);
      for (const Beat& b : d_.beats()) {
        if (b.time_s < t0 || b.time_s > t0 + per) continue;
        pdf_.set_stroke(b.edited ? PdfColor{0.1, 0.2, 0.6} : PdfColor{0.75, 0.75, 0.75});
        pdf_.line(x_of(b.time_s), axis - 16, x_of(b.time_s), axis);
      }
      pdf_.set_stroke({0, 0, 0});
      pdf_.line(x0, axis, x0 + width, axis);
      pdf_.set_fill({0, 0, 0});
      for (int s = int(t0); s <= int(t0 + per); ++s) {
        pdf_.line(x_of(s), axis, x_of(s), axis + (s % 5 == 0 ? 4 : 2));
        if (s % 5 == 0) pdf_.text(x_of(s) - 3, axis + 11, 7, std::to_string(s));
      }
      // Each primitive's class above its middle.
      pdf_.set_fill({0.25, 0.25, 0.25});
      for (const StructurePrimitive& p : d_.structure) {
        const double middle = 0.5 * (p.start_s + p.end_s);
        if (middle < t0 || middle > t0 + per) continue;
        const std::string label = p.mirrored ? p.label + "'" : p.label;
        pdf_.text(x_of(middle) - 0.5 * pdf_.text_width(label, 6.5), axis - 17, 6.5, label);
      }
      for (const KeyPose& k : d_.key_poses())
        if (k.time_s >= t0 && k.time_s <= t0 + per)
          marker(pdf_, k.status, x_of(k.time_s), axis - 8, 3.5);
      y_ += 40;
    }
    y_ += 6;
  }

  void table_header(const std::array<double, 8>& x) {
    pdf_.set_fill({0.92, 0.92, 0.92});
    pdf_.rect(kMargin, y_ - 10, pdf_.page_width() - 2 * kMargin, 14, true, false);
    pdf_.set_fill({0, 0, 0});
    for (int c = 0; c < 7; ++c) {
      if (c == 1 && figures_.empty()) continue;
      pdf_.text(x[c] + 2, y_, 8, l_.columns[c], true);
    }
    y_ += 10;
  }

  void figure(const StickFigure& f, double left, double top) {
    const double scale = (kFigureBox - 4) / std::max(extent_, 0.1);
    const double cu = (f.min_u + f.max_u) / 2, cv = (f.min_v + f.max_v) / 2;
    const double cx = left + kFigureBox / 2, cy = top + kFigureBox / 2;
    pdf_.set_line_width(1.0);
    for (const StickFigure::Bone& b : f.bones) {
      // Left red, right green (Vicon, Mokka); the centre line dark grey.
      pdf_.set_stroke(b.side == StickFigure::Side::Left    ? PdfColor{0.85, 0.15, 0.15}
                      : b.side == StickFigure::Side::Right ? PdfColor{0.10, 0.60, 0.20}
                                                           : PdfColor{0.25, 0.25, 0.25});
      pdf_.line(cx + (b.u1 - cu) * scale, cy - (b.v1 - cv) * scale, cx + (b.u2 - cu) * scale,
                cy - (b.v2 - cv) * scale);
    }
  }

  void table() {
    const bool figures = !figures_.empty();
    const double row = figures ? kFigureBox + 4 : 14;
    std::array<double, 8> x;
    x[0] = kMargin;
    x[1] = x[0] + 24;
    x[2] = x[1] + (figures ? kFigureBox + 8 : 0);
    x[3] = x[2] + 52;
    x[4] = x[3] + 44;
    x[5] = x[4] + 64;
    x[6] = x[5] + 130;
    x[7] = pdf_.page_width() - kMargin;
    y_ += 6;
    table_header(x);
    for (std::size_t i = 0; i < d_.key_poses().size(); ++i) {
      if (y_ + row > pdf_.page_height() - kMargin) {
        pdf_.new_page();
        y_ = kMargin + 10;
        table_header(x);
      }
      const KeyPose& k = d_.key_poses()[i];
      const double top = y_, base = y_ + (figures ? row / 2 + 3 : 9);
      if (figures && i < figures_.size() && figures_[i]) figure(*figures_[i], x[1], top);
      pdf_.set_fill({0, 0, 0});
      pdf_.text(x[0] + 2, base, 8, std::to_string(i + 1));
      pdf_.text(x[2] + 2, base, 8, format_decimal(k.time_s, 3));
      const int frame = d_.frame_of(k.time_s);
      pdf_.text(x[3] + 2, base, 8, frame >= 0 ? std::to_string(frame) : "-");
      marker(pdf_, k.status, x[4] + 5, base - 3, 3.2);
      pdf_.set_fill({0, 0, 0});
      pdf_.text(x[4] + 12, base, 8, l_.statuses[int(k.status)]);
      pdf_.text(x[5] + 2, base, 7.5, pdf_.fit(joined(k.parts), 7.5, x[6] - x[5] - 4));
      pdf_.text(x[6] + 2, base, 8, pdf_.fit(k.note, 8, x[7] - x[6] - 4));
      pdf_.set_stroke({0.85, 0.85, 0.85});
      pdf_.set_line_width(0.4);
      pdf_.line(kMargin, top + row, x[7], top + row);
      y_ += row;
    }
  }

  const AnnotationDocument& d_;
  const ExportSource& source_;
  const SheetOptions& options_;
  const Labels& l_;
  PdfWriter pdf_;
  std::vector<std::optional<StickFigure>> figures_;
  double extent_ = 0.0;
  double y_ = 0.0;
};

}  // namespace

std::string key_pose_sheet_pdf(const AnnotationDocument& document, const ExportSource& source,
                               const SheetOptions& options) {
  return SheetLayout(document, source, options).build();
}

void write_key_pose_sheet(const std::string& path, const AnnotationDocument& document,
                          const ExportSource& source, const SheetOptions& options) {
  write_text_atomically(path, key_pose_sheet_pdf(document, source, options));
}

}  // namespace kp
