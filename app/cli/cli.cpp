#include "cli/cli.h"

#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "cli/cli_options.h"
#include "common/version.h"

namespace kp::cli {
namespace {

constexpr const char* kDescription =
    "Keypose Studio's command-line tool: finds the key poses of a dance from its music and motion "
    "capture, scores them against a reference, exports them and generates test performances.";
constexpr const char* kFooter =
    "Exit status: 0 on success, 1 on unreadable input, 2 on bad arguments (with one line on "
    "stderr).\nkeypose COMMAND --help describes a command.";

std::string command_list(const std::vector<Command>& commands) {
  std::string names;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    if (i > 0) names += i + 1 == commands.size() ? " or " : ", ";
    names += commands[i].app->get_name();
  }
  return names;
}

}  // namespace

std::string one_line(std::string message) {
  std::string out;
  out.reserve(message.size());
  for (const char c : message) {
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else
      out += c;
  }
  return out;
}

int run(int argc, char** argv) {
  CLI::App keypose(kDescription, "keypose");
  keypose.footer(kFooter);
  keypose.set_version_flag("--version", std::string("keypose ") + kProgramVersion,
                           "Print the version and exit");
  const std::vector<Command> commands = {
      add_analyze_command(keypose), add_evaluate_command(keypose), add_export_command(keypose),
      add_synth_command(keypose),   add_mapping_command(keypose),  add_compare_command(keypose),
      add_batch_command(keypose)};

  if (argc < 2) return usage_failure("keypose", "give a command: " + command_list(commands));
  const std::string first = argv[1];
  if (!first.empty() && first[0] != '-') {
    bool known = false;
    for (const Command& c : commands) known = known || c.app->get_name() == first;
    if (!known)
      return usage_failure("keypose", "unknown command '" + one_line(first) +
                                          "' (the commands are " + command_list(commands) + ")");
  }
  try {
    keypose.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version: printed on stdout, exit status 0
    keypose.exit(e, std::cout, std::cerr);
    return kExitOk;
  } catch (const CLI::ParseError& e) {  // CLI11's own codes are 100 and up: the contract says 2
    const auto selected = keypose.get_subcommands();
    const std::string name =
        selected.empty() ? std::string("keypose") : "keypose " + selected.front()->get_name();
    return usage_failure(name, one_line(e.what()));
  }
  for (const Command& c : commands) {
    if (!c.app->parsed()) continue;
    const std::string name = "keypose " + c.app->get_name();
    // Each command reports the failures it knows (naming the file); anything else still ends as
    // the contract says, never as std::terminate.
    try {
      return c.run();
    } catch (const std::bad_alloc&) {
      std::cerr << name << ": out of memory (an input is too large)\n";
    } catch (const std::exception& e) {
      std::cerr << name << ": " << one_line(e.what()) << "\n";
    } catch (...) {
      std::cerr << name << ": failed (unknown error)\n";
    }
    return kExitBadInput;
  }
  return usage_failure("keypose", "give a command: " + command_list(commands));
}

}  // namespace kp::cli
