#pragma once
// What the `keypose` sub-commands share on top of CLI11: the error for arguments that do not go
// together (found after parsing), number validators that also refuse NaN and infinity, and the
// one line printed for every bad argument.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace kp::cli {

// A problem with the arguments that CLI11 cannot see (e.g. --method motion without --motion).
// Its message is the one line printed on stderr (exit status 2).
class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// A finite number in [min, max]; any finite number.
CLI::Validator finite_in(double min, double max);
CLI::Validator finite_number();
// `word` (e.g. "auto") or a finite number in [min, max].
CLI::Validator word_or_finite_in(const std::string& word, double min, double max);
// One of `choices`; the option's type name should list them ("music|motion").
CLI::Validator one_of(const std::vector<std::string>& choices);

// UsageError "--out is required" unless `option` was given. (CLI11's ->required() would report
// a missing option before an unknown one, which hides the typo that caused it.)
void require(const CLI::Option* option);

// The value of an option when it was given, nullopt otherwise.
std::optional<double> given(const CLI::Option* option, double value);

// Prints "keypose analyze: MESSAGE (try keypose analyze --help)" on stderr and returns the exit
// status of bad arguments. `command` is the full name, e.g. "keypose analyze".
int usage_failure(const std::string& command, const std::string& message);

}  // namespace kp::cli
