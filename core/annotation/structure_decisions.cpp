#include "annotation/structure_decisions.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace kp {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The master said these are the same movement: compare them whatever their durations.
constexpr double kAnyDuration = 1e9;

double overlap(double a0, double a1, double b0, double b1) {
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

// Whether a decision is about the primitive [start, end] (replaced when that one is decided again):
// they share at least half of the shorter of the two.
bool same_span(const StructureDecisions::Occurrence& d, double start, double end) {
  const double shared = overlap(d.start_s, d.end_s, start, end);
  return shared > 0.0 && shared >= 0.5 * std::min(d.end_s - d.start_s, end - start);
}

// The decision that covers most of the primitive [start, end], when it covers at least half of
// it, or -1. Half of the primitive, not of the decision: a primitive that a deleted key pose made
// of a decided one and a longer undecided one is mostly the undecided one.
int best_decision(const StructureDecisions& d, double start, double end, double longest) {
  const auto& v = d.occurrences;
  auto it = std::lower_bound(v.begin(), v.end(), start - longest,
                             [](const auto& o, double t) { return o.start_s < t; });
  int best = -1;
  double most = 0.0;
  for (; it != v.end() && it->start_s < end; ++it) {
    const double shared = overlap(it->start_s, it->end_s, start, end);
    if (shared > most && shared >= 0.5 * (end - start)) most = shared, best = int(it - v.begin());
  }
  return best;
}

double longest_decision(const StructureDecisions& d) {
  double longest = 0.0;
  for (const auto& o : d.occurrences) longest = std::max(longest, o.end_s - o.start_s);
  return longest;
}

// Records that the primitive [start, end] belongs to class `id`, replacing what was decided for it.
void decide(StructureDecisions& d, double start, double end, int id) {
  std::erase_if(d.occurrences, [&](const auto& o) { return same_span(o, start, end); });
  const auto at = std::lower_bound(d.occurrences.begin(), d.occurrences.end(), start,
                                   [](const auto& o, double t) { return o.start_s < t; });
  d.occurrences.insert(at, {start, end, id});
}

int new_class(StructureDecisions& d) {
  int id = 1;
  for (const auto& c : d.classes) id = std::max(id, c.id + 1);
  d.classes.push_back({id, {}});
  return id;
}

// The master's class for a resolved class, made when it has none, with every occurrence of it
// decided: what the master did not touch stays as they saw it.
int take_over(const DanceStructure& r, StructureDecisions& d, int class_index) {
  const PrimitiveClass& c = r.classes[std::size_t(class_index)];
  const int id = c.decision_id > 0 && d.find(c.decision_id) ? c.decision_id : new_class(d);
  for (int i : c.occurrences) {
    const PrimitiveOccurrence& o = r.occurrences[std::size_t(i)];
    decide(d, o.start_s, o.end_s, id);
  }
  return id;
}

// Classes no decision refers to any more (merged away).
void prune(StructureDecisions& d) {
  std::erase_if(d.classes, [&](const StructureDecisions::Class& c) {
    return std::none_of(d.occurrences.begin(), d.occurrences.end(),
                        [&](const auto& o) { return o.class_id == c.id; });
  });
}

bool valid_class(const DanceStructure& r, int k) {
  return k >= 0 && std::size_t(k) < r.classes.size();
}

// Typical example, spread and mirror flags of a class whose members the master chose: each
// occurrence is mirrored when its left-right swap is much nearer the class's first occurrence.
void measure_class(DanceStructure& s, PrimitiveClass& c, double mirror_ratio) {
  const PrimitiveFeatures& first = s.occurrences[std::size_t(c.occurrences.front())].features;
  std::vector<PrimitiveFeatures> oriented;
  for (int i : c.occurrences) {
    PrimitiveOccurrence& o = s.occurrences[std::size_t(i)];
    if (i != c.occurrences.front()) {
      const PrimitiveFeatures flipped = mirrored_features(o.features);
      const double plain = primitive_distance(o.features, first, kAnyDuration);
      const double swapped = primitive_distance(flipped, first, kAnyDuration);
      if (std::isfinite(plain) && std::isfinite(swapped))
        o.mirrored = swapped < mirror_ratio * plain;
    } else {
      o.mirrored = false;
    }
    oriented.push_back(o.mirrored ? mirrored_features(o.features) : o.features);
  }
  const std::size_t n = oriented.size();
  std::vector<double> dist(n * n, 0.0);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      dist[a * n + b] = dist[b * n + a] =
          primitive_distance(oriented[a], oriented[b], kAnyDuration);
  std::size_t typical = 0;
  double lowest = kInfinity;
  for (std::size_t a = 0; a < n; ++a) {
    double sum = 0.0;
    for (std::size_t b = 0; b < n; ++b)
      if (std::isfinite(dist[a * n + b])) sum += dist[a * n + b];
    if (sum < lowest) lowest = sum, typical = a;
  }
  c.typical = c.occurrences[typical];
  double spread = 0.0;
  for (std::size_t a = 0; a < n; ++a) {
    PrimitiveOccurrence& o = s.occurrences[std::size_t(c.occurrences[a])];
    o.distance_m = a == typical ? 0.0 : dist[a * n + typical];
    if (a != typical && std::isfinite(o.distance_m)) spread += o.distance_m;
  }
  c.spread_m = n > 1 ? spread / double(n - 1) : 0.0;
}

}  // namespace

const StructureDecisions::Class* StructureDecisions::find(int id) const {
  for (const Class& c : classes)
    if (c.id == id) return &c;
  return nullptr;
}

DanceStructure resolve_structure(const DanceStructure& detected,
                                 const StructureDecisions& decisions, double mirror_ratio) {
  DanceStructure out;
  out.occurrences = detected.occurrences;
  const std::size_t n = out.occurrences.size();
  if (n == 0) return out;
  // The master's class of each primitive, where they decided one.
  const double longest = longest_decision(decisions);
  std::vector<int> decided(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const PrimitiveOccurrence& o = out.occurrences[i];
    const int j = best_decision(decisions, o.start_s, o.end_s, longest);
    if (j >= 0 && decisions.find(decisions.occurrences[std::size_t(j)].class_id))
      decided[i] = decisions.occurrences[std::size_t(j)].class_id;
  }
  // The others follow the class most of their detected class's decided members were given.
  std::vector<int> majority(detected.classes.size(), 0);
  for (std::size_t c = 0; c < detected.classes.size(); ++c) {
    std::map<int, int> votes;
    for (int i : detected.classes[c].occurrences)
      if (decided[std::size_t(i)] > 0) ++votes[decided[std::size_t(i)]];
    int most = 0;
    for (const auto& [id, count] : votes)
      if (count > most) most = count, majority[c] = id;
  }
  // A group per master's class (key > 0) and per untouched detected class (key -(c + 1)), in
  // order of first occurrence.
  std::map<int, int> class_of_key;
  std::vector<bool> as_detected;
  for (std::size_t i = 0; i < n; ++i) {
    PrimitiveOccurrence& o = out.occurrences[i];
    const int c = o.class_index;
    const bool known = c >= 0 && std::size_t(c) < detected.classes.size();
    const int key = decided[i] > 0                          ? decided[i]
                    : known && majority[std::size_t(c)] > 0 ? majority[std::size_t(c)]
                                                            : -(c + 1);
    auto [it, added] = class_of_key.try_emplace(key, int(out.classes.size()));
    if (added) {
      PrimitiveClass k;
      k.label = structure_label(it->second);
      if (key > 0) {
        k.decision_id = key;
        k.name = decisions.find(key)->name;
      } else if (known) {
        k.typical = detected.classes[std::size_t(c)].typical;
        k.spread_m = detected.classes[std::size_t(c)].spread_m;
      }
      out.classes.push_back(std::move(k));
      as_detected.push_back(key < 0);
    }
    o.class_index = it->second;
    out.classes[std::size_t(it->second)].occurrences.push_back(int(i));
  }
  for (std::size_t k = 0; k < out.classes.size(); ++k)
    if (!as_detected[k] || out.classes[k].typical < 0)
      measure_class(out, out.classes[k], mirror_ratio);
  for (const PrimitiveOccurrence& o : out.occurrences) {
    if (!out.text.empty()) out.text += ' ';
    out.text += out.classes[std::size_t(o.class_index)].label;
    if (o.mirrored) out.text += '\'';
  }
  return out;
}

StructureDecisions merge_classes(const DanceStructure& resolved, StructureDecisions decisions,
                                 int from_class, int into_class) {
  if (!valid_class(resolved, from_class) || !valid_class(resolved, into_class) ||
      from_class == into_class)
    return decisions;
  const int id = take_over(resolved, decisions, into_class);
  const std::string& from_name = resolved.classes[std::size_t(from_class)].name;
  for (auto& c : decisions.classes)
    if (c.id == id && c.name.empty()) c.name = from_name;
  for (int i : resolved.classes[std::size_t(from_class)].occurrences) {
    const PrimitiveOccurrence& o = resolved.occurrences[std::size_t(i)];
    decide(decisions, o.start_s, o.end_s, id);
  }
  prune(decisions);
  return decisions;
}

StructureDecisions split_class(const DanceStructure& resolved, StructureDecisions decisions,
                               const std::vector<int>& occurrences) {
  std::vector<int> chosen;
  int k = -1;
  for (int i : occurrences) {
    if (i < 0 || std::size_t(i) >= resolved.occurrences.size()) continue;
    const int c = resolved.occurrences[std::size_t(i)].class_index;
    if (k < 0) k = c;
    if (c == k && std::find(chosen.begin(), chosen.end(), i) == chosen.end()) chosen.push_back(i);
  }
  // Splitting off nothing, or the whole class, leaves it as it is.
  if (!valid_class(resolved, k) || chosen.empty() ||
      chosen.size() == resolved.classes[std::size_t(k)].occurrences.size())
    return decisions;
  take_over(resolved, decisions, k);
  const int id = new_class(decisions);
  for (int i : chosen) {
    const PrimitiveOccurrence& o = resolved.occurrences[std::size_t(i)];
    decide(decisions, o.start_s, o.end_s, id);
  }
  return decisions;
}

StructureDecisions move_occurrence(const DanceStructure& resolved, StructureDecisions decisions,
                                   int occurrence, int into_class) {
  if (occurrence < 0 || std::size_t(occurrence) >= resolved.occurrences.size()) return decisions;
  const PrimitiveOccurrence& o = resolved.occurrences[std::size_t(occurrence)];
  if (into_class == o.class_index || (into_class >= 0 && !valid_class(resolved, into_class)))
    return decisions;
  if (into_class < 0 && resolved.classes[std::size_t(o.class_index)].occurrences.size() == 1)
    return decisions;  // already a class of its own
  take_over(resolved, decisions, o.class_index);
  const int id = into_class < 0 ? new_class(decisions) : take_over(resolved, decisions, into_class);
  decide(decisions, o.start_s, o.end_s, id);
  prune(decisions);
  return decisions;
}

StructureDecisions name_class(const DanceStructure& resolved, StructureDecisions decisions,
                              int class_index, const std::string& name) {
  if (!valid_class(resolved, class_index)) return decisions;
  const int id = take_over(resolved, decisions, class_index);
  for (auto& c : decisions.classes)
    if (c.id == id) c.name = name;
  return decisions;
}

std::string structure_class_title(const PrimitiveClass& c) {
  return c.name.empty() ? c.label : c.label + " " + c.name;
}

}  // namespace kp
