// Motion benchmark (targets: bench/README.md), a plain main. Generates, with this project's own
// writers,
//  1. a 10-minute 120 fps C3D of 39 Plug-in Gait markers, float, with short and long gaps
//     (72,000 frames, 45 MB), and
//  2. a 10-minute 120 fps text BVH of 30 joints (93 channels, values to 4 decimals),
// then times the whole motion half of the method from the file: load_motion (read, convert),
// BodyModel::detect, process_motion (gap filling, 6 Hz zero-phase Butterworth, centre of mass,
// body frame, five speed curves). Best and median of 5 runs, wall clock, files in the page cache.
// Targets: C3D <= 0.15 s, BVH <= 0.4 s.
// Usage: bench_motion [--c3d] [--bvh] [--keep DIR]  (default: both; files in the temp folder)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "motion/body_model.h"
#include "motion/bvh_document.h"
#include "motion/c3d_writer.h"
#include "motion/motion_file.h"
#include "motion/motion_processing.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kRate = 120.0;
constexpr int kFrames = 72000;

const char* kMarkers[39] = {"LFHD", "RFHD", "LBHD", "RBHD", "C7",   "T10",  "CLAV", "STRN",
                            "RBAK", "LSHO", "LUPA", "LELB", "LFRM", "LWRA", "LWRB", "LFIN",
                            "RSHO", "RUPA", "RELB", "RFRM", "RWRA", "RWRB", "RFIN", "LASI",
                            "RASI", "LPSI", "RPSI", "LTHI", "LKNE", "LTIB", "LANK", "LHEE",
                            "LTOE", "RTHI", "RKNE", "RTIB", "RANK", "RHEE", "RTOE"};

// A dancer-like cloud: each marker at a height by body part, swaying at its own rhythm.
kp::MotionClip synthetic_markers() {
  kp::MotionClip clip;
  clip.frame_rate = kRate;
  clip.frame_count = kFrames;
  clip.point_names.assign(std::begin(kMarkers), std::end(kMarkers));
  const int n = clip.point_count();
  clip.xyz.resize(std::size_t(kFrames) * std::size_t(n) * 3);
  for (int f = 0; f < kFrames; ++f) {
    const double t = f / kRate;
    for (int p = 0; p < n; ++p) {
      const double side = kMarkers[p][0] == 'L' ? -1 : kMarkers[p][0] == 'R' ? 1 : 0;
      const double height = 1.7 - 1.65 * double(p % 13) / 12.0;
      float* v = &clip.xyz[(std::size_t(f) * std::size_t(n) + std::size_t(p)) * 3];
      v[0] = float(side * 0.2 + 0.05 * std::sin(2.1 * t + p));
      v[1] = float(0.3 * std::sin(0.2 * t) + 0.04 * std::cos(3.3 * t + p));
      v[2] = float(height + 0.02 * std::sin(12.0 * t + p));
    }
  }
  // Gaps: every marker loses 5-20 frames every ~7 s; every tenth marker a 1 s gap every minute.
  for (int p = 0; p < n; ++p)
    for (int start = 300 + p * 37; start + 200 < kFrames; start += 840) {
      const int length = (p % 10 == 0 && start % 7200 < 840) ? 120 : 5 + (start / 840 + p) % 16;
      for (int f = start; f < start + length; ++f)
        std::fill_n(&clip.xyz[(std::size_t(f) * std::size_t(n) + std::size_t(p)) * 3], 3, NAN);
    }
  return clip;
}

// 30 joints named like Mixamo / HumanIK; every joint rotates smoothly, values to 4 decimals.
kp::BvhDocument synthetic_bvh() {
  kp::BvhDocument doc;
  doc.frame_time = 1.0 / kRate;
  doc.frame_count = kFrames;
  auto add = [&](const std::string& name, int parent, Eigen::Vector3d offset, bool end = false) {
    kp::BvhJoint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    if (parent < 0)
      j.channels = {kp::BvhChannel::Xposition, kp::BvhChannel::Yposition,
                    kp::BvhChannel::Zposition};
    j.channels.insert(j.channels.end(), {kp::BvhChannel::Zrotation, kp::BvhChannel::Xrotation,
                                         kp::BvhChannel::Yrotation});
    j.has_end_site = end;
    j.end_site = Eigen::Vector3d(0, 5, 0);
    doc.joints.push_back(j);
    return int(doc.joints.size()) - 1;
  };
  const int hips = add("Hips", -1, {0, 95, 0});
  int spine = add("Spine", hips, {0, 10, 0});
  spine = add("Spine1", spine, {0, 12, 0});
  const int chest = add("Spine2", spine, {0, 12, 0});
  const int neck = add("Neck", chest, {0, 15, 0});
  add("Head", neck, {0, 10, 0}, true);
  auto named = [](const char* side, const char* part) {
    std::string n(side);
    n.append(part);
    return n;
  };
  for (const char* side : {"Left", "Right"}) {
    const double s = side[0] == 'L' ? 1 : -1;
    int j = add(named(side, "Shoulder"), chest, {s * 5, 12, 0});
    j = add(named(side, "Arm"), j, {s * 12, 0, 0});
    j = add(named(side, "ForeArm"), j, {s * 28, 0, 0});
    const int hand = add(named(side, "Hand"), j, {s * 25, 0, 0});
    for (const char* finger : {"Thumb1", "Index1", "Middle1"})
      add(named(side, "Hand") + finger, hand, {s * 8, 0, 2}, true);
    j = add(named(side, "UpLeg"), hips, {s * 9, -5, 0});
    j = add(named(side, "Leg"), j, {0, -42, 0});
    j = add(named(side, "Foot"), j, {0, -42, 0});
    j = add(named(side, "ToeBase"), j, {0, -6, 12});
    add(named(side, "Toe_End"), j, {0, 0, 6}, true);
  }
  const int channels = doc.channel_count();
  doc.values.resize(std::size_t(kFrames) * std::size_t(channels));
  for (int f = 0; f < kFrames; ++f) {
    const double t = f / kRate;
    double* v = &doc.values[std::size_t(f) * std::size_t(channels)];
    for (int c = 0; c < channels; ++c) {
      const double x = c < 3 ? (c == 1 ? 95 + 3 * std::sin(4 * t) : 50 * std::sin(0.1 * t + c))
                             : 25 * std::sin(1.3 * t + 0.7 * c) + 10 * std::sin(5.1 * t + c);
      v[c] = std::round(x * 1e4) / 1e4;
    }
  }
  return doc;
}

struct Timing {
  double best = 0, median = 0, cpu_median = 0;
};

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

Timing time_pipeline(const std::string& path, int runs) {
  std::vector<double> seconds, cpu;
  for (int r = 0; r < runs; ++r) {
    const auto start = Clock::now();
    const double cpu_start = cpu_seconds();
    const kp::MotionClip clip = kp::load_motion(path);
    const kp::BodyModel body = kp::BodyModel::detect(clip);
    const kp::ProcessedMotion out = kp::process_motion(clip, body, {});
    seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    cpu.push_back(cpu_seconds() - cpu_start);
    if (out.speeds.frame_count != kFrames) std::fprintf(stderr, "unexpected frame count\n");
  }
  std::sort(seconds.begin(), seconds.end());
  std::sort(cpu.begin(), cpu.end());
  return {seconds.front(), seconds[seconds.size() / 2], cpu[cpu.size() / 2]};
}

void report(const char* what, const std::string& path, double target) {
  time_pipeline(path, 1);  // page cache warm-up
  const Timing t = time_pipeline(path, 5);
  // CPU time is printed too: on a shared machine wall time includes waiting for a core.
  std::printf(
      "%-40s %5.1f MB  wall best %.3f s  median %.3f s  (CPU %.3f s)  target <= %.2f s  %s\n", what,
      double(fs::file_size(path)) / 1e6, t.best, t.median, t.cpu_median, target,
      t.best <= target ? "met" : "MISSED");
}

}  // namespace

int main(int argc, char** argv) {
  bool c3d = false, bvh = false;
  fs::path dir = fs::temp_directory_path();
  bool keep = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--c3d"))
      c3d = true;
    else if (!std::strcmp(argv[i], "--bvh"))
      bvh = true;
    else if (!std::strcmp(argv[i], "--keep") && i + 1 < argc)
      dir = argv[++i], keep = true;
  }
  if (!c3d && !bvh) c3d = bvh = true;
  try {
    if (c3d) {
      const std::string path = (dir / "bench_motion_10min_39markers.c3d").string();
      kp::write_c3d(path, synthetic_markers());
      report("C3D 10 min, 120 fps, 39 markers, float", path, 0.15);
      if (!keep) fs::remove(path);
    }
    if (bvh) {
      const std::string path = (dir / "bench_motion_10min_30joints.bvh").string();
      kp::write_bvh_document(path, synthetic_bvh());
      report("BVH 10 min, 120 fps, 30 joints, text", path, 0.40);
      if (!keep) fs::remove(path);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_motion: %s\n", e.what());
    return 1;
  }
  return 0;
}
