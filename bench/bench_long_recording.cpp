// Long recordings (a festival or rehearsal of an hour): how `keypose analyze`'s time and memory
// grow with the length. A plain main: makes a 10-minute performance
// (bench/ten_minute_performance.h, here with stereo music) and writes 10-, 30- and 60-minute ones
// from it, the music repeated (44.1 kHz stereo 16-bit WAV) and the capture repeated (120 fps, 39
// markers, float C3D), then runs `keypose analyze` on each as a user would (the binary beside this
// one) under GNU time, median of 5 for the time, and prints wall time and peak resident memory.
// Usage: bench_long_recording [MINUTES...]   (default 10 30 60; files in /tmp/kp_long_recording)
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "audio/audio_file.h"
#include "motion/c3d_writer.h"
#include "motion/motion_file.h"
#include "synth/performance_synth.h"
#include "synth/stereo_wav.h"

namespace fs = std::filesystem;

namespace {

// The repeated performance of `minutes` from the 10-minute one.
void write_long(const kp::synth::Performance& ten, const kp::MotionClip& clip, int minutes,
                const fs::path& dir) {
  fs::create_directories(dir);
  const int copies = minutes / 10;
  // Stereo: the mono mix on the left, a quieter copy on the right (two real channels to mix).
  const std::vector<float>& mono = ten.music.samples;
  std::vector<float> stereo;
  stereo.reserve(mono.size() * 2 * std::size_t(copies));
  for (int c = 0; c < copies; ++c)
    for (float v : mono) stereo.push_back(v), stereo.push_back(0.5f * v);
  kp::synth::write_stereo_wav((dir / "music.wav").string(), stereo, ten.music.sample_rate);
  stereo = std::vector<float>();
  kp::MotionClip ten_minutes = clip;  // read from a file: packed
  ten_minutes.unpack();
  kp::MotionClip long_clip = clip.without_positions();
  long_clip.frame_count = clip.frame_count * copies;
  long_clip.xyz.reserve(ten_minutes.xyz.size() * std::size_t(copies));
  for (int c = 0; c < copies; ++c)
    long_clip.xyz.insert(long_clip.xyz.end(), ten_minutes.xyz.begin(), ten_minutes.xyz.end());
  kp::write_c3d((dir / "motion.c3d").string(), long_clip);
}

struct Run {
  double wall_s = 0.0;
  long peak_kb = 0;
};

Run analyze(const fs::path& keypose, const fs::path& dir) {
  const fs::path report = dir / "time.txt";
  const std::string command = "/usr/bin/time -f '%e %M' -o '" + report.string() + "' '" +
                              keypose.string() + "' analyze --audio '" +
                              (dir / "music.wav").string() + "' --motion '" +
                              (dir / "motion.c3d").string() + "' --out '" +
                              (dir / "analysis.json").string() + "' 2>/dev/null";
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "failed: %s\n", command.c_str());
    std::exit(1);
  }
  std::ifstream in(report);
  Run r;
  in >> r.wall_s >> r.peak_kb;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> minutes = {10, 30, 60};
  if (argc > 1) {
    minutes.clear();
    for (int i = 1; i < argc; ++i) minutes.push_back(std::max(10, std::atoi(argv[i]) / 10 * 10));
  }
  const fs::path keypose = fs::canonical("/proc/self/exe").parent_path() / "keypose";
  const fs::path root = fs::temp_directory_path() / "kp_long_recording";
  fs::create_directories(root);
  kp::synth::SynthSettings s;
  s.seed = 11;
  s.duration_s = 600.0;
  s.bpm = 100.0;
  s.fps = 120.0;
  const kp::synth::Performance ten = kp::synth::synthesize_performance(s);
  const auto files =
      kp::synth::write_performance(ten, (root / "source").string(), kp::synth::MotionFormat::C3d);
  const kp::MotionClip clip = kp::load_motion(files.c3d);
  std::printf(
      "| length | music (MB) | capture (MB) | wall, median of 5 | peak memory |\n"
      "| --- | --- | --- | --- | --- |\n");
  for (int m : minutes) {
    const fs::path dir = root / (std::to_string(m) + "min");
    write_long(ten, clip, m, dir);
    std::vector<double> walls;
    long peak = 0;
    for (int i = 0; i < 5; ++i) {
      const Run r = analyze(keypose, dir);
      walls.push_back(r.wall_s);
      peak = std::max(peak, r.peak_kb);
    }
    std::sort(walls.begin(), walls.end());
    std::printf("| %d min | %.0f | %.0f | %.2f s | %.0f MB |\n", m,
                double(fs::file_size(dir / "music.wav")) / 1e6,
                double(fs::file_size(dir / "motion.c3d")) / 1e6, walls[2], double(peak) / 1024.0);
    std::fflush(stdout);
  }
  return 0;
}
