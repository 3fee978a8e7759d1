#pragma once
// The `keypose` command line, parsed with CLI11 (Debian libcli11-dev). Exit status: 0 success,
// 1 unreadable input, 2 bad arguments; one clear line on stderr for every failure.
#include <functional>

namespace CLI {
class App;
}

namespace kp::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitBadArguments = 2;

int run(int argc, char** argv);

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

}  // namespace kp::cli
