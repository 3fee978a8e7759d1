#pragma once
// `keypose compare --a S1.json --b S2.json [--out C.json|C.csv] [--differences D.csv]`: what
// the command does once its arguments are parsed (compare_command.cpp).
#include <string>

namespace kp::cli {

struct CompareRequest {
  std::string a, b;             // sessions or analyses
  std::string out;              // "" = JSON on stdout; *.csv = the key pose table; else JSON
  std::string differences_csv;  // "" = none: the per-limb differences over time
  bool given_a = false, given_b = false;
};

int run_compare(const CompareRequest& request);

}  // namespace kp::cli
