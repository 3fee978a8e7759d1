// BVH writer: the hierarchy as read (channel order per joint kept) and the values with the
// shortest decimal form that reads back to the same double, so read -> write -> read is exact.
#include <charconv>

#include "common/atomic_file.h"
#include "common/file_error.h"
#include "motion/bvh_document.h"

namespace kp {

namespace {

void append_number(std::string& out, double v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, ec == std::errc() ? end : buffer);
}

void append_offset(std::string& out, const std::string& indent, const Eigen::Vector3d& v) {
  out += indent + "OFFSET";
  for (int a = 0; a < 3; ++a) {
    out += ' ';
    append_number(out, v[a]);
  }
  out += '\n';
}

constexpr const char* kChannelNames[6] = {"Xposition", "Yposition", "Zposition",
                                          "Xrotation", "Yrotation", "Zrotation"};

void append_joint(std::string& out, const BvhDocument& doc, int j, int depth,
                  const std::vector<std::vector<int>>& children) {
  const BvhJoint& joint = doc.joints[std::size_t(j)];
  const std::string indent(std::size_t(depth) * 2, ' ');
  out += indent + (joint.parent < 0 ? "ROOT " : "JOINT ") + joint.name + "\n" + indent + "{\n";
  append_offset(out, indent + "  ", joint.offset);
  out += indent + "  CHANNELS " + std::to_string(joint.channels.size());
  for (BvhChannel c : joint.channels) out += std::string(" ") + kChannelNames[int(c)];
  out += '\n';
  for (int child : children[std::size_t(j)]) append_joint(out, doc, child, depth + 1, children);
  if (joint.has_end_site) {
    out += indent + "  End Site\n" + indent + "  {\n";
    append_offset(out, indent + "    ", joint.end_site);
    out += indent + "  }\n";
  }
  out += indent + "}\n";
}

}  // namespace

void write_bvh_document(const std::string& path, const BvhDocument& doc) {
  write_bvh_document(path, doc, 0, doc.frame_count);
}

void write_bvh_document(const std::string& path, const BvhDocument& doc, int first_frame,
                        int frame_count) {
  const std::size_t channels = std::size_t(doc.channel_count());
  if (first_frame < 0 || frame_count < 0 || first_frame + frame_count > doc.frame_count ||
      doc.values.size() != std::size_t(doc.frame_count) * channels)
    throw FileError(path, "", "frame range or value count does not match the document");
  std::vector<std::vector<int>> children(doc.joints.size());
  for (std::size_t j = 0; j < doc.joints.size(); ++j) {
    const int parent = doc.joints[j].parent;
    if (parent >= int(j)) throw FileError(path, "", "a joint comes before its parent");
    if (parent >= 0) children[std::size_t(parent)].push_back(int(j));
  }
  std::string out = "HIERARCHY\n";
  for (std::size_t j = 0; j < doc.joints.size(); ++j)
    if (doc.joints[j].parent < 0) append_joint(out, doc, int(j), 0, children);
  out += "MOTION\nFrames: " + std::to_string(frame_count) + "\nFrame Time: ";
  append_number(out, doc.frame_time);
  out += '\n';
  out.reserve(out.size() + std::size_t(frame_count) * channels * 12);
  for (int f = first_frame; f < first_frame + frame_count; ++f) {
    const double* v = doc.values.data() + std::size_t(f) * channels;
    for (std::size_t c = 0; c < channels; ++c) {
      if (c) out += ' ';
      append_number(out, v[c]);
    }
    out += '\n';
  }
  write_text_atomically(path, out);
}

}  // namespace kp
