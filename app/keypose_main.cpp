// `keypose`: the command-line tool (README.md, "Command line").
#include "cli/cli.h"

int main(int argc, char** argv) {
  kp::cli::restart_with_huge_page_heap(argv);
  return kp::cli::run(argc, argv);
}
