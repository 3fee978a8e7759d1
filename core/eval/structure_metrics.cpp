#include "eval/structure_metrics.h"

#include <cmath>
#include <map>
#include <utility>

namespace kp {
namespace {

double pairs(double n) {
  return n * (n - 1) / 2.0;
}

}  // namespace

double adjusted_rand_index(const std::vector<int>& a, const std::vector<int>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n < 2) return 1.0;
  std::map<std::pair<int, int>, double> joint;
  std::map<int, double> rows, cols;
  for (std::size_t i = 0; i < n; ++i) {
    joint[{a[i], b[i]}] += 1;
    rows[a[i]] += 1;
    cols[b[i]] += 1;
  }
  double index = 0.0, sum_rows = 0.0, sum_cols = 0.0;
  for (const auto& [key, count] : joint) index += pairs(count);
  for (const auto& [key, count] : rows) sum_rows += pairs(count);
  for (const auto& [key, count] : cols) sum_cols += pairs(count);
  const double expected = sum_rows * sum_cols / pairs(double(n));
  const double maximum = 0.5 * (sum_rows + sum_cols);
  if (std::abs(maximum - expected) < 1e-12) return 1.0;  // both all-singletons or all-one
  return (index - expected) / (maximum - expected);
}

StructureScore score_structure(const std::vector<LabelledPrimitive>& truth,
                               const std::vector<LabelledPrimitive>& detected, double tolerance_s) {
  StructureScore score;
  score.true_primitives = int(truth.size());
  std::vector<int> match(truth.size(), -1);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    double best = tolerance_s;
    for (std::size_t j = 0; j < detected.size(); ++j) {
      const double d = std::abs(detected[j].start_s - truth[i].start_s);
      if (d <= best) best = d, match[i] = int(j);
    }
    if (match[i] >= 0) ++score.matched;
  }
  std::vector<int> a, b;
  int lonely = -1;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    a.push_back(truth[i].label);
    b.push_back(match[i] >= 0 ? detected[std::size_t(match[i])].label : lonely--);
  }
  score.ari = adjusted_rand_index(a, b);
  std::map<int, std::size_t> first;  // true class -> its first primitive
  for (std::size_t i = 0; i < truth.size(); ++i) first.emplace(truth[i].label, i);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!truth[i].mirrored) continue;
    ++score.mirrored_true;
    const std::size_t f = first[truth[i].label];
    if (match[i] < 0 || match[f] < 0) continue;
    const LabelledPrimitive& d = detected[std::size_t(match[i])];
    const LabelledPrimitive& e = detected[std::size_t(match[f])];
    if (d.label == e.label && d.mirrored != e.mirrored) ++score.mirrored_found;
  }
  return score;
}

}  // namespace kp
