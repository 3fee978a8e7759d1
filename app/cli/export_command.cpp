#include <iostream>

#include "cli/cli.h"

namespace kp::cli {

int export_command(const std::vector<std::string>&) {
  std::cerr << "keypose export: not available yet\n";
  return kExitBadArguments;
}

}  // namespace kp::cli
