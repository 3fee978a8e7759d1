// Annotation benchmark (bench/README.md), a plain main. Two documents: a 10-minute dance (300 key
// poses, 1,200 beats) and a 2-hour archive session (3,600 key poses, 14,400 beats), half of the key
// poses reviewed. Times, best and median of 5 runs (wall clock): re-running detection over the
// review (merge keeping decisions), the session text (what every autosave writes, on the GUI
// thread), writing and reading the session file, the CSV export and the PDF key pose sheet. Targets
// (10-minute dance): merge <= 5 ms, session text <= 20 ms, PDF <= 50 ms. Usage: bench_annotation
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "annotation/annotation_export.h"
#include "annotation/detection_merge.h"
#include "annotation/key_pose_sheet.h"
#include "annotation/session_file.h"

namespace {

using Clock = std::chrono::steady_clock;

kp::AnalysisResult detection(int key_poses, int beats, double shift) {
  kp::AnalysisResult r;
  r.beats.period_s = 0.5;
  for (int i = 0; i < beats; ++i) r.beats.times_s.push_back(i * 0.5 + shift);
  for (int i = 0; i < key_poses; ++i)
    r.keyposes.push_back({i * 2.0 + shift, i * 240, {"left_hand", "right_hand", "com"}, i * 2.0});
  return r;
}

void time(const char* what, const std::function<void()>& run) {
  std::vector<double> ms;
  for (int i = 0; i < 5; ++i) {
    const auto start = Clock::now();
    run();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  std::printf("  %-34s best %8.2f ms   median %8.2f ms\n", what, ms.front(), ms[2]);
}

void bench(const char* name, int key_poses, int beats) {
  std::printf("%s: %d key poses, %d beats\n", name, key_poses, beats);
  kp::AnnotationDocument reviewed =
      kp::document_from_analysis(detection(key_poses, beats, 0.0), "2026");
  for (int i = 0; i < key_poses; i += 2)
    reviewed.set_key_pose_status(reviewed.key_poses()[i].id, kp::KeyPoseStatus::Accepted);
  const kp::AnalysisResult rerun = detection(key_poses, beats, 0.05);
  time("merge keeping decisions", [&] {
    kp::AnnotationDocument d = reviewed;
    kp::merge_detection(d, rerun, kp::MergePolicy::KeepDecisions);
  });
  kp::Session session;
  session.annotations = reviewed;
  const std::string path =
      (std::filesystem::temp_directory_path() / "kp_bench_session.json").string();
  time("session text (autosave)", [&] { (void)kp::session_to_text(session, path); });
  time("write_session (atomic, fsync)", [&] { kp::write_session(path, session); });
  time("read_session", [&] { (void)kp::read_session(path); });
  time("CSV export", [&] { (void)kp::key_poses_csv(reviewed); });
  time("PDF key pose sheet (no figures)", [&] { (void)kp::key_pose_sheet_pdf(reviewed, {}, {}); });
  std::filesystem::remove(path);
}

}  // namespace

int main() {
  bench("10-minute dance", 300, 1200);
  bench("2-hour session", 3600, 14400);
  return 0;
}
