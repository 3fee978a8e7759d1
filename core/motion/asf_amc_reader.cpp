// Acclaim ASF/AMC reader (the CMU mocap database's native format). The ASF gives the skeleton:
// per bone a rest direction and length in the global frame, an "axis" (the bone's local frame as
// Euler angles in the named order) and its degrees of freedom; the AMC gives per frame each
// bone's dof values. Forward kinematics as the Acclaim format defines it: a bone's global rotation
// is G = G_parent C M C^-1 (C from "axis", M from the frame's angles, both composed so that the
// first-named axis applies first), and its end lies at end_parent + G (length * direction).
// Each bone's point is its END (lfemur -> the knee); the root's is the pelvis.
#include <cmath>
#include <filesystem>
#include <unordered_map>

#include <Eigen/Geometry>

#include "common/file_error.h"
#include "motion/file_bytes.h"
#include "motion/motion_readers.h"
#include "motion/text_scanner.h"

namespace kp {

namespace {

constexpr int kMaxBones = 1000;
constexpr std::size_t kMaxAsfBytes = 16u << 20;
constexpr std::size_t kMaxAmcBytes = std::size_t(256) << 20;  // ~45 min of CMU's 120 fps

struct Bone {
  std::string name;
  int parent = -1;  // bone index; -1 = the root
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double length = 0;
  Eigen::Matrix3d c = Eigen::Matrix3d::Identity(), c_inverse = Eigen::Matrix3d::Identity();
  std::string order = "XYZ";  // rotation order of axis and motion
  std::vector<int> dofs;      // 0-2 rx ry rz, 3-5 tx ty tz, 6 l (length, ignored)
  int first_value = 0;        // index of its first dof in a frame's values
};

struct Skeleton {
  Bone root;  // dofs from ":root order", position as its "direction"
  std::vector<Bone> bones;
  double angle_to_radians = M_PI / 180.0;
  double length_scale = 1.0;
  bool cmu_length = false;
  int values_per_frame = 0;
};

Eigen::Matrix3d euler(const double angles[3], const std::string& order) {
  // The first-named axis applies first: "XYZ" -> Rz * Ry * Rx.
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  for (char axis : order) {
    const int a = axis - 'X';
    if (a < 0 || a > 2) continue;
    m = Eigen::AngleAxisd(angles[a], Eigen::Vector3d::Unit(a)).toRotationMatrix() * m;
  }
  return m;
}

int dof_code(std::string_view t) {
  static constexpr std::string_view names[7] = {"rx", "ry", "rz", "tx", "ty", "tz", "l"};
  std::string lower;
  for (char c : t) lower += char(std::tolower(static_cast<unsigned char>(c)));
  for (int i = 0; i < 7; ++i)
    if (lower == names[i]) return i;
  return -1;
}

bool valid_order(std::string_view t) {
  return t.size() == 3 && t.find('X') != t.npos && t.find('Y') != t.npos && t.find('Z') != t.npos;
}

// The words of one line, for the line-oriented ASF sections.
std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && TextScanner::is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !TextScanner::is_space(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

double number_word(TextScanner& in, std::string_view w) {
  double v = 0;
  const auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
  if (ec != std::errc() || p != w.data() + w.size() || !std::isfinite(v))
    in.fail("expected a number, found \"" + std::string(w.substr(0, 30)) + "\"");
  return v;
}

Skeleton parse_asf(const std::string& path) {
  const MappedFile file(path, kMaxAsfBytes);
  TextScanner in(path, file.bytes());
  Skeleton s;
  s.root.name = "root";
  std::string section;
  std::unordered_map<std::string, int> index;
  Bone* bone = nullptr;
  double axis_angles[3] = {0, 0, 0};
  bool hierarchy_open = false;
  while (!in.at_end()) {
    const std::vector<std::string_view> w = words(in.rest_of_line());
    if (w.empty() || w[0][0] == '#') continue;
    if (w[0][0] == ':') {
      section = std::string(w[0]);
      continue;
    }
    if (section == ":units" && w.size() >= 2) {
      if (w[0] == "angle") s.angle_to_radians = w[1] == "rad" ? 1.0 : M_PI / 180.0;
      if (w[0] == "length") {
        s.length_scale = number_word(in, w[1]);
        s.cmu_length = std::fabs(s.length_scale - 0.45) < 1e-9;
      }
    } else if (section == ":root") {
      if (w[0] == "order")
        for (std::size_t i = 1; i < w.size(); ++i) {
          const int d = dof_code(w[i]);
          if (d < 0 || d > 5) in.fail("unknown root channel \"" + std::string(w[i]) + "\"");
          s.root.dofs.push_back(d);
        }
      if (w[0] == "axis" && w.size() >= 2 && valid_order(w[1])) s.root.order = std::string(w[1]);
      if (w[0] == "position" && w.size() >= 4)
        for (int a = 0; a < 3; ++a) s.root.direction[a] = number_word(in, w[std::size_t(a + 1)]);
      if (w[0] == "orientation" && w.size() >= 4) {
        double o[3];
        for (int a = 0; a < 3; ++a)
          o[a] = number_word(in, w[std::size_t(a + 1)]) * s.angle_to_radians;
        s.root.c = euler(o, s.root.order);
        s.root.c_inverse = s.root.c.transpose();
      }
    } else if (section == ":bonedata") {
      if (w[0] == "begin") {
        if (int(s.bones.size()) >= kMaxBones) in.fail("more than 1000 bones");
        s.bones.emplace_back();
        bone = &s.bones.back();
      } else if (w[0] == "end") {
        if (!bone) in.fail("\"end\" without \"begin\"");
        bone->c = euler(axis_angles, bone->order);
        bone->c_inverse = bone->c.transpose();
        if (bone->name.empty()) in.fail("a bone has no name");
        if (!index.emplace(bone->name, int(s.bones.size()) - 1).second)
          in.fail("bone \"" + bone->name + "\" is defined twice");
        bone = nullptr;
        axis_angles[0] = axis_angles[1] = axis_angles[2] = 0;
      } else if (bone) {
        if (w[0] == "name" && w.size() >= 2) bone->name = std::string(w[1]);
        if (w[0] == "direction" && w.size() >= 4) {
          for (int a = 0; a < 3; ++a) bone->direction[a] = number_word(in, w[std::size_t(a + 1)]);
          const double n = bone->direction.norm();
          if (n > 0) bone->direction /= n;
        }
        if (w[0] == "length" && w.size() >= 2) bone->length = number_word(in, w[1]);
        if (w[0] == "axis" && w.size() >= 5) {
          for (int a = 0; a < 3; ++a)
            axis_angles[a] = number_word(in, w[std::size_t(a + 1)]) * s.angle_to_radians;
          if (!valid_order(w[4])) in.fail("bad axis order \"" + std::string(w[4]) + "\"");
          bone->order = std::string(w[4]);
        }
        if (w[0] == "dof")
          for (std::size_t i = 1; i < w.size(); ++i) {
            const int d = dof_code(w[i]);
            if (d < 0) in.fail("unknown dof \"" + std::string(w[i]) + "\"");
            bone->dofs.push_back(d);
          }
      }
    } else if (section == ":hierarchy") {
      if (w[0] == "begin")
        hierarchy_open = true;
      else if (w[0] == "end")
        hierarchy_open = false;
      else if (hierarchy_open) {
        int parent = -1;
        if (w[0] != "root") {
          const auto it = index.find(std::string(w[0]));
          if (it == index.end())
            in.fail("unknown bone \"" + std::string(w[0]) + "\" in the hierarchy");
          parent = it->second;
        }
        for (std::size_t i = 1; i < w.size(); ++i) {
          const auto it = index.find(std::string(w[i]));
          if (it == index.end())
            in.fail("unknown bone \"" + std::string(w[i]) + "\" in the hierarchy");
          s.bones[std::size_t(it->second)].parent = parent;
        }
      }
    }
  }
  if (s.root.dofs.empty()) s.root.dofs = {3, 4, 5, 0, 1, 2};
  s.root.first_value = 0;
  int next = int(s.root.dofs.size());
  for (Bone& b : s.bones) b.first_value = next, next += int(b.dofs.size());
  s.values_per_frame = next;
  return s;
}

// Bones in an order where each parent precedes its children; throws on a cycle.
std::vector<int> topological_order(const Skeleton& s, const std::string& path) {
  std::vector<int> order, state(s.bones.size(), 0);
  for (std::size_t start = 0; start < s.bones.size(); ++start) {
    std::vector<int> chain;
    int b = int(start);
    while (b >= 0 && state[std::size_t(b)] == 0) {
      state[std::size_t(b)] = 1;
      chain.push_back(b);
      b = s.bones[std::size_t(b)].parent;
    }
    if (b >= 0 && state[std::size_t(b)] == 1)
      throw FileError(path, ":hierarchy", "the bone hierarchy has a cycle");
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      state[std::size_t(*it)] = 2;
      order.push_back(*it);
    }
  }
  return order;
}

std::string find_asf(const std::string& amc_path) {
  namespace fs = std::filesystem;
  const fs::path amc(amc_path);
  const std::string stem = amc.stem().string();
  const std::size_t underscore = stem.find('_');
  std::error_code ec;
  if (underscore != std::string::npos) {
    const fs::path candidate = amc.parent_path() / (stem.substr(0, underscore) + ".asf");
    if (fs::exists(candidate, ec)) return candidate.string();
  }
  const fs::path same = amc.parent_path() / (stem + ".asf");
  if (fs::exists(same, ec)) return same.string();
  throw FileError(amc_path, "",
                  "no skeleton found: expected " +
                      (underscore != std::string::npos ? stem.substr(0, underscore) : stem) +
                      ".asf beside it; give one with --skeleton");
}

}  // namespace

MotionClip read_asf_amc_raw(const std::string& amc_path, const std::string& asf_path,
                            MotionFileInfo& info) {
  info.format = "asf/amc";
  info.skeleton_path = asf_path.empty() ? find_asf(amc_path) : asf_path;
  const Skeleton s = parse_asf(info.skeleton_path);
  const std::vector<int> order = topological_order(s, info.skeleton_path);

  const MappedFile file(amc_path, kMaxAmcBytes);
  TextScanner in(amc_path, file.bytes());
  std::unordered_map<std::string_view, int> index;  // -1 = root
  index.emplace("root", -1);
  for (std::size_t b = 0; b < s.bones.size(); ++b) index.emplace(s.bones[b].name, int(b));
  double angle = s.angle_to_radians;
  std::vector<double> values;  // frame-major
  const std::size_t per_frame = std::size_t(s.values_per_frame);
  int frames = 0;
  std::size_t parsed = 0;  // values read from the file
  while (!in.at_end()) {
    const std::string_view first = in.peek();
    if (first[0] == '#' || first[0] == ':') {
      const std::string_view line = in.rest_of_line();
      if (line.find(":RADIANS") != line.npos) angle = 1.0;
      if (line.find(":DEGREES") != line.npos) angle = M_PI / 180.0;
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(first[0]))) {
      in.integer("the frame number");
      ++frames;
      // Frames may omit bones, but at least half of all values must be in the file (each takes
      // two bytes or more): a file of bare frame numbers cannot allocate without bound.
      if (values.size() > 2 * parsed + 2 * per_frame)
        in.fail("frame " + std::to_string(frames) +
                " and those before it give too few bone values");
      values.resize(values.size() + per_frame, 0.0);
      continue;
    }
    if (frames == 0) in.fail("bone values before the first frame number");
    const std::string_view name = in.token();
    const auto it = index.find(name);
    if (it == index.end()) in.fail("unknown bone \"" + std::string(name.substr(0, 40)) + "\"");
    const Bone& bone = it->second < 0 ? s.root : s.bones[std::size_t(it->second)];
    double* v = values.data() + std::size_t(frames - 1) * per_frame + std::size_t(bone.first_value);
    for (std::size_t d = 0; d < bone.dofs.size(); ++d) v[d] = in.number("a dof value");
    parsed += bone.dofs.size();
  }
  if (frames == 0) throw FileError(amc_path, "", "the file has no frames");

  MotionClip clip;
  clip.frame_count = frames;
  clip.point_names.push_back("root");
  clip.parent.push_back(-1);
  for (const Bone& b : s.bones) {
    clip.point_names.push_back(b.name);
    clip.parent.push_back(b.parent + 1);  // point 0 is the root
  }
  const std::size_t points = clip.point_names.size();
  clip.xyz.resize(std::size_t(frames) * points * 3);
  std::vector<Eigen::Matrix3d> global(s.bones.size());
  std::vector<Eigen::Vector3d> end(s.bones.size());
  for (int f = 0; f < frames; ++f) {
    const double* v = values.data() + std::size_t(f) * per_frame;
    auto motion = [&](const Bone& b, Eigen::Vector3d* translation) {
      double r[3] = {0, 0, 0};
      for (std::size_t d = 0; d < b.dofs.size(); ++d) {
        const double x = v[std::size_t(b.first_value) + d];
        if (b.dofs[d] < 3)
          r[b.dofs[d]] = x * angle;
        else if (b.dofs[d] < 6 && translation)
          (*translation)[b.dofs[d] - 3] += x;
      }
      return Eigen::Matrix3d(b.c * euler(r, b.order) * b.c_inverse);
    };
    Eigen::Vector3d root_position = s.root.direction;
    const Eigen::Matrix3d root_rotation = motion(s.root, &root_position);
    float* out = clip.xyz.data() + std::size_t(f) * points * 3;
    for (int a = 0; a < 3; ++a) out[a] = float(root_position[a]);
    for (int b : order) {
      const Bone& bone = s.bones[std::size_t(b)];
      const Eigen::Matrix3d& parent_rotation =
          bone.parent < 0 ? root_rotation : global[std::size_t(bone.parent)];
      const Eigen::Vector3d& parent_end =
          bone.parent < 0 ? root_position : end[std::size_t(bone.parent)];
      global[std::size_t(b)] = parent_rotation * motion(bone, nullptr);
      end[std::size_t(b)] = parent_end + global[std::size_t(b)] * (bone.length * bone.direction);
      for (int a = 0; a < 3; ++a)
        out[std::size_t(b + 1) * 3 + std::size_t(a)] = float(end[std::size_t(b)][a]);
    }
  }
  // Coordinates are in the file's length unit. CMU's ":units length 0.45" means one unit is
  // 1 / 0.45 inch (CMU mocap database FAQ: "(1.0/0.45)*2.54/100 metres"); other values name no
  // base unit, so the body's height decides (load_motion).
  if (s.cmu_length) {
    info.units_to_metres = 0.0254 / 0.45;
    info.units_label = "in (CMU, length 0.45)";
    info.units_stated = true;
  }
  clip.xyz.shrink_to_fit();
  info.up_axis.assign(1, 'y');  // the Acclaim/CMU convention; not stated in the file
  info.frame_rate = 120.0;      // AMC carries no rate; CMU captured at 120 fps
  info.frame_rate_stated = false;
  return clip;
}

}  // namespace kp
