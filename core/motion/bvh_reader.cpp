// BVH reader: the HIERARCHY section (ROOT/JOINT/End Site, OFFSET, CHANNELS in file order) and the
// MOTION section (Frames, Frame Time, frame-major values). Format as documented by Biovision and
// described in Meredith & Maddock, "Motion capture file formats explained" (2001).
#include <charconv>
#include <cmath>

#include "common/file_error.h"
#include "motion/bvh_document.h"
#include "motion/decimal_parse.h"
#include "motion/file_bytes.h"
#include "motion/large_buffer.h"
#include "motion/text_scanner.h"

namespace kp {

namespace {

constexpr int kMaxJoints = 4096;
constexpr int kMaxDepth = 512;

BvhChannel parse_channel(TextScanner& in) {
  const std::string_view t = in.token();
  static constexpr std::string_view names[6] = {"Xposition", "Yposition", "Zposition",
                                                "Xrotation", "Yrotation", "Zrotation"};
  for (int i = 0; i < 6; ++i)
    if (t == names[i]) return BvhChannel(i);
  in.fail("unknown channel \"" + std::string(t.substr(0, 40)) + "\"");
}

Eigen::Vector3d parse_offset(TextScanner& in) {
  in.expect("OFFSET");
  Eigen::Vector3d v;
  for (int a = 0; a < 3; ++a) v[a] = in.number("an OFFSET value");
  return v;
}

// One ROOT or JOINT block, after its keyword; iterative over the nesting to bound the stack.
void parse_hierarchy(TextScanner& in, BvhDocument& doc) {
  struct Open {
    int joint;
    bool end_site;
  };
  std::vector<Open> stack;
  auto begin_joint = [&](int parent) {
    if (int(doc.joints.size()) >= kMaxJoints) in.fail("more than 4096 joints");
    if (int(stack.size()) >= kMaxDepth) in.fail("the hierarchy is nested too deeply");
    BvhJoint joint;
    const std::string_view name = in.token();
    if (name.empty() || name == "{") in.fail("a joint has no name");
    joint.name = std::string(name);
    joint.parent = parent;
    in.expect("{");
    joint.offset = parse_offset(in);
    if (in.peek() == "CHANNELS") {
      in.token();
      const long long n = in.integer("the channel count");
      if (n < 0 || n > 6)
        in.fail("a joint has " + std::to_string(n) + " channels (0 to 6 allowed)");
      for (long long c = 0; c < n; ++c) joint.channels.push_back(parse_channel(in));
    }
    doc.joints.push_back(std::move(joint));
    stack.push_back({int(doc.joints.size()) - 1, false});
  };
  in.expect("ROOT");
  begin_joint(-1);
  while (!stack.empty()) {
    const std::string_view t = in.token();
    if (t == "}") {
      stack.pop_back();
      if (stack.empty() && in.peek() == "ROOT") {
        in.token();
        begin_joint(-1);
      }
    } else if (t == "JOINT" && !stack.back().end_site) {
      begin_joint(stack.back().joint);
    } else if (t == "End" && !stack.back().end_site) {
      in.expect("Site");
      in.expect("{");
      BvhJoint& owner = doc.joints[std::size_t(stack.back().joint)];
      owner.has_end_site = true;
      owner.end_site = parse_offset(in);
      stack.push_back({stack.back().joint, true});
    } else if (t.empty()) {
      in.fail("the file ends inside the HIERARCHY section");
    } else {
      in.fail("unexpected \"" + std::string(t.substr(0, 40)) + "\" in the HIERARCHY section");
    }
  }
}

}  // namespace

int BvhDocument::channel_count() const {
  int n = 0;
  for (const BvhJoint& j : joints) n += int(j.channels.size());
  return n;
}

int BvhDocument::channel_offset(int joint) const {
  int n = 0;
  for (int i = 0; i < joint; ++i) n += int(joints[std::size_t(i)].channels.size());
  return n;
}

BvhDocument read_bvh_document(const std::string& path) {
  const MappedFile file(path);
  const std::string_view bytes = file.bytes();
  TextScanner in(path, bytes);
  BvhDocument doc;
  in.expect("HIERARCHY");
  parse_hierarchy(in, doc);
  in.expect("MOTION");
  in.expect("Frames:");
  const long long frames = in.integer("the frame count");
  if (frames < 0) in.fail("the frame count is negative");
  in.expect("Frame");
  in.expect("Time:");
  doc.frame_time = in.number("the frame time");
  if (!(doc.frame_time > 0.0) || doc.frame_time > 10.0)
    in.fail("the frame time must be between 0 and 10 seconds");
  const std::size_t channels = std::size_t(doc.channel_count());
  // Each value takes at least two bytes ("0 "), so a count the file cannot hold is refused before
  // anything is allocated for it.
  const std::size_t remaining = bytes.size() - in.offset();
  if (channels > 0 && std::size_t(frames) > (remaining + 1) / (2 * channels))
    in.fail("Frames: " + std::to_string(frames) + " but the file is too short to hold them");
  doc.frame_count = int(frames);
  resize_large(doc.values, std::size_t(frames) * channels);

  const char* p = bytes.data() + in.offset();
  const char* const end = bytes.data() + bytes.size();
  double* out = doc.values.data();
  const std::size_t total = doc.values.size();
  for (std::size_t i = 0; i < total; ++i) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p;
    if (p < end && *p == '+') ++p;
    const auto [next, ec] = parse_decimal(p, end, out[i]);
    if (ec != std::errc() || !std::isfinite(out[i]) ||
        (next < end && !TextScanner::is_space(*next))) {
      in.seek(std::size_t(p - bytes.data()));
      const std::string where = "frame " + std::to_string(i / channels + 1) + ", channel " +
                                std::to_string(i % channels + 1);
      if (p >= end)
        in.fail("the file ends after " + std::to_string(i / channels) + " of " +
                std::to_string(frames) + " frames");
      in.fail(ec != std::errc() || next < end ? "not a number at " + where
                                              : "a non-finite value at " + where);
    }
    p = next;
  }
  while (p < end && TextScanner::is_space(*p)) ++p;
  if (p < end) {
    in.seek(std::size_t(p - bytes.data()));
    in.fail("more values than Frames: " + std::to_string(frames) + " times " +
            std::to_string(channels) + " channels");
  }
  return doc;
}

}  // namespace kp
