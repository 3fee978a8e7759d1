#include "motion/c3d_parameters.h"

#include <algorithm>
#include <cctype>

#include "common/file_error.h"

namespace kp::c3d {

std::size_t Parameter::element_count() const {
  std::size_t n = 1;
  for (int d : dims) n *= std::size_t(d);
  return n;
}

const Parameter* Parameters::find(const std::string& group, const std::string& name) const {
  for (const Parameter& p : list)
    if (p.group == group && p.name == name) return &p;
  return nullptr;
}

std::optional<double> Parameters::number(const std::string& group, const std::string& name,
                                         std::size_t i) const {
  const Parameter* p = find(group, name);
  if (!p) return std::nullopt;
  const std::size_t size = std::size_t(std::abs(p->type));
  if (p->type == -1 || (i + 1) * size > p->data.size()) return std::nullopt;
  const unsigned char* d = p->data.data() + i * size;
  switch (p->type) {
    case 1:
      return double(d[0]);
    case 2:
      return double(i16(d, processor));
    case 4:
      return double(f32(d, processor));
    default:
      return std::nullopt;
  }
}

std::vector<std::string> Parameters::strings(const std::string& group,
                                             const std::string& name) const {
  std::vector<std::string> out;
  const Parameter* p = find(group, name);
  if (!p || p->type != -1) return out;
  const std::size_t length = p->dims.empty() ? p->data.size() : std::size_t(p->dims[0]);
  if (length == 0) return out;
  for (std::size_t start = 0; start + length <= p->data.size(); start += length) {
    std::string s(p->data.begin() + long(start), p->data.begin() + long(start + length));
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
    std::size_t lead = 0;
    while (lead < s.size() && s[lead] == ' ') ++lead;
    out.push_back(s.substr(lead));
  }
  return out;
}

namespace {

std::string upper(const unsigned char* p, std::size_t n) {
  std::string s(reinterpret_cast<const char*>(p), n);
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

Parameters parse_parameters(const std::string& path, std::string_view bytes, std::size_t offset) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  if (offset + 4 > bytes.size())
    throw FileError(path, "parameter section", "the file ends before the parameter section");
  Parameters params;
  const unsigned char proc = data[offset + 3];
  if (proc < 84 || proc > 86)
    throw FileError(path, "byte " + std::to_string(offset + 3),
                    "unknown processor type " + std::to_string(proc) + " (84, 85 or 86 expected)");
  params.processor = Processor(proc);
  // The section's length in blocks (byte 3) is often wrong in real files; the records and the
  // file's end bound the walk instead.
  const std::size_t end = bytes.size();
  std::vector<std::pair<int, std::string>> groups;
  std::size_t pos = offset + 4;
  std::vector<Parameter> pending;  // parameters seen before their group record
  std::vector<int> pending_ids;
  for (int records = 0; records < 100000; ++records) {
    if (pos + 2 > end) break;
    const int name_length = std::abs(int(int8_t(data[pos])));
    const int id = int(int8_t(data[pos + 1]));
    if (name_length == 0 || id == 0) break;  // end of the section
    const std::size_t name_at = pos + 2;
    const std::size_t link_at = name_at + std::size_t(name_length);
    if (link_at + 2 > end) {
      params.notes.push_back("the parameter section is cut short");
      break;
    }
    const std::string name = upper(data + name_at, std::size_t(name_length));
    const uint16_t link = u16(data + link_at, params.processor);
    const std::size_t body = link_at + 2;
    const std::size_t next = link == 0 ? end : link_at + link;
    if (next > end || next <= link_at) {
      params.notes.push_back("parameter " + name +
                             " has an offset outside the file; the rest of "
                             "the parameter section is ignored");
    }
    const std::size_t limit = std::min(next > link_at ? next : end, end);
    if (id < 0) {
      groups.emplace_back(-id, name);
    } else if (body + 2 <= limit) {
      Parameter p;
      p.name = name;
      p.type = int(int8_t(data[body]));
      const int ndims = data[body + 1];
      std::size_t at = body + 2;
      bool ok = (p.type == -1 || p.type == 1 || p.type == 2 || p.type == 4) &&
                at + std::size_t(ndims) <= limit;
      if (ok) {
        for (int d = 0; d < ndims; ++d) p.dims.push_back(data[at + std::size_t(d)]);
        at += std::size_t(ndims);
        const std::size_t size = p.element_count() * std::size_t(std::abs(p.type));
        ok = at + size <= limit;
        if (ok) p.data.assign(data + at, data + at + size);
      }
      if (ok) {
        pending.push_back(std::move(p));
        pending_ids.push_back(id);
      } else {
        params.notes.push_back("parameter " + name + " is malformed and was skipped");
      }
    }
    if (link == 0 || next > end || next <= link_at) break;
    pos = next;
  }
  for (std::size_t i = 0; i < pending.size(); ++i) {
    for (const auto& [gid, gname] : groups)
      if (gid == pending_ids[i]) pending[i].group = gname;
    if (pending[i].group.empty()) pending[i].group = "GROUP" + std::to_string(pending_ids[i]);
    params.list.push_back(std::move(pending[i]));
  }
  return params;
}

}  // namespace kp::c3d
