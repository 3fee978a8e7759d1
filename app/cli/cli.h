#pragma once
// The `keypose` command line. Exit status: 0 success, 1 unreadable input, 2 bad arguments; one
// clear line on stderr for every failure.
#include <string>
#include <vector>

namespace kp::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitBadArguments = 2;

int run(int argc, char** argv);

// Each sub-command gets the arguments after its name.
int analyze_command(const std::vector<std::string>& args);
int evaluate_command(const std::vector<std::string>& args);
int export_command(const std::vector<std::string>& args);
int synth_command(const std::vector<std::string>& args);

}  // namespace kp::cli
