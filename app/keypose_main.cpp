// `keypose`: the command-line tool (DESIGN.md, "Command-line contract").
#include "cli/cli.h"

int main(int argc, char** argv) {
  return kp::cli::run(argc, argv);
}
