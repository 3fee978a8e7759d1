// `keypose`: the command-line tool (README.md, "Command line").
#include "cli/cli.h"

int main(int argc, char** argv) {
  return kp::cli::run(argc, argv);
}
