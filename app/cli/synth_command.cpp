#include <iostream>

#include "cli/cli.h"

namespace kp::cli {

int synth_command(const std::vector<std::string>&) {
  std::cerr << "keypose synth: not available yet\n";
  return kExitBadArguments;
}

}  // namespace kp::cli
