// C3D reader after the c3d.org specification: the 512-byte header, the parameter section and the
// 3D point data, for all three processor types and both integer (scaled by POINT:SCALE) and
// floating-point storage. Analog samples interleaved after each frame's points are skipped.
// A point whose residual word is negative is invalid (a gap, NaN here).
#include <algorithm>
#include <cmath>
#include <functional>

#include "common/file_error.h"
#include "motion/c3d_parameters.h"
#include "motion/file_bytes.h"
#include "motion/large_buffer.h"
#include "motion/motion_readers.h"

namespace kp {

namespace {

using c3d::Processor;

std::string units_label_of(const std::string& units, double& to_metres) {
  std::string u;
  for (char c : units) u += char(std::tolower(static_cast<unsigned char>(c)));
  if (u == "mm") return to_metres = 0.001, "mm";
  if (u == "cm") return to_metres = 0.01, "cm";
  if (u == "m") return to_metres = 1.0, "m";
  if (u == "in" || u == "inch" || u == "inches") return to_metres = 0.0254, "in";
  return {};
}

// Frame count: TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD (two 16-bit words each, low first)
// hold counts beyond the header's 16-bit first/last frame words. (The count is then checked
// against the bytes the file really holds.)
long long frame_count(const c3d::Parameters& params, long long header_first,
                      long long header_last) {
  const auto s0 = params.number("TRIAL", "ACTUAL_START_FIELD", 0);
  const auto s1 = params.number("TRIAL", "ACTUAL_START_FIELD", 1);
  const auto e0 = params.number("TRIAL", "ACTUAL_END_FIELD", 0);
  const auto e1 = params.number("TRIAL", "ACTUAL_END_FIELD", 1);
  if (s0 && s1 && e0 && e1) {
    const auto word = [](double v) { return (long long)(uint16_t(int16_t(v))); };
    const long long first = word(*s0) + word(*s1) * 65536;
    const long long last = word(*e0) + word(*e1) * 65536;
    if (last >= first && first >= 0) return last - first + 1;
  }
  // Vicon Nexus also writes the count as a float, POINT:LONG_FRAMES.
  if (const auto long_frames = params.number("POINT", "LONG_FRAMES");
      long_frames && *long_frames > 65535 && *long_frames < 2e9)
    return (long long)*long_frames;
  return header_last - header_first + 1;
}

// The number of the first frame: TRIAL:ACTUAL_START_FIELD (two 16-bit words) or header word 4.
long long first_frame_number(const c3d::Parameters& params, long long header_first) {
  const auto s0 = params.number("TRIAL", "ACTUAL_START_FIELD", 0);
  const auto s1 = params.number("TRIAL", "ACTUAL_START_FIELD", 1);
  if (s0 && s1) {
    const auto word = [](double v) { return (long long)(uint16_t(int16_t(v))); };
    if (const long long first = word(*s0) + word(*s1) * 65536; first >= 1) return first;
  }
  return std::max(1LL, header_first);
}

void read_events(const c3d::Parameters& params, MotionClip& clip) {
  const std::vector<std::string> labels = params.strings("EVENT", "LABELS");
  const std::vector<std::string> contexts = params.strings("EVENT", "CONTEXTS");
  const c3d::Parameter* times = params.find("EVENT", "TIMES");
  if (!times || times->type != 4) return;
  std::size_t used = times->element_count() / 2;
  if (const auto u = params.number("EVENT", "USED"))
    used = std::min(used, std::size_t(std::max(0.0, *u)));
  for (std::size_t i = 0; i < used; ++i) {
    const auto minutes = params.number("EVENT", "TIMES", 2 * i);
    const auto seconds = params.number("EVENT", "TIMES", 2 * i + 1);
    if (!minutes || !seconds || !std::isfinite(*minutes) || !std::isfinite(*seconds)) continue;
    MotionEvent e;
    e.label = i < labels.size() ? labels[i] : "Event";
    e.context = i < contexts.size() ? contexts[i] : "";
    e.time_s = *minutes * 60.0 + *seconds;
    clip.events.push_back(std::move(e));
  }
}

// Labels: POINT:LABELS, then LABELS2, LABELS3... for files with more than 255 points.
std::vector<std::string> point_labels(const c3d::Parameters& params, int points) {
  std::vector<std::string> labels = params.strings("POINT", "LABELS");
  for (int k = 2; int(labels.size()) < points && k < 1000; ++k) {
    const std::vector<std::string> more = params.strings("POINT", "LABELS" + std::to_string(k));
    if (more.empty()) break;
    labels.insert(labels.end(), more.begin(), more.end());
  }
  labels.resize(std::size_t(points));
  for (int i = 0; i < points; ++i)
    if (labels[std::size_t(i)].empty()) labels[std::size_t(i)] = "Point" + std::to_string(i + 1);
  return labels;
}

// Points of every frame into clip.xyz (NaN for invalid points). One loop per storage kind and
// processor type, so that the byte order is decided once, not per value.
// Every 4096 frames the bytes decoded so far are given back (MappedFile::release_before).
template <Processor proc, bool is_float>
void decode(const unsigned char* data, std::size_t frame_bytes, float scale, MotionClip& clip,
            const std::function<void(const unsigned char*)>& done_before) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const int points = clip.point_count();
  float* out = clip.xyz.data();
  for (int f = 0; f < clip.frame_count; ++f) {
    if ((f & 4095) == 0) done_before(data + std::size_t(f) * frame_bytes);
    const unsigned char* p = data + std::size_t(f) * frame_bytes;
    for (int i = 0; i < points; ++i, out += 3) {
      float x, y, z;
      bool invalid;
      if constexpr (is_float) {
        x = c3d::f32(p, proc), y = c3d::f32(p + 4, proc), z = c3d::f32(p + 8, proc);
        invalid = !(c3d::f32(p + 12, proc) >= 0.0f) || !std::isfinite(x) || !std::isfinite(y) ||
                  !std::isfinite(z);
        p += 16;
      } else {
        x = c3d::i16(p, proc) * scale, y = c3d::i16(p + 2, proc) * scale,
        z = c3d::i16(p + 4, proc) * scale;
        invalid = c3d::i16(p + 6, proc) < 0;
        p += 8;
      }
      // Old writers mark a missing point by zero coordinates alone.
      invalid = invalid || (x == 0.0f && y == 0.0f && z == 0.0f);
      out[0] = invalid ? nan : x, out[1] = invalid ? nan : y, out[2] = invalid ? nan : z;
    }
  }
}

void decode_points(const unsigned char* data, std::size_t frame_bytes, Processor proc,
                   const std::function<void(const unsigned char*)>& done_before, bool is_float,
                   float scale, MotionClip& clip) {
  switch (proc) {
    case Processor::Intel:
      return is_float
                 ? decode<Processor::Intel, true>(data, frame_bytes, scale, clip, done_before)
                 : decode<Processor::Intel, false>(data, frame_bytes, scale, clip, done_before);
    case Processor::Dec:
      return is_float ? decode<Processor::Dec, true>(data, frame_bytes, scale, clip, done_before)
                      : decode<Processor::Dec, false>(data, frame_bytes, scale, clip, done_before);
    case Processor::Mips:
      return is_float ? decode<Processor::Mips, true>(data, frame_bytes, scale, clip, done_before)
                      : decode<Processor::Mips, false>(data, frame_bytes, scale, clip, done_before);
  }
}

}  // namespace

MotionClip read_c3d_raw(const std::string& path, MotionFileInfo& info) {
  info.format = "c3d";
  const MappedFile file(path);
  const std::string_view bytes = file.bytes();
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < 512) throw FileError(path, "header", "shorter than the 512-byte C3D header");
  if (data[1] != 0x50) throw FileError(path, "byte 2", "not a C3D file (key byte is not 0x50)");
  const std::size_t param_block = data[0];
  if (param_block < 2) throw FileError(path, "byte 1", "the parameter section block is invalid");
  const c3d::Parameters params = c3d::parse_parameters(path, bytes, (param_block - 1) * 512);
  for (const std::string& n : params.notes) info.notes.push_back(n);
  const Processor proc = params.processor;
  const auto word = [&](int w) { return c3d::u16(data + 2 * (w - 1), proc); };  // 1-based words

  const int points = int(word(2));
  const long long header_first = word(4), header_last = word(5);
  float scale = c3d::f32(data + 12, proc);
  if (const auto s = params.number("POINT", "SCALE")) scale = float(*s);
  if (!std::isfinite(scale) || scale == 0.0f)
    throw FileError(path, "POINT:SCALE", "the point scale is zero or not a number");
  const bool is_float = scale < 0;
  double rate = c3d::f32(data + 20, proc);
  if (const auto r = params.number("POINT", "RATE")) rate = *r;
  if (!std::isfinite(rate) || rate <= 0 || rate > 1e6)
    throw FileError(path, "POINT:RATE", "the frame rate is not a positive number");

  if (const auto used = params.number("POINT", "USED");
      used && int(uint16_t(int16_t(*used))) != points)
    info.notes.push_back("POINT:USED disagrees with the header; the header's point count is used");
  // Analog samples per frame: the header's word 3 is channels x samples per frame.
  const std::size_t analog = word(3);
  const std::size_t value_size = is_float ? 4 : 2;
  const std::size_t frame_bytes = (std::size_t(points) * 4 + analog) * value_size;

  // Data start: POINT:DATA_START, unless it is missing or impossible (Phoenix files write 0),
  // then the header's word 9.
  std::size_t data_block = word(9);
  if (const auto ds = params.number("POINT", "DATA_START")) {
    const std::size_t p = uint16_t(int16_t(*ds));
    if (p > param_block && p != data_block) {
      if (data_block <= param_block)
        data_block = p;
      else
        info.notes.push_back("POINT:DATA_START disagrees with the header; the header is used");
    } else if (p <= param_block && p != data_block) {
      info.notes.push_back("POINT:DATA_START is " + std::to_string(p) +
                           ", which is impossible; the header's data start is used");
    }
  }
  if (data_block <= param_block)
    throw FileError(path, "header word 9",
                    "the data section starts inside the header or parameters");
  const std::size_t data_offset = (data_block - 1) * 512;
  if (data_offset > bytes.size())
    throw FileError(path, "header word 9", "the data section starts after the end of the file");

  long long frames = frame_count(params, header_first, header_last);
  if (points == 0) throw FileError(path, "header word 2", "the file has no 3D points");
  if (frames <= 0) throw FileError(path, "header words 4-5", "the file has no frames");
  const std::size_t available = (bytes.size() - data_offset) / frame_bytes;
  if (std::size_t(frames) > available) {
    if (available == 0)
      throw FileError(path, "data section", "the file ends before the first frame");
    info.notes.push_back("the file holds " + std::to_string(available) + " of the " +
                         std::to_string(frames) + " frames it declares; the rest is missing");
    frames = (long long)available;
  }

  MotionClip clip;
  clip.source_path = path;
  clip.frame_rate = rate;
  clip.frame_count = int(frames);
  clip.point_names = point_labels(params, points);
  clip.start_time_s = 0.0;
  clip.first_frame = first_frame_number(params, header_first);
  resize_large(clip.xyz, std::size_t(frames) * std::size_t(points) * 3);
  // The frames decoded so far leave memory as the decoding goes (a 60-minute capture is 270 MB).
  const auto done_before = [&](const unsigned char* p) {
    file.release_before(std::size_t(p - data));
  };
  decode_points(data + data_offset, frame_bytes, proc, done_before, is_float, std::fabs(scale),
                clip);
  read_events(params, clip);

  const std::vector<std::string> units = params.strings("POINT", "UNITS");
  double to_metres = 0.001;
  if (!units.empty() && !units_label_of(units[0], to_metres).empty()) {
    info.units_label = units_label_of(units[0], to_metres);
    info.units_to_metres = to_metres;
    info.units_stated = true;
  }
  // POINT:Y_SCREEN names the lab axis that points up the screen: the vertical axis.
  const std::vector<std::string> y_screen = params.strings("POINT", "Y_SCREEN");
  if (!y_screen.empty() && y_screen[0].size() == 2 &&
      (y_screen[0][1] == 'Y' || y_screen[0][1] == 'Z')) {
    info.up_axis = y_screen[0][1] == 'Y' ? "y" : "z";
    info.up_axis_stated = true;
  }
  info.frame_rate = rate;
  info.frame_rate_stated = true;
  return clip;
}

}  // namespace kp
