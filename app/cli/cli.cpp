#include "cli/cli.h"

#include <iostream>

#include "common/version.h"

namespace kp::cli {
namespace {

constexpr const char* kUsage =
    "usage:\n"
    "  keypose analyze  [--audio FILE] [--motion FILE [--skeleton FILE.asf]] [--offset S]\n"
    "                   [--method music|motion] [--tempo BPM [--first-beat S]] [--params P.json]\n"
    "                   [--out A.json]\n"
    "  keypose evaluate --analysis A.json --reference REF [--tolerance S]\n"
    "  keypose export   --session S.json --format csv|json|audacity|eaf|c3d-events|clips|pdf\n"
    "                   --out PATH\n"
    "  keypose synth    --out DIR [--seed N] [--duration S] [--bpm X] [--fps F]\n"
    "  keypose --version\n";

}  // namespace

int run(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    (args.empty() ? std::cerr : std::cout) << kUsage;
    return args.empty() ? kExitBadArguments : kExitOk;
  }
  if (args[0] == "--version") {
    std::cout << "keypose " << kProgramVersion << "\n";
    return kExitOk;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  if (command == "analyze") return analyze_command(args);
  if (command == "evaluate") return evaluate_command(args);
  if (command == "export") return export_command(args);
  if (command == "synth") return synth_command(args);
  std::cerr << "keypose: unknown command '" << command << "' (try keypose --help)\n";
  return kExitBadArguments;
}

}  // namespace kp::cli
