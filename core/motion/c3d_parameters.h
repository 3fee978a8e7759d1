#pragma once
// The C3D parameter section (c3d.org specification, "The parameter section"): groups and
// parameters with their type (-1 char, 1 byte, 2 int16, 4 float) and dimensions, read with bounds
// checks so that bogus offsets and counts end the section rather than the program.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "motion/c3d_format.h"

namespace kp::c3d {

struct Parameter {
  std::string group;  // upper case
  std::string name;   // upper case
  int type = 0;       // -1, 1, 2, 4
  std::vector<int> dims;
  std::vector<unsigned char> data;  // raw bytes, element size |type|

  std::size_t element_count() const;
};

class Parameters {
public:
  Processor processor = Processor::Intel;
  std::vector<Parameter> list;
  std::vector<std::string> notes;  // what a careful read skipped

  const Parameter* find(const std::string& group, const std::string& name) const;
  // Element i as a number (int16, byte or float parameters); nullopt if absent or out of range.
  std::optional<double> number(const std::string& group, const std::string& name,
                               std::size_t i = 0) const;
  // A char parameter as strings: the first dimension is the string length; trailing blanks cut.
  std::vector<std::string> strings(const std::string& group, const std::string& name) const;
};

// Parses the section starting at bytes[offset] (its 4-byte header included). The section's own
// header gives the processor type. Throws FileError only when the section header itself is bad.
Parameters parse_parameters(const std::string& path, std::string_view bytes, std::size_t offset);

}  // namespace kp::c3d
