#include <set>

#include <gtest/gtest.h>

#include "annotation/detection_merge.h"

namespace kp {
namespace {

AnalysisResult detection(const std::vector<double>& key_pose_times, double period = 0.7,
                         int beats = 20) {
  AnalysisResult r;
  r.method = Method::Music;
  r.beat_source = "music";
  r.beats.period_s = period;
  for (int i = 0; i < beats; ++i) r.beats.times_s.push_back(0.5 + i * period);
  for (double t : key_pose_times) r.keyposes.push_back({t, int(t * 120), {"left_hand", "com"}, t});
  r.parameters = {{"rule.min_parts", 2}};
  r.program_version = "test";
  return r;
}

const KeyPose* at(const AnnotationDocument& d, double t) {
  for (const KeyPose& k : d.key_poses())
    if (std::abs(k.time_s - t) < 1e-9) return &k;
  return nullptr;
}

TEST(DetectionMerge, FreshDocumentHoldsTheDetectionAndItsProvenance) {
  const AnnotationDocument d =
      document_from_analysis(detection({1.2, 2.6}), "2026-12-14T10:00:00Z");
  ASSERT_EQ(d.key_poses().size(), 2u);
  EXPECT_EQ(d.key_poses()[0].status, KeyPoseStatus::Detected);
  EXPECT_EQ(d.key_poses()[0].detected_time_s, 1.2);
  EXPECT_EQ(d.key_poses()[0].parts, (std::vector<std::string>{"left_hand", "com"}));
  EXPECT_EQ(d.beats().size(), 20u);
  EXPECT_DOUBLE_EQ(d.beat_period_s, 0.7);
  EXPECT_EQ(d.provenance.date, "2026-12-14T10:00:00Z");
  EXPECT_EQ(d.provenance.method, "music");
  EXPECT_EQ(d.provenance.program_version, "test");
  EXPECT_EQ(d.provenance.parameters["rule.min_parts"], 2);
  EXPECT_EQ(document_from_analysis(detection({})).provenance.date.size(), 20u);  // now, ISO 8601
}

TEST(DetectionMerge, KeepsEveryDecisionAndReplacesOnlyDetected) {
  AnnotationDocument d = document_from_analysis(detection({1.2, 2.6, 4.0, 5.4, 6.8}));
  const auto& k = d.key_poses();
  const int accepted = k[0].id, moved = k[1].id, rejected = k[2].id, untouched = k[3].id;
  d.set_key_pose_status(accepted, KeyPoseStatus::Accepted);
  d.set_key_pose_time(moved, 2.9);
  d.set_key_pose_status(moved, KeyPoseStatus::Moved);
  d.set_key_pose_status(rejected, KeyPoseStatus::Rejected);
  d.set_key_pose_note(rejected, "not a stop");
  KeyPose added;
  added.time_s = 8.0;
  added.status = KeyPoseStatus::Added;
  const int added_id = d.insert_key_pose(added);

  // The new run finds 1.21 (near the accepted one), 2.6 (where the moved one was detected),
  // 4.02 (near the rejected one), 6.1 and 7.5 (new), and no longer 5.4 nor 6.8.
  const MergeReport report =
      merge_detection(d, detection({1.21, 2.6, 4.02, 6.1, 7.5}), MergePolicy::KeepDecisions);
  EXPECT_EQ(report.kept, 4);
  EXPECT_EQ(report.replaced, 2);
  EXPECT_EQ(report.duplicates, 3);
  EXPECT_EQ(report.added, 2);
  ASSERT_EQ(d.key_poses().size(), 6u);
  EXPECT_EQ(d.key_pose(accepted)->status, KeyPoseStatus::Accepted);
  EXPECT_DOUBLE_EQ(d.key_pose(accepted)->time_s, 1.2);
  EXPECT_DOUBLE_EQ(d.key_pose(moved)->time_s, 2.9);
  EXPECT_EQ(d.key_pose(rejected)->status, KeyPoseStatus::Rejected);
  EXPECT_EQ(d.key_pose(rejected)->note, "not a stop");
  EXPECT_EQ(d.key_pose(added_id)->status, KeyPoseStatus::Added);
  EXPECT_EQ(d.key_pose(untouched), nullptr);
  EXPECT_TRUE(at(d, 6.1) && at(d, 6.1)->status == KeyPoseStatus::Detected);
  EXPECT_TRUE(at(d, 7.5));
  EXPECT_FALSE(at(d, 1.21));
  EXPECT_FALSE(at(d, 6.8));
  // Ids of new key poses never collide with old ones.
  for (const KeyPose& kp : d.key_poses()) {
    if (kp.status == KeyPoseStatus::Detected) {
      EXPECT_GT(kp.id, added_id);
    }
  }
}

TEST(DetectionMerge, OverwriteStartsAgainButKeepsNotesAndReference) {
  AnnotationDocument d = document_from_analysis(detection({1.2, 2.6}));
  d.set_key_pose_status(d.key_poses()[0].id, KeyPoseStatus::Accepted);
  d.insert_note({0, 3.0, "chorus"});
  d.reference = ReferenceAnnotation{"r.csv", "csv", {1.0}, {""}};
  const MergeReport report = merge_detection(d, detection({1.25, 3.3}), MergePolicy::Overwrite);
  EXPECT_EQ(report.kept, 0);
  EXPECT_EQ(report.replaced, 2);
  EXPECT_EQ(report.added, 2);
  ASSERT_EQ(d.key_poses().size(), 2u);
  EXPECT_EQ(d.reviewed_count(), 0);
  EXPECT_DOUBLE_EQ(d.key_poses()[0].time_s, 1.25);
  EXPECT_EQ(d.notes().size(), 1u);
  EXPECT_TRUE(d.reference);
}

TEST(DetectionMerge, EditedBeatsStayAndDeletedBeatsStayDeleted) {
  AnnotationDocument d = document_from_analysis(detection({}, 0.5, 6));  // 0.5 1.0 ... 3.0
  Beat corrected = d.beats()[1];
  corrected.time_s = 1.04;
  corrected.edited = true;
  d.replace_beat(corrected);
  const Beat removed = *d.remove_beat(d.beats()[3].id);  // 2.0
  d.deleted_detected_beats().push_back(*removed.detected_time_s);
  // A re-run with a slightly different phase.
  merge_detection(d, detection({}, 0.5, 6), MergePolicy::KeepDecisions);
  const std::vector<double> times = d.beat_times();
  EXPECT_EQ(times, (std::vector<double>{0.5, 1.04, 1.5, 2.5, 3.0}));
  EXPECT_TRUE(d.beat(corrected.id)->edited);
  merge_detection(d, detection({}, 0.5, 6), MergePolicy::Overwrite);
  EXPECT_EQ(d.beat_times(), (std::vector<double>{0.5, 1.0, 1.5, 2.0, 2.5, 3.0}));
}

TEST(DetectionMerge, ExplicitWindowDecidesWhatIsTheSameKeyPose) {
  AnnotationDocument d = document_from_analysis(detection({2.0}));
  d.set_key_pose_status(d.key_poses()[0].id, KeyPoseStatus::Accepted);
  AnnotationDocument narrow = d;
  merge_detection(narrow, detection({2.2}), MergePolicy::KeepDecisions, 0.1);
  EXPECT_EQ(narrow.key_poses().size(), 2u);
  merge_detection(d, detection({2.2}), MergePolicy::KeepDecisions, 0.3);
  EXPECT_EQ(d.key_poses().size(), 1u);
}

// Detections with their own parts, for the tie-breaking cases.
AnalysisResult detection_with_parts(
    const std::vector<std::pair<double, std::vector<std::string>>>& key_poses) {
  AnalysisResult r = detection({});
  for (const auto& [t, parts] : key_poses) r.keyposes.push_back({t, int(t * 120), parts, t});
  return r;
}

TEST(DetectionMerge, SameDetectionKeepsItsIdsAcrossReruns) {
  AnnotationDocument d = document_from_analysis(detection({1.2, 2.6, 4.0}), "2026");
  const std::vector<KeyPose> before = d.key_poses();
  // The same detection, and one a few milliseconds off (a threshold nudged): same ids.
  merge_detection(d, detection({1.2, 2.6, 4.0}), MergePolicy::KeepDecisions);
  EXPECT_EQ(d.key_poses(), before);
  merge_detection(d, detection({1.21, 2.59, 4.0, 5.4}), MergePolicy::KeepDecisions);
  ASSERT_EQ(d.key_poses().size(), 4u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(d.key_poses()[i].id, before[i].id);
  EXPECT_GT(d.key_poses()[3].id, before[2].id);
  // Beats keep their ids too.
  const std::vector<Beat> beats = d.beats();
  merge_detection(d, detection({1.21, 2.59, 4.0, 5.4}), MergePolicy::KeepDecisions);
  EXPECT_EQ(d.beats(), beats);
}

// A threshold changed and changed back: the key poses the change dropped come back with the ids
// they had (an archivist's exported ids survive a tried-and-undone threshold), and one that is new
// gets a new id.
TEST(DetectionMerge, ADetectionDroppedAndFoundAgainTakesItsIdBack) {
  AnnotationDocument d = document_from_analysis(detection({1.2, 2.6, 4.0, 5.4}), "2026");
  const std::vector<KeyPose> before = d.key_poses();
  merge_detection(d, detection({1.2, 4.0}), MergePolicy::KeepDecisions);
  ASSERT_EQ(d.key_poses().size(), 2u);
  merge_detection(d, detection({1.2, 2.61, 4.0, 5.4, 6.8}), MergePolicy::KeepDecisions);
  ASSERT_EQ(d.key_poses().size(), 5u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(d.key_poses()[i].id, before[i].id) << i;
  EXPECT_GT(d.key_poses()[4].id, before[3].id);
  // An id is taken back once: dropped and found again, the next one there is new.
  const int id_at_2_6 = d.key_poses()[1].id;
  merge_detection(d, detection({1.2, 4.0, 5.4, 6.8}), MergePolicy::KeepDecisions);
  merge_detection(d, detection({1.2, 2.6, 2.62, 4.0, 5.4, 6.8}), MergePolicy::KeepDecisions);
  ASSERT_EQ(d.key_poses().size(), 6u);
  EXPECT_EQ(d.key_poses()[1].id, id_at_2_6);
  std::set<int> ids;
  for (const KeyPose& k : d.key_poses()) ids.insert(k.id);
  EXPECT_EQ(ids.size(), 6u);  // the one beside it has an id of its own
}

TEST(DetectionMerge, ADeletedDetectionStaysDeletedThroughEveryRerun) {
  AnnotationDocument d = document_from_analysis(detection({1.2, 2.6, 4.0}), "2026");
  const KeyPose gone = *d.remove_key_pose(d.key_poses()[1].id);
  d.add_deleted_key_pose({gone.id, *gone.detected_time_s, gone.parts});
  // The same detection, one moved by 60 ms (within a quarter of the 0.7 s beat), and one where
  // the detection lists other parts: it stays deleted each time.
  for (double t : {2.6, 2.66, 2.54}) {
    const MergeReport report =
        merge_detection(d, detection({1.2, t, 4.0}), MergePolicy::KeepDecisions);
    EXPECT_EQ(report.suppressed, 1) << t;
    ASSERT_EQ(d.key_poses().size(), 2u) << t;
    EXPECT_FALSE(at(d, t)) << t;
  }
  merge_detection(d, detection_with_parts({{2.6, {"feet"}}}), MergePolicy::KeepDecisions);
  EXPECT_TRUE(d.key_poses().empty());
  // Beyond a quarter beat it is another key pose, which the tombstone does not hide.
  merge_detection(d, detection({2.6 + 0.7 * 0.3}), MergePolicy::KeepDecisions);
  EXPECT_EQ(d.key_poses().size(), 1u);
  // A tombstone hides one detection only: the nearest.
  merge_detection(d, detection({2.5, 2.62}), MergePolicy::KeepDecisions);
  ASSERT_EQ(d.key_poses().size(), 1u);
  EXPECT_DOUBLE_EQ(d.key_poses()[0].time_s, 2.5);
  // Starting over forgets it.
  merge_detection(d, detection({2.6}), MergePolicy::Overwrite);
  EXPECT_EQ(d.key_poses().size(), 1u);
  EXPECT_TRUE(d.deleted_key_poses().empty());
}

TEST(DetectionMerge, PartsBreakTiesBetweenTwoEquallyNearDetections) {
  AnnotationDocument d;
  d.add_deleted_key_pose({1, 2.0, {"left_hand", "right_hand", "com"}});
  merge_detection(
      d,
      detection_with_parts({{1.95, {"feet", "com"}}, {2.05, {"left_hand", "right_hand", "com"}}}),
      MergePolicy::KeepDecisions);
  ASSERT_EQ(d.key_poses().size(), 1u);
  EXPECT_DOUBLE_EQ(d.key_poses()[0].time_s, 1.95);
}

TEST(DetectionMerge, AnAddedKeyPoseStandsInOnlyForADetectionRightThere) {
  AnnotationDocument d;
  KeyPose added;
  added.time_s = 2.0;
  added.status = KeyPoseStatus::Added;
  d.insert_key_pose(added);
  // 0.1 s away (within a quarter of the 0.7 s beat): the same key pose; 0.3 s away: another.
  merge_detection(d, detection({2.1, 4.3}), MergePolicy::KeepDecisions);
  EXPECT_EQ(d.key_poses().size(), 2u);
  merge_detection(d, detection({2.3, 4.3}), MergePolicy::KeepDecisions);
  EXPECT_EQ(d.key_poses().size(), 3u);
}

TEST(DetectionMerge, ANoteOnADetectedKeyPoseIsADecision) {
  AnnotationDocument d = document_from_analysis(detection({1.2}), "2026");
  const int id = d.key_poses()[0].id;
  d.set_key_pose_note(id, "hands high");
  merge_detection(d, detection({}), MergePolicy::KeepDecisions);
  ASSERT_TRUE(d.key_pose(id));
  EXPECT_EQ(d.key_pose(id)->note, "hands high");
}

TEST(DetectionMerge, TheProvenanceDateIsLeftForTheSaveToStamp) {
  AnnotationDocument d = document_from_analysis(detection({1.2}), "2026-12-01T00:00:00Z");
  AnalysisResult rerun = detection({1.2});
  rerun.parameters = {{"rule.min_parts", 3}};
  merge_detection(d, rerun, MergePolicy::KeepDecisions);
  EXPECT_EQ(d.provenance.date, "2026-12-01T00:00:00Z");
  EXPECT_EQ(d.provenance.parameters["rule.min_parts"], 3);
}

}  // namespace
}  // namespace kp
