// Large sessions (issue: reading was O(N^2) in the key poses), a plain main. Sessions of 10k,
// 20k, 40k and 200k key poses (a 200k session is ~25 MB, under the reader's 256 MB limit), a
// tenth of them reviewed, one beat per key pose and a note on every hundredth: reading and
// writing the session, and `keypose export` (in-process, the same code as the command) to CSV,
// JSON, Audacity and EAF, each from the file on disk. Best of 3 runs (wall clock).
// Target: every export of the 200k session <= 2 s.
// Usage: bench_large_session [N...]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "annotation/session_file.h"
#include "cli/cli.h"

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

double best_ms(const std::function<void()>& run) {
  double best = 1e300;
  for (int i = 0; i < 3; ++i) {
    const auto start = Clock::now();
    run();
    best = std::min(best, std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  return best;
}

kp::Session large_session(int n) {
  kp::Session s;
  kp::AnnotationDocument& d = s.annotations;
  d.beat_period_s = 0.5;
  d.frame_rate = 120.0;
  for (int i = 0; i < n; ++i) {
    kp::KeyPose k;
    k.time_s = i * 0.5 + 0.25;
    k.detected_time_s = k.time_s;
    k.parts = {"left_hand", "com"};
    if (i % 10 == 0) k.status = kp::KeyPoseStatus::Accepted;
    if (i % 100 == 0) k.note = "note " + std::to_string(i);
    d.insert_key_pose(k);
    kp::Beat b;
    b.time_s = i * 0.5;
    b.detected_time_s = b.time_s;
    d.insert_beat(b);
  }
  d.duration_s = n * 0.5 + 1.0;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  kp::cli::restart_with_huge_page_heap(argv);  // as `keypose` itself runs
  std::vector<int> sizes = {10000, 20000, 40000, 200000};
  if (argc > 1) {
    sizes.clear();
    for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  }
  const fs::path dir = fs::temp_directory_path() / "kp_bench_large_session";
  fs::create_directories(dir);
  std::printf(
      "| key poses | file (MB) | write (ms) | read (ms) | export csv | json | audacity | eaf |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const int n : sizes) {
    const kp::Session s = large_session(n);
    const std::string path = (dir / ("session_" + std::to_string(n) + ".json")).string();
    const double write = best_ms([&] { kp::write_session(path, s); });
    const double read = best_ms([&] { kp::read_session(path); });
    std::vector<double> exports;
    for (const std::string format : {"csv", "json", "audacity", "eaf"}) {
      const std::string out = (dir / ("out." + format)).string();
      exports.push_back(best_ms([&] {
        std::vector<std::string> args = {"keypose",  "export", "--session", path,
                                         "--format", format,   "--out",     out};
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        if (kp::cli::run(int(argv.size()), argv.data()) != 0) std::exit(1);
      }));
    }
    std::printf("| %d | %.1f | %.0f | %.0f | %.0f ms | %.0f ms | %.0f ms | %.0f ms |\n", n,
                double(fs::file_size(path)) / 1e6, write, read, exports[0], exports[1], exports[2],
                exports[3]);
    std::fflush(stdout);
  }
  fs::remove_all(dir);
  return 0;
}
