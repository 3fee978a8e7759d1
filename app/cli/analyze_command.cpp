#include <iostream>

#include "cli/cli.h"

namespace kp::cli {

int analyze_command(const std::vector<std::string>&) {
  std::cerr << "keypose analyze: not available yet\n";
  return kExitBadArguments;
}

}  // namespace kp::cli
