#pragma once
// The master's decisions about the dance's structure (docs/structure.md): which primitives are
// the same movement and what a movement is called. The classes themselves are derived
// (analysis/primitive_classes.h: found from the primitives between the key poses); these
// decisions are laid over them, the way the review decisions are laid over a detection
// (annotation/detection_merge.h), so they survive re-runs, saves and recovery.
//
// A decision is keyed to an occurrence's time span, not to an index: after a threshold change or
// a key pose edit the primitives are found again, and each new one takes the decision whose span
// covers most of it (at least half of it). So a class name survives a threshold change, and a
// deletion that joins two occurrences keeps the class of the longer one.
// A new primitive nobody decided about follows the class the master gave most of its detected
// class's other members (a new repetition of a merged class joins the merged class).
//
// Every edit below "takes over" the classes it touches: all their occurrences get a decision, so
// that what the master did not change stays as they saw it when the detection moves underneath.
#include <string>
#include <vector>

#include "analysis/primitive_classes.h"

namespace kp {

struct StructureDecisions {
  struct Class {
    int id = 0;        // > 0, stable
    std::string name;  // "" = none (shown by its label alone)
    bool operator==(const Class&) const = default;
  };
  struct Occurrence {
    double start_s = 0.0, end_s = 0.0;  // motion clock
    int class_id = 0;                   // a Class's id
    bool operator==(const Occurrence&) const = default;
  };
  std::vector<Class> classes;           // by id
  std::vector<Occurrence> occurrences;  // by start time

  bool empty() const { return classes.empty() && occurrences.empty(); }
  const Class* find(int id) const;
  bool operator==(const StructureDecisions&) const = default;
};

// The detected classes with the decisions applied: classes relabelled A, B, ... in order of first
// occurrence, PrimitiveClass::decision_id and ::name set for the master's classes, the typical
// example, spread and mirror flags recomputed where the membership changed. `mirror_ratio` is the
// structure.mirror_ratio threshold (parameters.cpp).
DanceStructure resolve_structure(const DanceStructure& detected,
                                 const StructureDecisions& decisions, double mirror_ratio);

// The edits, each on the structure as shown (resolved) and returning the new decisions. Indices
// are into `resolved`'s classes and occurrences; an index out of range changes nothing.
StructureDecisions merge_classes(const DanceStructure& resolved, StructureDecisions decisions,
                                 int from_class, int into_class);
// The given occurrences of their class become a class of their own.
StructureDecisions split_class(const DanceStructure& resolved, StructureDecisions decisions,
                               const std::vector<int>& occurrences);
// One occurrence into another class (into_class = -1: into a new class of its own).
StructureDecisions move_occurrence(const DanceStructure& resolved, StructureDecisions decisions,
                                   int occurrence, int into_class);
StructureDecisions name_class(const DanceStructure& resolved, StructureDecisions decisions,
                              int class_index, const std::string& name);

// How a class is shown: "A", or "A 手拍子" when the master named it.
std::string structure_class_title(const PrimitiveClass& c);

}  // namespace kp
