#pragma once
// Argument parsing shared by the `keypose` sub-commands: "--name value" options and bare flags.
// Every problem is a UsageError whose message is the one line printed on stderr (exit status 2).
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace kp::cli {

class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class CommandOptions {
public:
  // `valued`: options that take a value ("--audio"); `flags`: options that do not.
  CommandOptions(const std::vector<std::string>& args, const std::set<std::string>& valued,
                 const std::set<std::string>& flags = {});

  std::optional<std::string> text(const std::string& name) const;
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  // A finite number in [min, max]; UsageError naming the option otherwise.
  std::optional<double> number(const std::string& name, double min, double max) const;

private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

}  // namespace kp::cli
