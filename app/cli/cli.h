#pragma once
// The `keypose` command line, parsed with CLI11 (Debian libcli11-dev). Exit status: 0 success,
// 1 unreadable input, 2 bad arguments; one clear line on stderr for every failure.
#include <functional>
#include <string>

namespace CLI {
class App;
}

namespace kp::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitBadArguments = 2;

// Runs the command argv names. Nothing thrown leaves it: an exception a command did not turn
// into its own message becomes exit status 1 and one line on stderr.
int run(int argc, char** argv);

// Starts the program once more with glibc's malloc on transparent huge pages, unless it already
// runs so (app/cli/huge_page_heap.cpp says why); returns only when it does not restart.
void restart_with_huge_page_heap(char** argv);

// A message as one line of stderr: line breaks (a file name may hold one) written as "\n", and
// bytes that are not UTF-8 kept as they are (the terminal shows the file's own name).
std::string one_line(std::string message);

// A sub-command of `keypose`: its CLI11 parser and what it does once the whole command line
// parsed (its options are bound to state that `run` owns); `run` returns the exit status.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

// Each sub-command adds itself and its options to `keypose`.
Command add_analyze_command(CLI::App& keypose);
Command add_evaluate_command(CLI::App& keypose);
Command add_export_command(CLI::App& keypose);
Command add_synth_command(CLI::App& keypose);
Command add_mapping_command(CLI::App& keypose);
Command add_compare_command(CLI::App& keypose);
Command add_batch_command(CLI::App& keypose);

}  // namespace kp::cli
