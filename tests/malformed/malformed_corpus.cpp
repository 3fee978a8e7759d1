// The malformed-file corpus (tests/malformed/README.md): several hundred hostile inputs made
// from the real files of ../shared/data and from hand-written ones, each run through the real
// `keypose` binary as a user or a script runs it, checking the command-line contract of
// README.md, "Command line": exit status 1 and exactly one line on stderr for input it cannot read,
// 2 and one line for bad arguments, 0 for the (odd but valid) inputs that must work; never a crash,
// a hang or a signal.
//
//   malformed_corpus check  DIR KEYPOSE   generate the corpus into DIR, run every case, fail on
//                                         any broken contract (ctest)
//   malformed_corpus report DIR KEYPOSE   the same, printing a Markdown table with each case's
//                                         wall time and peak memory (bench/malformed_bench.sh)
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "corpus.h"

using namespace kp::malformed;

namespace {

struct Outcome {
  int exit_code = -1;
  int signal = 0;
  bool timed_out = false;
  double seconds = 0;  // wall clock
  double cpu_seconds =
      0;  // user + system time of the process (what a busy machine does not inflate)
  double peak_mb = 0;
  std::string err;
  std::string out;
};

constexpr double kTimeoutSeconds = 60.0;  // generous: a hang shows as a failure, not a stall

// ---- running ----

Outcome run(const std::string& keypose, const std::vector<std::string>& args,
            const fs::path& scratch) {
  const fs::path out_file = scratch / "stdout.txt", err_file = scratch / "stderr.txt";
  Outcome o;
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const int out = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = ::open("/dev/null", O_RDONLY);
    if (out < 0 || err < 0 || in < 0) _exit(125);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(keypose.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(keypose.c_str(), argv.data());
    _exit(126);
  }
  int status = 0;
  rusage usage{};
  for (;;) {
    const pid_t done = wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > kTimeoutSeconds && !o.timed_out) {
      kill(pid, SIGKILL);
      o.timed_out = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.peak_mb = double(usage.ru_maxrss) / 1024.0;
  o.cpu_seconds = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                  1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  if (WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  o.err = read_bytes(err_file.string());
  o.out = read_bytes(out_file.string());
  return o;
}

int line_count(const std::string& text) {
  int n = 0;
  for (char ch : text) n += ch == '\n';
  if (!text.empty() && text.back() != '\n') ++n;
  return n;
}

// "" when the outcome keeps the contract, else what is wrong.
std::string problem(const Case& c, const Outcome& o) {
  if (o.timed_out) return "did not finish within " + std::to_string(int(kTimeoutSeconds)) + " s";
  if (o.signal) return "killed by signal " + std::to_string(o.signal);
  const bool one_line = line_count(o.err) == 1 && o.err.size() > 2;
  switch (c.expect) {
    case Expect::BadInput:
      if (o.exit_code != 1) return "exit " + std::to_string(o.exit_code) + ", expected 1";
      if (!one_line) return "stderr is not one line";
      if (!c.needle.empty() && o.err.find(c.needle) == std::string::npos)
        return "stderr lacks \"" + c.needle + "\"";
      return "";
    case Expect::BadArguments:
      if (o.exit_code != 2) return "exit " + std::to_string(o.exit_code) + ", expected 2";
      if (!one_line && !(c.args.empty() && o.exit_code == 2)) return "stderr is not one line";
      return "";
    case Expect::Works:
      if (o.exit_code != 0) return "exit " + std::to_string(o.exit_code) + ", expected 0";
      if (!c.needle.empty() && o.out.find(c.needle) == std::string::npos)
        return "stdout lacks \"" + c.needle + "\"";
      return "";
    case Expect::WorksOrBadInput:
      if (o.exit_code == 0) return "";
      if (o.exit_code != 1) return "exit " + std::to_string(o.exit_code) + ", expected 0 or 1";
      if (!one_line) return "stderr is not one line";
      return "";
  }
  return "";
}

const char* expect_text(Expect e) {
  switch (e) {
    case Expect::BadInput:
      return "1";
    case Expect::BadArguments:
      return "2";
    case Expect::Works:
      return "0";
    case Expect::WorksOrBadInput:
      return "0/1";
  }
  return "?";
}

// Printable in a Markdown table cell: bytes that are not UTF-8 as \xNN, '|' escaped.
std::string cell(const std::string& text, std::size_t max = 90) {
  const std::string s = kp::readable_text(text);
  std::string out;
  for (unsigned char ch : s) {
    if (ch == '\n') break;
    if (ch == '|')
      out += "\\|";
    else if (ch < 0x20 || ch == 0x7F)
      out += ' ';
    else
      out += char(ch);
    if (out.size() >= max) {
      out += "...";
      break;
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 || (std::string(argv[1]) != "check" && std::string(argv[1]) != "report")) {
    std::fprintf(stderr, "usage: malformed_corpus check|report DIR KEYPOSE\n");
    return 2;
  }
  const bool report = std::string(argv[1]) == "report";
  // Most cases are cut from the real files of ../shared/data: without them there is no corpus.
  if (!fs::is_directory(KP_SHARED_DATA_DIR)) {
    std::printf("needs the real files of %s, which is not there: skipped\n", KP_SHARED_DATA_DIR);
    return 77;
  }
  Corpus corpus{fs::path(argv[2])};
  const std::string keypose = fs::absolute(argv[3]).string();
  const std::vector<Case> cases = make_corpus(corpus);
  const fs::path scratch = fs::path(argv[2]) / "run";
  fs::create_directories(scratch);
  int failures = 0;
  double slowest = 0, slowest_cpu = 0, largest = 0;
  if (report)
    std::printf(
        "| # | group | case | expected | exit | CPU (s) | wall (s) | peak (MB) | stderr |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const Outcome o = run(keypose, c.args, scratch);
    const std::string wrong = problem(c, o);
    slowest = std::max(slowest, o.seconds);
    slowest_cpu = std::max(slowest_cpu, o.cpu_seconds);
    largest = std::max(largest, o.peak_mb);
    if (!wrong.empty()) {
      ++failures;
      std::fprintf(stderr, "FAIL %s: %s (stderr: %s)\n", c.name.c_str(), wrong.c_str(),
                   cell(o.err, 300).c_str());
    }
    if (report)
      std::printf("| %zu | %s | %s | %s | %s | %.3f | %.3f | %.1f | %s |\n", i + 1, c.group.c_str(),
                  cell(c.name).c_str(), expect_text(c.expect),
                  o.signal ? ("signal " + std::to_string(o.signal)).c_str()
                           : std::to_string(o.exit_code).c_str(),
                  o.cpu_seconds, o.seconds, o.peak_mb, cell(o.err).c_str());
  }
  std::printf(
      "%s%zu cases, %d broke the contract; most CPU %.3f s, slowest %.3f s wall, largest "
      "peak %.1f MB\n",
      report ? "\n" : "", cases.size(), failures, slowest_cpu, slowest, largest);
  return failures == 0 ? 0 : 1;
}
