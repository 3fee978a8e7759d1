#pragma once
// Scores of a dance's structure against a known one: the adjusted Rand index of two partitions
// (Hubert & Arabie 1985, "Comparing partitions", J. Classification 2(1)), and the truth's
// primitives matched to detected ones (each to the detected primitive that starts nearest it,
// within a tolerance).
#include <string>
#include <vector>

namespace kp {

// ARI of two labellings of the same items (labels are any integers); 1 for identical partitions,
// about 0 for chance. Two partitions of fewer than two items score 1.
double adjusted_rand_index(const std::vector<int>& a, const std::vector<int>& b);

struct LabelledPrimitive {
  double start_s = 0.0;
  int label = 0;          // class
  bool mirrored = false;  // against its class's first occurrence
};

struct StructureScore {
  int true_primitives = 0;
  int matched = 0;         // true primitives with a detected one starting within the tolerance
  double ari = 0.0;        // over the true primitives (an unmatched one is a class of its own)
  int mirrored_true = 0;   // true primitives danced mirrored
  int mirrored_found = 0;  // ... whose detected class is the one of the class's first
                           // occurrence, with the opposite mirror flag
};

// `tolerance_s`: how far a detected primitive's start may lie from the true one (a quarter beat).
StructureScore score_structure(const std::vector<LabelledPrimitive>& truth,
                               const std::vector<LabelledPrimitive>& detected, double tolerance_s);

}  // namespace kp
