// C3D writer (c3d.org specification): header block, parameter section with groups POINT, ANALOG,
// TRIAL, EVENT and SOURCE (plus the source's SUBJECTS, SEG and EVENT_CONTEXT), then float 3D point
// data in millimetres. Intel byte order throughout.
#include "motion/c3d_writer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include "common/atomic_file.h"
#include "common/file_error.h"
#include "motion/c3d_format.h"
#include "motion/c3d_parameters.h"
#include "motion/file_bytes.h"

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
  // A parameter copied from another file, its numbers already in Intel order.
  void raw(int group, const std::string& name, int type, const std::vector<int>& dimensions,
           const Bytes& data) {
    begin(group, name);
    bytes_.push_back(uint8_t(int8_t(type)));
    dims(dimensions);
    bytes_.insert(bytes_.end(), data.begin(), data.end());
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

constexpr int kPoint = 1, kAnalog = 2, kTrial = 3, kEvent = 4, kSource = 5, kFirstCarried = 6;
constexpr float kScale = -0.1f;  // negative: float data; |scale| scales the residuals

// Groups of the source C3D that describe the trial rather than the data written, carried over
// unchanged. FORCE_PLATFORM is not: it belongs with analog data, which is not written.
constexpr const char* kCarriedGroups[] = {"SUBJECTS", "SEG", "EVENT_CONTEXT"};

struct CarriedParameter {
  std::string group, name;
  int type = 0;
  std::vector<int> dims;
  Bytes data;  // Intel order
};

// The carried groups of the clip's source, when it is a readable C3D file; nothing otherwise.
std::vector<CarriedParameter> carried_parameters(const std::string& source) {
  std::vector<CarriedParameter> out;
  const std::size_t dot = source.find_last_of('.');
  if (dot == std::string::npos) return out;
  std::string ext = source.substr(dot);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".c3d") return out;
  try {
    const std::string bytes = read_file_bytes(source);
    if (bytes.size() < 512) return out;
    const std::size_t block = static_cast<unsigned char>(bytes[0]);
    if (block < 2) return out;
    const c3d::Parameters params = c3d::parse_parameters(source, bytes, (block - 1) * 512);
    for (const c3d::Parameter& p : params.list) {
      if (std::find_if(std::begin(kCarriedGroups), std::end(kCarriedGroups),
                       [&](const char* g) { return p.group == g; }) == std::end(kCarriedGroups))
        continue;
      CarriedParameter c{p.group, p.name, p.type, p.dims, {}};
      const std::size_t size = std::size_t(std::abs(p.type));
      c.data.resize(p.data.size());
      for (std::size_t i = 0; i + size <= p.data.size(); i += size) {
        const unsigned char* from = p.data.data() + i;
        if (p.type == 2)
          c3d::put_u16(&c.data[i], c3d::u16(from, params.processor));
        else if (p.type == 4)
          c3d::put_f32(&c.data[i], c3d::f32(from, params.processor));
        else
          std::copy(from, from + size, c.data.begin() + std::ptrdiff_t(i));
      }
      if (std::all_of(c.dims.begin(), c.dims.end(), [](int d) { return d >= 0 && d < 256; }))
        out.push_back(std::move(c));
    }
  } catch (const std::exception&) {
    out.clear();  // the source is gone or unreadable: the clip is still written
  }
  return out;
}

std::string file_name_of(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

Bytes parameter_section(const MotionClip& clip, int data_start_block,
                        const std::vector<CarriedParameter>& carried) {
  ParameterSection s;
  const int frames = clip.frame_count;
  const long long first = clip.first_frame, last = clip.first_frame + frames - 1;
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
  for (int begin = 0, k = 1; begin < clip.point_count() || begin == 0; begin += 255, ++k) {
    const int end = std::min(begin + 255, clip.point_count());
    std::vector<std::string> chunk(clip.point_names.begin() + begin,
                                   clip.point_names.begin() + end);
    const std::string suffix = k == 1 ? "" : std::to_string(k);
    s.strings(kPoint, "LABELS" + suffix, chunk, true);
    s.strings(kPoint, "DESCRIPTIONS" + suffix, chunk, true);
    if (end >= clip.point_count()) break;
  }
  // No analog data: ANALOG:RATE is header word 10 (0 samples per frame) x the frame rate = 0, as
  // py-c3d and ezc3d check.
  s.group(kAnalog, "ANALOG", "Analog data parameters");
  s.int16(kAnalog, "USED", {0}, false);
  s.float32(kAnalog, "RATE", {0.0f}, {});
  s.float32(kAnalog, "GEN_SCALE", {1.0f}, {});
  s.group(kTrial, "TRIAL", "Trial parameters");
  // First and last frame as two 16-bit words each (low, high), for more than 65,535 frames.
  s.int16(kTrial, "ACTUAL_START_FIELD", {int(first & 0xffff), int(first >> 16)}, true);
  s.int16(kTrial, "ACTUAL_END_FIELD", {int(last & 0xffff), int(last >> 16)}, true);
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
  // Where the frames come from: the source file's name and its frame numbers.
  if (!clip.source_path.empty()) {
    s.group(kSource, "SOURCE", "The file and frames this was written from");
    s.strings(kSource, "FILE", {file_name_of(clip.source_path)}, false);
    s.float32(kSource, "FRAMES", {float(first), float(last)}, {2});
  }
  int id = kFirstCarried;
  for (const char* group : kCarriedGroups) {
    bool opened = false;
    for (const CarriedParameter& p : carried) {
      if (p.group != group) continue;
      if (!opened) s.group(id, group, ""), opened = true;
      s.raw(id, p.name, p.type, p.dims, p.data);
    }
    if (opened) ++id;
  }
  return s.finish();
}

}  // namespace

void write_c3d(const std::string& path, const MotionClip& clip) {
  const std::size_t points = clip.point_names.size();
  if (!clip.has_positions() || points == 0 || points > 65535 || clip.frame_count <= 0 ||
      !(clip.frame_rate > 0))
    throw FileError(path, "", "cannot write a C3D file: the clip is empty or inconsistent");
  // The parameter section's size depends on DATA_START's value only through its digits, which are
  // fixed-size here: build once to measure, then with the real block number.
  const std::vector<CarriedParameter> carried = carried_parameters(clip.source_path);
  const std::size_t param_size = parameter_section(clip, 0, carried).size() + 4;
  const int param_blocks = int((param_size + 511) / 512);
  if (param_blocks > 255) throw FileError(path, "", "too many parameters for a C3D file");
  const int data_start = 2 + param_blocks;
  Bytes params = parameter_section(clip, data_start, carried);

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
  if (clip.first_frame < 1)
    throw FileError(path, "", "cannot write a C3D file: frame numbers start at 1");
  word(4, int(std::min(clip.first_frame, 65535LL)));
  word(5, int(std::min(clip.first_frame + clip.frame_count - 1, 65535LL)));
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
  // A packed clip is unpacked a block of frames at a time.
  std::vector<float> chunk;
  for (int f0 = 0; f0 < clip.frame_count; f0 += PackedPoints::kBlockFrames) {
    const int n = std::min(PackedPoints::kBlockFrames, clip.frame_count - f0);
    chunk.resize(std::size_t(n) * points * 3);
    clip.read_frames(f0, n, 0, int(points), chunk.data());
    const float* xyz = chunk.data();
    for (std::size_t i = 0; i < points * std::size_t(n); ++i, xyz += 3, d += 16) {
      const bool valid = std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
      for (int a = 0; a < 3; ++a) c3d::put_f32(d + 4 * a, valid ? xyz[a] * 1000.0f : 0.0f);
      c3d::put_f32(d + 12, valid ? 0.0f : -1.0f);  // residual 0: valid (all its bytes are 0)
    }
  }
  write_text_atomically(path, file);
}

}  // namespace kp
