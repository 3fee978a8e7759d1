// C3D writer (c3d.org specification): header block, parameter section with groups POINT, ANALOG,
// TRIAL and EVENT, then float 3D point data in millimetres. Intel byte order throughout.
#include "motion/c3d_writer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/atomic_file.h"
#include "common/file_error.h"
#include "motion/c3d_format.h"

namespace kp {

namespace {

using Bytes = std::vector<unsigned char>;

// Builds the parameter records; each record's "next" offset is patched once its size is known.
class ParameterSection {
public:
  void group(int id, const std::string& name, const std::string& description) {
    begin(-id, name);
    bytes_.push_back(uint8_t(description.size()));
    bytes_.insert(bytes_.end(), description.begin(), description.end());
  }
  void int16(int group, const std::string& name, const std::vector<int>& values, bool array) {
    begin(group, name);
    bytes_.push_back(2);
    dims(array ? std::vector<int>{int(values.size())} : std::vector<int>{});
    for (int v : values) append_u16(uint16_t(v));
    end_description();
  }
  void float32(int group, const std::string& name, const std::vector<float>& values,
               std::vector<int> dimensions) {
    begin(group, name);
    bytes_.push_back(4);
    dims(dimensions);
    for (float v : values) {
      unsigned char b[4];
      c3d::put_f32(b, v);
      bytes_.insert(bytes_.end(), b, b + 4);
    }
    end_description();
  }
  // Strings padded to a common length: dims [length, count] (or [length] for one string).
  void strings(int group, const std::string& name, const std::vector<std::string>& values,
               bool array) {
    std::size_t length = 1;
    for (const std::string& s : values) length = std::max(length, s.size());
    length = std::min<std::size_t>(length, 255);
    begin(group, name);
    bytes_.push_back(uint8_t(int8_t(-1)));
    dims(array ? std::vector<int>{int(length), int(values.size())} : std::vector<int>{int(length)});
    for (const std::string& s : values) {
      std::string padded = s.substr(0, length);
      padded.resize(length, ' ');
      bytes_.insert(bytes_.end(), padded.begin(), padded.end());
    }
    end_description();
  }
  Bytes finish() {
    if (last_link_ != std::size_t(-1)) c3d::put_u16(&bytes_[last_link_], 0);  // last record
    return bytes_;
  }

private:
  void begin(int id, const std::string& name) {
    const std::size_t start = bytes_.size();
    if (last_link_ != std::size_t(-1))
      c3d::put_u16(&bytes_[last_link_], uint16_t(start - last_link_));
    bytes_.push_back(uint8_t(name.size()));
    bytes_.push_back(uint8_t(int8_t(id)));
    bytes_.insert(bytes_.end(), name.begin(), name.end());
    last_link_ = bytes_.size();
    append_u16(0);
  }
  void dims(const std::vector<int>& d) {
    bytes_.push_back(uint8_t(d.size()));
    for (int v : d) bytes_.push_back(uint8_t(v));
  }
  void end_description() { bytes_.push_back(0); }
  void append_u16(uint16_t v) {
    bytes_.push_back(uint8_t(v));
    bytes_.push_back(uint8_t(v >> 8));
  }
  Bytes bytes_;
  std::size_t last_link_ = std::size_t(-1);
};

constexpr int kPoint = 1, kAnalog = 2, kTrial = 3, kEvent = 4;
constexpr float kScale = -0.1f;  // negative: float data; |scale| scales the residuals

Bytes parameter_section(const MotionClip& clip, int data_start_block) {
  ParameterSection s;
  const int frames = clip.frame_count;
  s.group(kPoint, "POINT", "3-D point parameters");
  s.int16(kPoint, "USED", {clip.point_count()}, false);
  s.float32(kPoint, "SCALE", {kScale}, {});
  s.float32(kPoint, "RATE", {float(clip.frame_rate)}, {});
  s.int16(kPoint, "DATA_START", {data_start_block}, false);
  s.int16(kPoint, "FRAMES", {std::min(frames, 65535)}, false);
  s.strings(kPoint, "UNITS", {"mm"}, false);
  s.strings(kPoint, "X_SCREEN", {"+X"}, false);
  s.strings(kPoint, "Y_SCREEN", {"+Z"}, false);
  // Labels in chunks of 255 (a dimension is one byte): LABELS, LABELS2, LABELS3, ...
  for (int first = 0, k = 1; first < clip.point_count() || first == 0; first += 255, ++k) {
    const int last = std::min(first + 255, clip.point_count());
    std::vector<std::string> chunk(clip.point_names.begin() + first,
                                   clip.point_names.begin() + last);
    s.strings(kPoint, k == 1 ? "LABELS" : "LABELS" + std::to_string(k), chunk, true);
    if (last >= clip.point_count()) break;
  }
  s.group(kAnalog, "ANALOG", "Analog data parameters");
  s.int16(kAnalog, "USED", {0}, false);
  s.float32(kAnalog, "RATE", {float(clip.frame_rate)}, {});
  s.group(kTrial, "TRIAL", "Trial parameters");
  // First and last frame as two 16-bit words each (low, high), for more than 65,535 frames.
  s.int16(kTrial, "ACTUAL_START_FIELD", {1, 0}, true);
  s.int16(kTrial, "ACTUAL_END_FIELD", {frames & 0xffff, frames >> 16}, true);
  s.group(kEvent, "EVENT", "Events");
  const int events = std::min<int>(int(clip.events.size()), 255);
  s.int16(kEvent, "USED", {events}, false);
  if (events > 0) {
    std::vector<std::string> labels, contexts;
    std::vector<float> times;
    for (int i = 0; i < events; ++i) {
      const MotionEvent& e = clip.events[std::size_t(i)];
      labels.push_back(e.label);
      contexts.push_back(e.context);
      const double minutes = std::floor(e.time_s / 60.0);
      times.push_back(float(minutes));
      times.push_back(float(e.time_s - minutes * 60.0));
    }
    s.strings(kEvent, "LABELS", labels, true);
    s.strings(kEvent, "CONTEXTS", contexts, true);
    s.float32(kEvent, "TIMES", times, {2, events});
  }
  return s.finish();
}

}  // namespace

void write_c3d(const std::string& path, const MotionClip& clip) {
  const std::size_t points = clip.point_names.size();
  if (clip.xyz.size() != std::size_t(clip.frame_count) * points * 3 || points == 0 ||
      points > 65535 || clip.frame_count <= 0 || !(clip.frame_rate > 0))
    throw FileError(path, "", "cannot write a C3D file: the clip is empty or inconsistent");
  // The parameter section's size depends on DATA_START's value only through its digits, which are
  // fixed-size here: build once to measure, then with the real block number.
  const std::size_t param_size = parameter_section(clip, 0).size() + 4;
  const int param_blocks = int((param_size + 511) / 512);
  if (param_blocks > 255) throw FileError(path, "", "too many parameters for a C3D file");
  const int data_start = 2 + param_blocks;
  Bytes params = parameter_section(clip, data_start);

  const std::size_t frame_bytes = points * 16;
  const std::size_t data_bytes = frame_bytes * std::size_t(clip.frame_count);
  const std::size_t total = (std::size_t(data_start - 1) * 512 + data_bytes + 511) / 512 * 512;
  std::string file(total, '\0');
  auto* out = reinterpret_cast<unsigned char*>(file.data());
  // Header (16-bit words, 1-based as in the specification).
  auto word = [&](int w, int v) { c3d::put_u16(out + 2 * (w - 1), uint16_t(v)); };
  out[0] = 2;
  out[1] = 0x50;
  word(2, int(points));
  word(3, 0);
  word(4, 1);
  word(5, std::min(clip.frame_count, 65535));
  word(6, 10);
  c3d::put_f32(out + 12, kScale);
  word(9, data_start);
  word(10, 0);
  c3d::put_f32(out + 20, float(clip.frame_rate));
  const int header_events = std::min<int>(int(clip.events.size()), 18);
  word(150, 12345);  // 4-character event labels
  word(151, header_events);
  for (int i = 0; i < header_events; ++i) {
    const MotionEvent& e = clip.events[std::size_t(i)];
    c3d::put_f32(out + 304 + 4 * i, float(e.time_s));
    out[376 + i] = 1;
    std::string label = e.label.substr(0, 4);
    label.resize(4, ' ');
    std::memcpy(out + 396 + 4 * i, label.data(), 4);
  }
  // Parameter section header, then the records.
  unsigned char* p = out + 512;
  p[0] = 1;
  p[1] = 0x50;
  p[2] = uint8_t(param_blocks);
  p[3] = uint8_t(c3d::Processor::Intel);
  std::memcpy(p + 4, params.data(), params.size());
  // Points: x, y, z in mm and the residual word; a gap is zeros with residual -1.
  unsigned char* d = out + std::size_t(data_start - 1) * 512;
  const float* xyz = clip.xyz.data();
  for (std::size_t i = 0; i < points * std::size_t(clip.frame_count); ++i, xyz += 3, d += 16) {
    const bool valid = std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
    for (int a = 0; a < 3; ++a) c3d::put_f32(d + 4 * a, valid ? xyz[a] * 1000.0f : 0.0f);
    c3d::put_f32(d + 12, valid ? 1.0f : -1.0f);
  }
  write_text_atomically(path, file);
}

}  // namespace kp
