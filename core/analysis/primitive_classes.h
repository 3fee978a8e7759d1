#pragma once
// The dance's structure: the motion primitives between key poses grouped into classes of the same
// movement (the paper's purpose for key poses: "primitives are motions that occur often in a
// dance"). Two primitives are compared by the paths of both hands in the body frame, of both feet
// and the waist in the body frame at the primitive's start, and of the CoM height, each sampled at
// the same fractions of the primitive's duration: so the comparison does not depend on where the
// dancer stands or faces, and a primitive danced faster or slower (fewer seconds for the same
// beats) is still the same movement. A mirrored repetition (left and right swapped) joins the
// class of the movement it mirrors and is written with a prime (`A'`). Classes are found by
// average-linkage agglomerative clustering with the `structure.*` thresholds (parameters.cpp).
#include <string>
#include <vector>

namespace kp {

struct BeatTrack;
struct ProcessedMotion;
struct Segment;
class Parameters;

// The values the comparison uses, per primitive: kStructureSamples samples of
// kStructureChannels numbers (metres): channels 0-2 the left hand and 3-5 the right hand in the
// body frame (relative to the waist), 6-8 and 9-11 the feet and 12-14 the waist in the levelled
// body frame of the first sample (relative to the waist there), 15 the CoM height above the
// performance's median.
inline constexpr int kStructureSamples = 16;
inline constexpr int kStructureChannels = 16;

struct PrimitiveFeatures {
  std::vector<float> values;  // kStructureSamples x kStructureChannels; NaN where not known
  double beats = 0.0;         // duration in beats (seconds when there is no beat grid)
};

struct PrimitiveOccurrence {
  double start_s = 0.0, end_s = 0.0;  // motion clock
  int class_index = -1;               // into DanceStructure::classes
  bool mirrored = false;              // left and right swapped against the class's first occurrence
  double distance_m = 0.0;            // to the class's typical example (RMS over limbs and samples)
  PrimitiveFeatures features;         // as danced (for drawing the occurrences over each other)
};

struct PrimitiveClass {
  std::string label;             // "A", "B", ... in order of first occurrence; "AA" after "Z"
  std::vector<int> occurrences;  // indices into DanceStructure::occurrences, in time order
  int typical = -1;              // the occurrence closest to all others (the medoid)
  double spread_m = 0.0;         // mean distance of the occurrences to the typical one (0 for one)
  // Set when the master decided this class (annotation/structure_decisions.h): their class's id
  // (0 = as detected) and the name they gave it ("" = none).
  int decision_id = 0;
  std::string name;
};

struct DanceStructure {
  std::vector<PrimitiveOccurrence> occurrences;  // one per primitive, in time order
  std::vector<PrimitiveClass> classes;
  std::string text;  // "A A B A' C C": each occurrence's label, a prime when mirrored

  bool empty() const { return occurrences.empty(); }
};

// Samples one primitive [start_s, end_s] of a processed performance.
PrimitiveFeatures primitive_features(const ProcessedMotion& motion, double start_s, double end_s,
                                     const BeatTrack* beats);

// The same movement with left and right swapped.
PrimitiveFeatures mirrored_features(const PrimitiveFeatures& f);

// RMS distance (m) between two primitives' samples over the channels both know; +infinity when
// their durations differ by more than `duration_ratio` or they share no sample.
double primitive_distance(const PrimitiveFeatures& a, const PrimitiveFeatures& b,
                          double duration_ratio);

// Classes of the primitives `segments` (one occurrence per segment, in the same order).
DanceStructure classify_primitives(const ProcessedMotion& motion,
                                   const std::vector<Segment>& segments, const BeatTrack* beats,
                                   const Parameters& parameters);
// The same from features already sampled (the benchmark and tests use it directly).
DanceStructure classify_features(const std::vector<PrimitiveFeatures>& features,
                                 const std::vector<Segment>& segments,
                                 const Parameters& parameters);

// "A", "B", ..., "Z", "AA", "AB", ...
std::string structure_label(int class_index);

}  // namespace kp
