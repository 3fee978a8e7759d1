#include <iostream>

#include "cli/cli.h"

namespace kp::cli {

int evaluate_command(const std::vector<std::string>&) {
  std::cerr << "keypose evaluate: not available yet\n";
  return kExitBadArguments;
}

}  // namespace kp::cli
