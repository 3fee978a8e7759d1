#include <gtest/gtest.h>

#include "annotation/annotation_document.h"

namespace kp {
namespace {

KeyPose pose(double t, KeyPoseStatus s = KeyPoseStatus::Detected) {
  KeyPose k;
  k.time_s = t;
  k.status = s;
  k.detected_time_s = t;
  return k;
}

TEST(AnnotationDocument, KeepsKeyPosesSortedWithStableIds) {
  AnnotationDocument d;
  const int a = d.insert_key_pose(pose(2.0));
  const int b = d.insert_key_pose(pose(1.0));
  const int c = d.insert_key_pose(pose(3.0));
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 2);
  EXPECT_EQ(c, 3);
  ASSERT_EQ(d.key_poses().size(), 3u);
  EXPECT_EQ(d.key_poses()[0].id, b);
  EXPECT_EQ(d.key_poses()[2].id, c);
  // Moving the first after the last reorders it; its id stays.
  ASSERT_TRUE(d.set_key_pose_time(b, 4.0));
  EXPECT_EQ(d.key_poses().back().id, b);
  EXPECT_DOUBLE_EQ(d.key_pose(b)->time_s, 4.0);
  // Removing and re-inserting with the same id restores it (what undo does).
  const auto removed = d.remove_key_pose(a);
  ASSERT_TRUE(removed);
  EXPECT_EQ(d.key_pose(a), nullptr);
  EXPECT_EQ(d.insert_key_pose(*removed), a);
  EXPECT_EQ(d.key_poses()[0].id, a);
  // Fresh ids never reuse a removed one.
  d.remove_key_pose(c);
  EXPECT_EQ(d.insert_key_pose(pose(5.0)), 4);
  EXPECT_THROW(d.insert_key_pose(*d.key_pose(a)), std::invalid_argument);
  EXPECT_FALSE(d.set_key_pose_time(99, 1.0));
  EXPECT_THROW(d.set_key_pose_time(a, std::nan("")), std::invalid_argument);
}

TEST(AnnotationDocument, CountsReviewAndFindsNextToReview) {
  AnnotationDocument d;
  const int a = d.insert_key_pose(pose(1.0));
  const int b = d.insert_key_pose(pose(2.0));
  const int c = d.insert_key_pose(pose(3.0));
  EXPECT_EQ(d.reviewed_count(), 0);
  EXPECT_EQ(d.next_to_review(0.0), a);
  EXPECT_EQ(d.next_to_review(1.0), b);
  d.set_key_pose_status(b, KeyPoseStatus::Rejected);
  EXPECT_EQ(d.reviewed_count(), 1);
  EXPECT_EQ(d.next_to_review(1.0), c);
  EXPECT_EQ(d.next_to_review(3.5), a);  // wraps round
  d.set_key_pose_status(a, KeyPoseStatus::Accepted);
  d.set_key_pose_status(c, KeyPoseStatus::Moved);
  EXPECT_EQ(d.reviewed_count(), 3);
  EXPECT_FALSE(d.next_to_review(0.0));
  EXPECT_EQ(d.active_key_pose_times(), (std::vector<double>{1.0, 3.0}));
}

TEST(AnnotationDocument, PrimitivesRunBetweenActiveKeyPoses) {
  AnnotationDocument d;
  d.insert_key_pose(pose(1.0, KeyPoseStatus::Accepted));
  d.insert_key_pose(pose(2.0, KeyPoseStatus::Rejected));
  d.insert_key_pose(pose(3.5, KeyPoseStatus::Added));
  d.insert_key_pose(pose(5.0));
  const auto p = motion_primitives(d);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p[0].start_s, 1.0);
  EXPECT_DOUBLE_EQ(p[0].end_s, 3.5);
  EXPECT_EQ(p[0].from_key_pose_id, 1);
  EXPECT_EQ(p[0].to_key_pose_id, 3);
  EXPECT_DOUBLE_EQ(p[1].start_s, 3.5);
  EXPECT_DOUBLE_EQ(p[1].end_s, 5.0);
}

TEST(AnnotationDocument, JsonRoundTripKeepsEverything) {
  AnnotationDocument d;
  d.beat_period_s = 0.704;
  d.frame_rate = 120;
  d.duration_s = 20;
  KeyPose k = pose(1.216, KeyPoseStatus::Moved);
  k.detected_time_s = 1.2;
  k.note = "手の位置が少し高い";
  k.parts = {"left_hand", "com"};
  d.insert_key_pose(k);
  KeyPose added;
  added.time_s = 2.5;
  added.status = KeyPoseStatus::Added;
  d.insert_key_pose(added);
  d.insert_beat({0, 0.512, false, 0.512});
  d.insert_beat({0, 1.230, true, 1.216});
  d.deleted_detected_beats().push_back(1.92);
  d.insert_note({0, 3.0, "ここから二番"});
  d.reference = ReferenceAnnotation{"ref.csv", "csv", {1.2, 2.4}, {"a", "b"}};
  d.provenance.method = "music";
  const AnnotationDocument back = annotation_from_json(annotation_to_json(d));
  d.provenance = {};  // stored beside the annotations, not inside them
  EXPECT_EQ(back, d);
  EXPECT_EQ(provenance_from_json(
                provenance_to_json(Provenance{{{"a", 1}}, "0.1", "2026", "music", "music"})),
            (Provenance{{{"a", 1}}, "0.1", "2026", "music", "music"}));
}

TEST(AnnotationDocument, MalformedJsonNamesTheField) {
  auto message = [](const nlohmann::json& j) {
    try {
      annotation_from_json(j);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({{"key_poses", {{{"time_s", "x"}}}}}),
            "annotations.key_poses[0].time_s: expected a number");
  EXPECT_EQ(message({{"key_poses", {{{"time_s", 1.0}, {"status", "maybe"}}}}}),
            "annotations.key_poses[0].status: unknown status 'maybe'");
  EXPECT_EQ(message({{"key_poses", {{{"id", 1}, {"time_s", 1.0}}, {{"id", 1}, {"time_s", 2.0}}}}}),
            "annotations.key_poses[1]: key pose id 1 already exists");
  EXPECT_EQ(message({{"beats", 3}}), "annotations.beats: expected an array");
  EXPECT_EQ(message(nlohmann::json::array()), "annotations: expected an object");
}

}  // namespace
}  // namespace kp
