#pragma once
// A second, independent reading of a C3D file, straight from the c3d.org specification (the
// header's 16-bit words 1-12, the parameter section's records, the POINT and ANALOG rules), with
// none of the project's reader code, and the consistency checks that other readers apply before
// they accept a file, each under its own name:
//   pyc3d.*  the checks py-c3d's Reader makes on opening a file (header against POINT:USED,
//            POINT:SCALE, POINT:RATE, ANALOG:RATE / POINT:RATE, ANALOG:USED, POINT:DATA_START);
//   ezc3d.*  ezc3d's (ANALOG:RATE = header word 10 x the frame rate; residual words of valid
//            points decode to 0 in its word reading of a float residual);
//   spec.*   the specification's own rules (key byte, processor type, block layout, group ids,
//            label and frame counts, FORCE_PLATFORM only with analog data, EVENT:USED).
// Intel (processor 84) files only: the ones Keypose writes.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace kp::test {

struct SpecParameter {
  int group_id = 0;
  std::string name;
  int type = 0;  // -1 char, 1 byte, 2 int16, 4 float
  std::vector<int> dims;
  std::vector<unsigned char> data;
  std::size_t offset = 0;  // of the data in the file
};

struct SpecC3d {
  // Header words (1-based as in the specification).
  int parameter_block = 0, key = 0, point_count = 0, analog_measurements = 0, first_frame = 0,
      last_frame = 0, data_start = 0, analog_per_frame = 0;
  float scale = 0, frame_rate = 0;
  int processor = 0, parameter_blocks = 0;
  std::map<int, std::string> groups;  // id (positive) -> name
  std::vector<SpecParameter> parameters;
  std::vector<std::string> problems;  // what the reading itself found wrong

  const SpecParameter* find(const std::string& group, const std::string& name) const {
    for (const SpecParameter& p : parameters) {
      const auto g = groups.find(p.group_id);
      if (g != groups.end() && g->second == group && p.name == name) return &p;
    }
    return nullptr;
  }
  bool has_group(const std::string& group) const {
    for (const auto& [id, name] : groups)
      if (name == group) return true;
    return false;
  }
  // Element i of a numeric parameter (NaN when absent).
  double number(const std::string& group, const std::string& name, std::size_t i = 0) const {
    const SpecParameter* p = find(group, name);
    if (!p) return NAN;
    const std::size_t size = std::size_t(std::abs(p->type));
    if ((i + 1) * size > p->data.size()) return NAN;
    const unsigned char* d = p->data.data() + i * size;
    if (p->type == 2) return double(int16_t(uint16_t(d[0] | (d[1] << 8))));
    if (p->type == 1) return double(int8_t(d[0]));
    if (p->type == 4) {
      float f;
      std::memcpy(&f, d, 4);
      return double(f);
    }
    return NAN;
  }
  std::size_t count(const std::string& group, const std::string& name) const {
    const SpecParameter* p = find(group, name);
    if (!p) return 0;
    std::size_t n = 1;
    for (std::size_t k = p->type == -1 ? 1 : 0; k < p->dims.size(); ++k)
      n *= std::size_t(p->dims[k]);
    return n;
  }
  std::vector<std::string> strings(const std::string& group, const std::string& name) const {
    const SpecParameter* p = find(group, name);
    std::vector<std::string> out;
    if (!p || p->type != -1 || p->dims.empty()) return out;
    const std::size_t length = std::size_t(p->dims[0]);
    for (std::size_t at = 0; length > 0 && at + length <= p->data.size(); at += length) {
      std::string s(p->data.begin() + long(at), p->data.begin() + long(at + length));
      while (!s.empty() && s.back() == ' ') s.pop_back();
      out.push_back(s);
    }
    return out;
  }
};

inline int spec_word(const std::string& b, int word) {  // header word, 1-based, Intel
  const std::size_t at = std::size_t(word - 1) * 2;
  return int(uint8_t(b[at])) | (int(uint8_t(b[at + 1])) << 8);
}
inline float spec_float(const std::string& b, std::size_t at) {
  float f;
  std::memcpy(&f, b.data() + at, 4);
  return f;
}

inline SpecC3d read_c3d_by_the_specification(const std::string& b) {
  SpecC3d c;
  if (b.size() < 1024) {
    c.problems.push_back("spec.size: shorter than a header and a parameter block");
    return c;
  }
  c.parameter_block = uint8_t(b[0]);
  c.key = uint8_t(b[1]);
  c.point_count = spec_word(b, 2);
  c.analog_measurements = spec_word(b, 3);
  c.first_frame = spec_word(b, 4);
  c.last_frame = spec_word(b, 5);
  c.scale = spec_float(b, 12);  // words 7-8
  c.data_start = spec_word(b, 9);
  c.analog_per_frame = spec_word(b, 10);
  c.frame_rate = spec_float(b, 20);  // words 11-12
  const std::size_t section = std::size_t(c.parameter_block - 1) * 512;
  if (c.parameter_block < 2 || section + 4 > b.size()) {
    c.problems.push_back("spec.parameter_block: the parameter section is not in the file");
    return c;
  }
  c.parameter_blocks = uint8_t(b[section + 2]);
  c.processor = uint8_t(b[section + 3]);
  if (c.processor != 84) {
    c.problems.push_back("spec.processor: not Intel (84)");
    return c;
  }
  const std::size_t end = std::min(b.size(), section + std::size_t(c.parameter_blocks) * 512);
  std::size_t at = section + 4;
  while (at + 2 <= end) {
    const int name_length = std::abs(int(int8_t(b[at])));
    const int id = int(int8_t(b[at + 1]));
    if (name_length == 0) break;
    if (at + 2 + std::size_t(name_length) + 2 > end) {
      c.problems.push_back("spec.record: a record runs past the parameter section");
      break;
    }
    const std::string name = b.substr(at + 2, std::size_t(name_length));
    const std::size_t link = at + 2 + std::size_t(name_length);
    const int next = int(uint8_t(b[link])) | (int(uint8_t(b[link + 1])) << 8);
    std::size_t q = link + 2;
    if (id < 0) {
      if (c.groups.count(-id)) c.problems.push_back("spec.group_ids: group id used twice");
      c.groups[-id] = name;
    } else if (id > 0) {
      SpecParameter p;
      p.group_id = id;
      p.name = name;
      p.type = int(int8_t(b[q]));
      const int dims = uint8_t(b[q + 1]);
      q += 2;
      std::size_t n = std::size_t(std::abs(p.type));
      for (int d = 0; d < dims; ++d) {
        p.dims.push_back(uint8_t(b[q + std::size_t(d)]));
        n *= std::size_t(p.dims.back());
      }
      q += std::size_t(dims);
      if (q + n > end) {
        c.problems.push_back("spec.record: " + name + "'s data runs past the section");
        break;
      }
      p.data.assign(b.begin() + long(q), b.begin() + long(q + n));
      p.offset = q;
      c.parameters.push_back(std::move(p));
    }
    if (next == 0) break;
    at = link + std::size_t(next);
  }
  for (const SpecParameter& p : c.parameters)
    if (!c.groups.count(p.group_id))
      c.problems.push_back("spec.parameters_in_groups: " + p.name + " has no group");
  return c;
}

// Every named check that fails, with what it saw; empty when the file is accepted.
inline std::vector<std::string> reader_consistency_failures(const SpecC3d& c,
                                                            const std::string& b) {
  std::vector<std::string> failed = c.problems;
  auto check = [&](bool ok, const std::string& name, const std::string& what) {
    if (!ok) failed.push_back(name + ": " + what);
  };
  const auto str = [](double v) { return std::to_string(v); };
  check(c.key == 0x50, "spec.key", "header byte 2 is " + str(c.key));
  check(c.parameter_block + c.parameter_blocks <= c.data_start, "spec.blocks",
        "the parameters run into the data");
  const double used = c.number("POINT", "USED");
  const double point_rate = c.number("POINT", "RATE");
  const double analog_rate = c.number("ANALOG", "RATE");
  const double analog_used = c.number("ANALOG", "USED");
  check(used == c.point_count, "pyc3d.point_count",
        "header " + str(c.point_count) + " != POINT:USED " + str(used));
  check(float(c.number("POINT", "SCALE")) == c.scale, "pyc3d.scale_factor",
        "header " + str(c.scale) + " != POINT:SCALE " + str(c.number("POINT", "SCALE")));
  check(float(point_rate) == c.frame_rate, "pyc3d.frame_rate",
        "header " + str(c.frame_rate) + " != POINT:RATE " + str(point_rate));
  const double ratio = point_rate != 0 ? analog_rate / point_rate : 0.0;
  check(std::isfinite(analog_rate) && c.analog_per_frame == ratio, "pyc3d.analog_rate",
        "header " + str(c.analog_per_frame) + " != " + str(analog_rate) + " analog-fps / " +
            str(point_rate) + " point-fps");
  check(c.analog_measurements == analog_used * c.analog_per_frame, "pyc3d.analog_count",
        "header " + str(c.analog_measurements) + " != ANALOG:USED " + str(analog_used) +
            " x per-frame " + str(c.analog_per_frame));
  check(c.number("POINT", "DATA_START") == c.data_start, "pyc3d.data_start",
        "header " + str(c.data_start) + " != POINT:DATA_START");
  check(float(analog_rate) == float(c.analog_per_frame) * c.frame_rate, "ezc3d.analog_rate",
        "ANALOG:RATE " + str(analog_rate) + " != word 10 x frame rate");
  const int frames = c.last_frame - c.first_frame + 1;
  check(frames >= 1, "spec.frames", "last frame before the first");
  if (frames >= 1 && frames < 65535)
    check(c.number("POINT", "FRAMES") == frames, "spec.point_frames",
          "POINT:FRAMES " + str(c.number("POINT", "FRAMES")) + " != " + str(frames));
  if (c.find("TRIAL", "ACTUAL_START_FIELD") && c.first_frame < 65535)
    check(c.number("TRIAL", "ACTUAL_START_FIELD") == c.first_frame, "spec.trial_start",
          "TRIAL:ACTUAL_START_FIELD != header word 4");
  check(c.strings("POINT", "LABELS").size() >= std::size_t(std::min(c.point_count, 255)),
        "spec.labels", "fewer POINT:LABELS than points");
  check(!c.has_group("FORCE_PLATFORM") || analog_used > 0, "spec.force_platform",
        "FORCE_PLATFORM without analog data");
  if (c.find("EVENT", "USED")) {
    const double events = c.number("EVENT", "USED");
    check(events == 0 || (c.count("EVENT", "TIMES") == std::size_t(2 * events) &&
                          c.strings("EVENT", "LABELS").size() == std::size_t(events)),
          "spec.event_used", "EVENT:USED disagrees with EVENT:TIMES / LABELS");
  }
  // Data: float points (negative scale), 16 bytes per point and frame, no analog samples here.
  const bool is_float = c.scale < 0;
  const std::size_t frame_bytes =
      (std::size_t(c.point_count) * 4 + std::size_t(c.analog_measurements)) * (is_float ? 4 : 2);
  const std::size_t data = std::size_t(std::max(c.data_start - 1, 0)) * 512;
  const std::size_t total_frames = std::size_t(std::max(frames, 0));
  check(b.size() >= data + total_frames * frame_bytes, "spec.file_size",
        "the file ends before its last frame");
  if (is_float && c.analog_measurements == 0 && b.size() >= data + total_frames * frame_bytes) {
    int bad = 0;
    for (std::size_t f = 0; f < total_frames; ++f)
      for (int p = 0; p < c.point_count; ++p) {
        const std::size_t at = data + f * frame_bytes + std::size_t(p) * 16;
        const float residual = spec_float(b, at + 12);
        // ezc3d reads the residual's words as integers: only 0.0 (all bits 0) reads as 0.
        if (residual >= 0 && (uint8_t(b[at + 12]) | uint8_t(b[at + 13]) | uint8_t(b[at + 14]) |
                              uint8_t(b[at + 15])) != 0)
          ++bad;
      }
    check(bad == 0, "ezc3d.residual_zero",
          std::to_string(bad) + " valid points with residual != 0");
  }
  return failed;
}

}  // namespace kp::test
