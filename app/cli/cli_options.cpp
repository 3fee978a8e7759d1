#include "cli/cli_options.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

#include "cli/cli.h"

namespace kp::cli {
namespace {

std::string shortest(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// An empty string when `text` is a finite number in [min, max], the problem otherwise.
std::string check_number(const std::string& text, double min, double max) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
    return "needs a number, not '" + text + "'";
  if (v < min || v > max)
    return text + " is outside [" + shortest(min) + ", " + shortest(max) + "]";
  return {};
}

}  // namespace

CLI::Validator finite_in(double min, double max) {
  return CLI::Validator([min, max](std::string& text) { return check_number(text, min, max); }, "");
}

CLI::Validator word_or_finite_in(const std::string& word, double min, double max) {
  return CLI::Validator(
      [word, min, max](std::string& text) {
        if (text == word) return std::string();
        const std::string problem = check_number(text, min, max);
        return problem.empty() ? problem : problem + " (or " + word + ")";
      },
      "");
}

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) {
        return check_number(text, -std::numeric_limits<double>::max(),
                            std::numeric_limits<double>::max());
      },
      "");
}

void require(const CLI::Option* option) {
  if (option->count() == 0) throw UsageError(option->get_name() + " is required");
}

std::optional<double> given(const CLI::Option* option, double value) {
  if (option->count() == 0) return std::nullopt;
  return value;
}

CLI::Validator one_of(const std::vector<std::string>& choices) {
  CLI::Validator v = CLI::IsMember(choices);
  v.description("");  // the option's type name lists the choices
  return v;
}

int usage_failure(const std::string& command, const std::string& message) {
  std::cerr << command << ": " << one_line(message) << " (try " << command << " --help)\n";
  return kExitBadArguments;
}

}  // namespace kp::cli
