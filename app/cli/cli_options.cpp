#include "cli/cli_options.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace kp::cli {
namespace {

std::string shortest(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

CommandOptions::CommandOptions(const std::vector<std::string>& args,
                               const std::set<std::string>& valued,
                               const std::set<std::string>& flags) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (flags.count(a)) {
      flags_.insert(a);
      continue;
    }
    if (!valued.count(a)) {
      if (a.rfind("--", 0) == 0) throw UsageError("unknown option " + a);
      throw UsageError("unexpected argument '" + a + "'");
    }
    if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
    if (values_.count(a)) throw UsageError(a + " given twice");
    values_[a] = args[++i];
  }
}

std::optional<std::string> CommandOptions::text(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::optional<double> CommandOptions::number(const std::string& name, double min,
                                             double max) const {
  const auto t = text(name);
  if (!t) return std::nullopt;
  double v = 0.0;
  const char* end = t->data() + t->size();
  const auto r = std::from_chars(t->data(), end, v);
  if (t->empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
    throw UsageError(name + " needs a number, not '" + *t + "'");
  if (v < min || v > max)
    throw UsageError(name + " " + *t + " is outside [" + shortest(min) + ", " + shortest(max) +
                     "]");
  return v;
}

}  // namespace kp::cli
