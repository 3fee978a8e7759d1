// The master's structure decisions laid over detected classes (annotation/structure_decisions.h):
// each edit, and what survives when the primitives are found again.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/analysis_result.h"
#include "analysis/parameters.h"
#include "annotation/annotation_document.h"
#include "annotation/structure_decisions.h"

namespace kp {
namespace {

// A movement: one pattern of samples per kind (0, 1, 2, ...), plus a small wobble per repetition.
PrimitiveFeatures movement(int kind, double wobble = 0.0) {
  PrimitiveFeatures f;
  f.beats = 2;
  for (int i = 0; i < kStructureSamples * kStructureChannels; ++i)
    f.values.push_back(float(std::sin(0.37 * i * (kind + 1) + kind) + wobble * std::cos(0.9 * i)));
  return f;
}

// The detection of primitives with these spans and movements (as the analysis classifies them).
DanceStructure detect(const std::vector<Segment>& spans, const std::vector<PrimitiveFeatures>& f) {
  return classify_features(f, spans, Parameters());
}

double mirror_ratio() {
  return Parameters().get("structure.mirror_ratio");
}

DanceStructure resolved(const DanceStructure& detected, const StructureDecisions& d) {
  return resolve_structure(detected, d, mirror_ratio());
}

const std::vector<Segment> kSpans = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}};

TEST(StructureDecisions, NoDecisionsShowTheDetectionAsItIs) {
  const DanceStructure detected =
      detect(kSpans, {movement(0), movement(1), movement(0, 0.02), movement(2), movement(1, 0.02)});
  ASSERT_EQ(detected.text, "A B A C B");
  const DanceStructure r = resolved(detected, {});
  EXPECT_EQ(r.text, detected.text);
  ASSERT_EQ(r.classes.size(), 3u);
  EXPECT_EQ(r.classes[0].typical, detected.classes[0].typical);
  EXPECT_EQ(r.classes[0].decision_id, 0);
}

TEST(StructureDecisions, MergeSplitMoveAndNameEachChangeWhatIsShown) {
  const DanceStructure detected =
      detect(kSpans, {movement(0), movement(1), movement(0, 0.02), movement(2), movement(1, 0.02)});
  // Merge B into A: A A A B A (C becomes B, in order of first occurrence).
  StructureDecisions d = merge_classes(resolved(detected, {}), {}, 1, 0);
  DanceStructure r = resolved(detected, d);
  EXPECT_EQ(r.text, "A A A B A");
  EXPECT_GT(r.classes[0].decision_id, 0);
  EXPECT_EQ(d.classes.size(), 1u);  // one class of the master's: the merged one
  // Name it; the untouched class stays as detected.
  d = name_class(r, d, 0, "手拍子");
  r = resolved(detected, d);
  EXPECT_EQ(structure_class_title(r.classes[0]), "A 手拍子");
  EXPECT_EQ(r.classes[1].decision_id, 0);
  // Split the second and last occurrences off: a class of their own, the name stays with A.
  d = split_class(r, d, {1, 4});
  r = resolved(detected, d);
  EXPECT_EQ(r.text, "A B A C B");
  EXPECT_EQ(r.classes[0].name, "手拍子");
  EXPECT_EQ(r.classes[1].name, "");
  // Move the fourth (the lone C) into the named class.
  d = move_occurrence(r, d, 3, 0);
  r = resolved(detected, d);
  EXPECT_EQ(r.text, "A B A A B");
  EXPECT_EQ(r.classes[0].occurrences, (std::vector<int>{0, 2, 3}));
  // Out of range or no-op edits change nothing.
  EXPECT_EQ(merge_classes(r, d, 0, 0), d);
  EXPECT_EQ(merge_classes(r, d, 0, 9), d);
  EXPECT_EQ(split_class(r, d, {0, 2, 3}), d);  // the whole class
  EXPECT_EQ(move_occurrence(r, d, 1, 1), d);   // already there
}

TEST(StructureDecisions, AMovedMirroredRepetitionIsWrittenWithAPrime) {
  // Detected apart at a tight threshold, then put together by the master.
  Parameters tight;
  tight.set("structure.mirrors", 0);
  const DanceStructure detected = classify_features(
      {movement(0), movement(1), mirrored_features(movement(0))}, {{0, 1}, {1, 2}, {2, 3}}, tight);
  ASSERT_EQ(detected.text, "A B C");
  const StructureDecisions d = move_occurrence(resolved(detected, {}), {}, 2, 0);
  const DanceStructure r = resolved(detected, d);
  EXPECT_EQ(r.text, "A B A'");
}

TEST(StructureDecisions, ANameSurvivesPrimitivesFoundAgainAtSlightlyOtherTimes) {
  const DanceStructure before =
      detect(kSpans, {movement(0), movement(1), movement(0, 0.02), movement(2), movement(1, 0.02)});
  StructureDecisions d = name_class(resolved(before, {}), {}, 1, "足踏み");
  // A threshold change: every key pose 40 ms later, and one more repetition of B at the end.
  const DanceStructure after =
      detect({{0.04, 1.04}, {1.04, 2.04}, {2.04, 3.04}, {3.04, 4.04}, {4.04, 5.04}, {5.04, 6.0}},
             {movement(0), movement(1), movement(0, 0.02), movement(2), movement(1, 0.02),
              movement(1, 0.01)});
  const DanceStructure r = resolved(after, d);
  EXPECT_EQ(r.text, "A B A C B B");
  EXPECT_EQ(r.classes[1].name, "足踏み");
  // The new repetition follows the class its detected class went to.
  EXPECT_EQ(r.classes[1].occurrences, (std::vector<int>{1, 4, 5}));
}

TEST(StructureDecisions, ADeletionThatJoinsTwoOccurrencesKeepsTheClassOfTheLongerOne) {
  const DanceStructure before = detect({{0, 1}, {1, 1.5}, {1.5, 3}, {3, 4}},
                                       {movement(0), movement(1), movement(2), movement(3)});
  StructureDecisions d = name_class(resolved(before, {}), {}, 1, "short");
  d = name_class(resolved(before, d), d, 2, "long");
  // The key pose at 1.5 s deleted: one primitive 1-3 s.
  const DanceStructure after =
      detect({{0, 1}, {1, 3}, {3, 4}}, {movement(0), movement(4), movement(3)});
  const DanceStructure r = resolved(after, d);
  ASSERT_EQ(r.occurrences.size(), 3u);
  EXPECT_EQ(r.classes[std::size_t(r.occurrences[1].class_index)].name, "long");
  // Only the shorter one decided: the joined primitive is mostly the undecided one, and is
  // classified as detected.
  const StructureDecisions short_only = name_class(resolved(before, {}), {}, 1, "short");
  EXPECT_EQ(resolved(after, short_only).classes[std::size_t(r.occurrences[1].class_index)].name,
            "");
}

TEST(StructureDecisions, DecisionsNobodyMatchesAreKeptForWhenTheyComeBack) {
  const DanceStructure before = detect({{0, 1}, {1, 2}}, {movement(0), movement(1)});
  const StructureDecisions d = name_class(resolved(before, {}), {}, 1, "B's name");
  // A threshold that finds other key poses, none of whose primitives overlap 1-2 s: the
  // decision matches nothing, and it is not lost.
  const DanceStructure none =
      detect({{0, 0.5}, {0.5, 0.9}, {2.5, 3}}, {movement(0), movement(1), movement(2)});
  for (const PrimitiveClass& c : resolved(none, d).classes) EXPECT_EQ(c.name, "");
  EXPECT_EQ(resolved(before, d).classes[1].name, "B's name");
}

TEST(StructureDecisions, RowsAndTextOfAResolvedStructure) {
  const DanceStructure detected = detect({{0, 1}, {1, 2}}, {movement(0), movement(1)});
  const StructureDecisions d = name_class(resolved(detected, {}), {}, 0, "礼");
  const std::vector<StructurePrimitive> rows = structure_primitives(resolved(detected, d));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], (StructurePrimitive{0, 1, "A", "礼", false, true}));
  EXPECT_EQ(rows[1], (StructurePrimitive{1, 2, "B", "", false, false}));
  EXPECT_EQ(structure_text(rows), "A B");
}

}  // namespace
}  // namespace kp
