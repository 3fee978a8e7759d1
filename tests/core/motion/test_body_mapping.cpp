// Body mappings: the JSON schema (docs/body-mapping.md), subjects, the marker-set key, resolving a
// mapping on a clip, the name tables of documented marker sets (each on a generated clip with the
// set's documented labels, where ../shared/data has no file using it), partial bodies, and the
// geometric suggestion on the Phoenix dance (Channel101...).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/file_error.h"
#include "motion/body_mapping.h"
#include "motion/body_mapping_suggestion.h"
#include "motion/motion_file.h"
#include "motion/motion_processing.h"
#include "motion/rule_inputs.h"
#include "motion_test_data.h"

#include "shared_data.h"

namespace kp {
namespace {

using test::shared;
using L = Landmark;

MotionClip named(std::vector<std::string> names, int frames = 1) {
  MotionClip clip;
  clip.frame_rate = 100;
  clip.frame_count = frames;
  clip.point_names = std::move(names);
  clip.xyz.assign(clip.point_names.size() * 3 * std::size_t(frames), 0.0f);
  return clip;
}

std::string label_of(const MotionClip& clip, const BodyModel& body, Landmark l) {
  std::string s;
  for (int id : body[l]) {
    if (!s.empty()) s += '+';
    s += label_without_subject(clip.point_names[std::size_t(id)]);
  }
  return s;
}

TEST(BodyMapping, JsonRoundTripAndTheBareForm) {
  KP_REQUIRE_SHARED_DATA();
  BodyMapping m;
  m.subject = "Daphnee";
  m.labels[std::size_t(L::LeftHand)] = {"LFIN"};
  m.labels[std::size_t(L::Waist)] = {"LASI", "RASI", "LPSI", "RPSI"};
  const nlohmann::json j = body_mapping_to_json(m);
  EXPECT_EQ(j["schema"], "keypose.body_mapping/1");
  EXPECT_EQ(j["subject"], "Daphnee");
  EXPECT_EQ(j["landmarks"]["left_hand"], "LFIN");  // one label: a string
  EXPECT_EQ(j["landmarks"]["waist"].size(), 4u);   // several: their centroid
  EXPECT_EQ(body_mapping_from_json(j), m);
  const BodyMapping bare =
      body_mapping_from_json(nlohmann::json::parse(R"({"head": ["A", "B"], "left_foot": "C"})"));
  EXPECT_EQ(bare.subject, "");
  EXPECT_EQ(bare.labels[std::size_t(L::Head)], (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(bare.missing_required().size(), 6u);
  for (const char* bad :
       {R"([1])", R"({"elbow_of_doom": "A"})", R"({"head": 3})", R"({"head": ["A", 3]})",
        R"({"head": ""})", R"({"schema": "keypose.body_mapping/9", "landmarks": {}})",
        R"({"schema": "keypose.body_mapping/1"})", R"({"landmarks": {}, "extra": 1})"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(body_mapping_from_json(nlohmann::json::parse(bad)), std::invalid_argument);
  }
  const std::string path = test::temp_path("mapping.json");
  write_body_mapping(path, m);
  EXPECT_EQ(read_body_mapping(path), m);
  test::write_text(path, "{\"head\": ");
  EXPECT_THROW(read_body_mapping(path), FileError);
  std::remove(path.c_str());
}

TEST(BodyMapping, SubjectsAndObjectsOfTheViconFile) {
  KP_REQUIRE_SHARED_DATA();
  const MotionClip clip = load_motion(shared("c3d/ezc3d_testfiles/Vicon.c3d"));
  const std::vector<CaptureSubject> subjects = capture_subjects(clip);
  ASSERT_EQ(subjects.size(), 2u);
  EXPECT_EQ(subjects[0].prefix, "boite");  // the box, an object
  EXPECT_EQ(subjects[0].points.size(), 8u);
  EXPECT_EQ(subjects[1].prefix, "Daphnee");
  EXPECT_EQ(subjects[1].points.size(), 43u);
  EXPECT_EQ(label_without_subject("Daphnee:ASISr"), "ASISr");
  EXPECT_EQ(subject_of_label("Daphnee:ASISr"), "Daphnee");
}

TEST(BodyMapping, MarkerSetKeyIgnoresSubjectAndOrder) {
  const MotionClip a = named({"Anna:LFHD", "Anna:RFHD", "Anna:C7"});
  const MotionClip b = named({"Ben:C7", "Ben:RFHD", "Ben:LFHD"});
  const MotionClip c = named({"C7", "LFHD", "RFHD", ""});
  EXPECT_EQ(marker_set_key(a), marker_set_key(b));
  EXPECT_EQ(marker_set_key(a), marker_set_key(c));
  EXPECT_EQ(marker_set_key(a), "C7\nLFHD\nRFHD\n");
  EXPECT_NE(marker_set_key(a), marker_set_key(named({"C7", "LFHD"})));
}

TEST(BodyMapping, ResolvesWithinTheSubject) {
  const MotionClip clip = named({"Box:Head", "Dancer:Head", "Dancer:hand_l", "Dancer:Hand_R"});
  BodyMapping m;
  m.subject = "Dancer";
  m.labels[std::size_t(L::Head)] = {"Head"};
  m.labels[std::size_t(L::LeftHand)] = {"HAND-L"};          // case and separators ignored
  m.labels[std::size_t(L::RightHand)] = {"Dancer:Hand_R"};  // a prefixed label is fine too
  const BodyModel body = body_from_mapping(m, clip);
  EXPECT_EQ(body[L::Head], std::vector<int>{1});
  EXPECT_EQ(body[L::LeftHand], std::vector<int>{2});
  EXPECT_EQ(body[L::RightHand], std::vector<int>{3});
  EXPECT_EQ(body_missing_required(body).size(), 5u);  // a partial body is a body
  m.labels[std::size_t(L::LeftFoot)] = {"Toe"};
  try {
    body_from_mapping(m, clip);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("left_foot"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"Toe\""), std::string::npos) << e.what();
  }
  m.subject = "Nobody";
  EXPECT_THROW(body_from_mapping(m, clip), std::invalid_argument);
}

// Documented label lists (docs/body-mapping.md gives each source), with "L"/"R" expanded.
std::vector<std::string> sided(std::initializer_list<const char*> centre,
                               std::initializer_list<const char*> per_side, const char* left,
                               const char* right, bool suffix = false) {
  std::vector<std::string> names(centre.begin(), centre.end());
  for (const char* side : {left, right})
    for (const char* n : per_side)
      names.push_back(suffix ? std::string(n) + side : std::string(side) + n);
  return names;
}

TEST(BodyMapping, DocumentedMarkerSetsMapByName) {
  struct Case {
    const char* set;
    std::vector<std::string> labels;
    const char* convention;
    std::vector<Landmark> missing;  // required landmarks the set does not have
    const char* left_hand;
    const char* waist;
  };
  const std::vector<Case> cases = {
      {"Plug-in Gait full body",
       sided({"C7", "T10", "CLAV", "STRN", "RBAK", "SACR"},
             {"FHD", "BHD", "SHO", "UPA", "ELB", "FRM", "WRA", "WRB", "FIN", "ASI", "PSI", "THI",
              "KNE", "TIB", "ANK", "HEE", "TOE"},
             "L", "R"),
       "Plug-in Gait",
       {},
       "LFIN",
       "LASI+RASI+LPSI+RPSI"},
      {"Plug-in Gait upper body",
       sided({"C7", "T10", "CLAV", "STRN", "RBAK"},
             {"FHD", "BHD", "SHO", "UPA", "ELB", "FRM", "WRA", "WRB", "FIN"}, "L", "R"),
       "Plug-in Gait",
       {L::LeftFoot, L::RightFoot, L::Waist},
       "LFIN",
       ""},
      {"Plug-in Gait lower body",
       sided({}, {"ASI", "PSI", "THI", "KNE", "TIB", "ANK", "HEE", "TOE"}, "L", "R"),
       "Plug-in Gait",
       {L::LeftHand, L::RightHand, L::LeftShoulder, L::RightShoulder, L::Head},
       "",
       "LASI+RASI+LPSI+RPSI"},
      {"Helen Hayes (Kadaba 1990)",
       sided({"SACR"}, {"ASI", "THI", "KNE", "TIB", "ANK", "HEE", "TOE"}, "L", "R"),
       "Plug-in Gait",
       {L::LeftHand, L::RightHand, L::LeftShoulder, L::RightShoulder, L::Head},
       "",
       "LASI+RASI+SACR"},
      {"OptiTrack Motive Conventional (Plug-in Gait names)",
       sided({"C7", "T10", "CLAV", "STRN", "RBAK"},
             {"FHD", "BHD", "SHO", "UPA", "ELB", "FRM", "WRA", "WRB", "FIN", "ASI", "PSI", "THI",
              "KNE", "TIB", "ANK", "HEE", "TOE"},
             "L", "R"),
       "Plug-in Gait",
       {},
       "LFIN",
       "LASI+RASI+LPSI+RPSI"},
      {"OptiTrack Motive Baseline",
       sided(
           {"HeadTop", "HeadFront", "HeadSide", "BackTop", "Chest", "BackLeft", "BackRight",
            "WaistLFront", "WaistRFront", "WaistLBack", "WaistRBack"},
           {"ShoulderBack", "ShoulderTop", "UArmHigh", "ElbowOut", "WristOut", "WristIn", "HandOut",
            "ThighFront", "KneeOut", "Shin", "AnkleOut", "ToeOut", "ToeIn", "HeelBack"},
           "L", "R"),
       "OptiTrack",
       {},
       "LHandOut",
       "WaistLFront+WaistRFront+WaistLBack+WaistRBack"},
      {"Qualisys Sports (QTM's Q_ prefix)",
       sided({"Q_HeadL", "Q_HeadR", "Q_HeadFront", "Q_HeadTop", "Q_Chest", "Q_SpineTop",
              "Q_WaistLFront", "Q_WaistRFront", "Q_WaistLBack", "Q_WaistRBack"},
             {"ShoulderTop", "Arm", "ElbowOut", "WristOut", "WristIn", "HandOut", "Thigh",
              "KneeOut", "Shin", "AnkleOut", "HeelBack", "ToeTip"},
             "Q_L", "Q_R"),
       "Qualisys",
       {},
       "Q_LHandOut",
       "Q_WaistLFront+Q_WaistRFront+Q_WaistLBack+Q_WaistRBack"},
      {"CAST / ISB (Visual3D's OptiTrack Biomech 57)",
       sided({"SJN", "SXS", "CV7", "TV2", "TV7"},
             {"AH",  "PH",  "HGT", "IAS", "IPS", "CAJ", "HLE", "HME", "UA",
              "HM2", "USP", "RSP", "FTC", "FLE", "FME", "TH",  "SK",  "TTC",
              "FAX", "FAL", "TAM", "FM5", "FM1", "FM2", "FCC"},
             "L", "R"),
       "CAST",
       {},
       "LHM2",
       "LIAS+RIAS+LIPS+RIPS"},
      {"CAST lower body (Cappozzo 1995 aliases)",
       sided({}, {"ASIS", "PSIS", "GT", "LE", "ME", "HF", "TT", "LM", "MM", "CA", "FM", "SM", "VM"},
             "L", "R"),
       "CAST",
       {L::LeftHand, L::RightHand, L::LeftShoulder, L::RightShoulder, L::Head},
       "",
       "LASIS+RASIS+LPSIS+RPSIS"},
      {"Xsens MVN BVH",
       sided({"Pelvis", "L5", "L3", "T12", "T8", "Neck", "Head"},
             {"Shoulder", "UpperArm", "ForeArm", "Hand", "UpperLeg", "LowerLeg", "Foot", "Toe"},
             "Left", "Right"),
       "Xsens",
       {},
       "LeftHand",
       "Pelvis"},
      {"Kinect v2",
       sided({"SpineBase", "SpineMid", "Neck", "Head", "SpineShoulder"},
             {"Shoulder", "Elbow", "Wrist", "Hand", "Hip", "Knee", "Ankle", "Foot", "HandTip",
              "Thumb"},
             "Left", "Right", true),
       "side",
       {},
       "HandLeft",
       "SpineBase"},
      {"Azure Kinect",
       sided({"PELVIS", "SPINE_NAVEL", "SPINE_CHEST", "NECK", "HEAD", "NOSE"},
             {"CLAVICLE_", "SHOULDER_", "ELBOW_", "WRIST_", "HAND_", "HANDTIP_", "THUMB_", "HIP_",
              "KNEE_", "ANKLE_", "FOOT_", "EYE_", "EAR_"},
             "LEFT", "RIGHT", true),
       "side",
       {},
       "HAND_LEFT",
       "PELVIS"},
      {"OpenPose BODY_25",
       sided({"Nose", "Neck", "MidHip"},
             {"Shoulder", "Elbow", "Wrist", "Hip", "Knee", "Ankle", "Eye", "Ear", "BigToe",
              "SmallToe", "Heel"},
             "L", "R"),
       "side",
       {},
       "LWrist",
       "MidHip"},
      {"COCO keypoints",
       sided({"nose"}, {"_eye", "_ear", "_shoulder", "_elbow", "_wrist", "_hip", "_knee", "_ankle"},
             "left", "right"),
       "side",
       {},
       "left_wrist",
       "left_hip+right_hip"},
      {"Blender / lab suffixes",
       sided({"pelvis", "head"}, {"hand.", "foot.", "shoulder.", "elbow.", "knee."}, "L", "R",
             true),
       "side",
       {},
       "hand.L",
       "pelvis"},
      {"Vicon lab suffixes (ASISl / ASISr)",
       sided({"STER", "XIPH", "T1", "HEAD"}, {"ASIS", "PSIS", "ACRO", "HAND", "ANKLE"}, "l", "r",
             true),
       "side",
       {},
       "HANDl",
       "ASISl+ASISr+PSISl+PSISr"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.set);
    const MotionClip clip = named(c.labels);
    const BodyModel body = BodyModel::best_match(clip);
    EXPECT_NE(body.convention.find(c.convention), std::string::npos) << body.convention;
    EXPECT_EQ(body_missing_required(body), c.missing) << landmark_list(body_missing_required(body));
    EXPECT_EQ(label_of(clip, body, L::LeftHand), c.left_hand);
    EXPECT_EQ(label_of(clip, body, L::Waist), c.waist);
    if (c.missing.empty()) {
      EXPECT_NO_THROW(BodyModel::detect(clip));
      // Left is left: no left landmark took a right-hand label.
      for (Landmark l : {L::LeftHand, L::LeftFoot, L::LeftShoulder}) {
        const std::string name = label_of(clip, body, l);
        EXPECT_TRUE(name.find("Right") == std::string::npos &&
                    name.find("RIGHT") == std::string::npos &&
                    name.find("right") == std::string::npos)
            << name;
      }
    }
  }
}

TEST(BodyMapping, PartialBodyIsAnalysedWithTheCurvesItHas) {
  // A gait trial's legs: feet speeds exist, hands and the centre of mass do not, and the rule
  // inputs say exactly why.
  MotionClip clip =
      named(sided({"SACR"}, {"ASI", "THI", "KNE", "TIB", "ANK", "HEE", "TOE"}, "L", "R"), 200);
  for (int f = 0; f < clip.frame_count; ++f)
    for (int p = 0; p < clip.point_count(); ++p)
      clip.xyz[(std::size_t(f) * std::size_t(clip.point_count()) + std::size_t(p)) * 3] =
          0.01f * float(f) + 0.1f * float(p);
  const BodyModel body = BodyModel::best_match(clip);
  const ProcessedMotion m = process_motion(clip, body);
  EXPECT_GT(m.speeds[Part::LeftFoot].valid[100], 0);
  EXPECT_NEAR(m.speeds[Part::LeftFoot].speed[100], 1.0, 1e-3);
  EXPECT_EQ(m.speeds[Part::LeftHand].valid[100], 0);
  EXPECT_EQ(m.speeds[Part::Com].valid[100], 0);
  const auto missing = missing_rule_inputs(body);
  EXPECT_TRUE(missing[int(Part::LeftFoot)].empty());
  EXPECT_EQ(missing[int(Part::LeftHand)],
            (std::vector<Landmark>{L::LeftHand, L::LeftShoulder, L::RightShoulder, L::Head}));
  EXPECT_EQ(missing_rule_inputs_text(missing),
            "left_hand (needs left_hand, left_shoulder, right_shoulder, head); right_hand (needs "
            "right_hand, left_shoulder, right_shoulder, head); com (needs left_hand, right_hand, "
            "left_shoulder, right_shoulder, head)");
}

TEST(BodyMapping, EverySharedFileGetsASuggestion) {
  KP_REQUIRE_SHARED_DATA();
  // Name tables where they apply; the one-armed Vicon model and the legs-only gait trial stay
  // partial, and say what is missing.
  struct Case {
    const char* file;
    bool complete;
  } cases[] = {{"c3d/cmu_08_01_excerpt_motionx/08_01.c3d", true},
               {"markers_csv/dance1_markers_mm.csv", true},
               {"bvh/bandai_namco_dataset1/dataset-1_dance-short_normal_001.bvh", true},
               {"asf_amc/cmu_dance/05_02.amc", true},
               {"c3d/c3d_org_sample13_phoenix_dance/Dance1.c3d", true},
               {"c3d/ezc3d_testfiles/Vicon.c3d", false},
               {"c3d/c3d_org_sample01_format_variants/Eb015pr.c3d", false}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const MotionClip clip = load_motion(shared(c.file));
    const MappingSuggestion s = suggest_body_mapping(clip);
    EXPECT_EQ(s.missing.empty(), c.complete) << landmark_list(s.missing);
    for (int l = 0; l < kRequiredLandmarkCount; ++l)
      EXPECT_EQ(s.mapping.has(Landmark(l)), !s.source[std::size_t(l)].empty());
  }
  const MappingSuggestion vicon =
      suggest_body_mapping(load_motion(shared("c3d/ezc3d_testfiles/Vicon.c3d")));
  EXPECT_EQ(vicon.mapping.subject, "Daphnee");  // the subject, not the box
  EXPECT_EQ(vicon.mapping.labels[std::size_t(L::Waist)],
            (std::vector<std::string>{"ASISl", "ASISr", "PSISl", "PSISr"}));
}

TEST(BodyMapping, GeometryAgreesWithTheNamesOfNamedFiles) {
  KP_REQUIRE_SHARED_DATA();
  // The labels replaced by M0, M1, ...: the geometry alone must put every landmark on markers
  // whose real names say the same body part and side.
  struct Case {
    const char* file;
    std::vector<std::pair<Landmark, std::string>> expected;  // landmark -> a name part
  } cases[] = {
      {"markers_csv/dance1_markers_mm.csv",
       {{L::LeftHand, "Finger_L"},
        {L::RightHand, "Finger_R"},
        {L::LeftFoot, "_L"},
        {L::RightFoot, "_R"},
        {L::Waist, "Hip_"},
        {L::LeftShoulder, "Shoulder_L"},
        {L::RightShoulder, "Shoulder_R"},
        {L::Head, "Head_"}}},
      {"markers_csv/dance2_markers_mm.csv",
       {{L::LeftHand, "Finger_L"},
        {L::RightHand, "Finger_R"},
        {L::LeftFoot, "_L"},
        {L::RightFoot, "_R"},
        {L::Waist, "Hip_"},
        {L::LeftShoulder, "Shoulder_L"},
        {L::RightShoulder, "Shoulder_R"},
        {L::Head, "Head_"}}},
      // (A walk: its right toe marker is not rigid with the right foot and lands on the left, so
      // the feet are not checked here.)
      {"c3d/cmu_08_01_excerpt_motionx/08_01.c3d",
       {{L::LeftHand, ":LWR"},
        {L::RightHand, ":RWR"},
        {L::Waist, "WT"},
        {L::LeftShoulder, "LSHO"},
        {L::RightShoulder, "RSHO"},
        {L::Head, "HD"}}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    MotionClip clip = load_motion(shared(c.file));
    const std::vector<std::string> real = clip.point_names;
    for (int p = 0; p < clip.point_count(); ++p)
      clip.point_names[std::size_t(p)] = std::string("M").append(std::to_string(p));
    const MappingSuggestion s = suggest_body_mapping(clip);
    for (const auto& [landmark, part] : c.expected) {
      SCOPED_TRACE(std::string(landmark_key(landmark)));
      const auto& labels = s.mapping.labels[std::size_t(landmark)];
      ASSERT_FALSE(labels.empty());
      EXPECT_NE(s.source[std::size_t(landmark)].find("geometry"), std::string::npos);
      for (const std::string& label : labels) {
        const std::string name = real[std::size_t(std::stoi(label.substr(1)))];
        EXPECT_NE(name.find(part), std::string::npos) << name;
      }
    }
  }
}

TEST(BodyMapping, PhoenixDanceFromItsGeometry) {
  KP_REQUIRE_SHARED_DATA();
  // Dance1.c3d's 40 markers are named Channel101...: the mapping comes from the geometry alone.
  // Checked by hand on the positions: 101-104 are the four markers at the top (1.70-1.76 m);
  // 129-132 and 141-144 the two feet (0.05-0.14 m), each moving as one, and in each foot the
  // marker farthest from the highest one (129, 141) is 17 cm from it: the toe, so the dancer faces
  // the toes' way and 141-144 is the left foot; 113, 114, 159, 160 the pelvis ring (0.95 m);
  // 117 and 156 the tops of the two upper-arm groups (117-119, 154-156) at shoulder height, 156
  // on the left; 125-128 and 145-148 the two hand clusters that move the most, 148 on the left.
  const MotionClip clip = load_motion(shared("c3d/c3d_org_sample13_phoenix_dance/Dance1.c3d"));
  const MappingSuggestion s = suggest_body_mapping(clip);
  auto labels = [&](Landmark l) { return s.mapping.labels[std::size_t(l)]; };
  using V = std::vector<std::string>;
  EXPECT_EQ(labels(L::Head), (V{"Channel101", "Channel102", "Channel103", "Channel104"}));
  EXPECT_EQ(labels(L::LeftFoot), (V{"Channel141", "Channel142", "Channel143", "Channel144"}));
  EXPECT_EQ(labels(L::RightFoot), (V{"Channel129", "Channel130", "Channel131", "Channel132"}));
  EXPECT_EQ(labels(L::Waist), (V{"Channel113", "Channel114", "Channel159", "Channel160"}));
  EXPECT_EQ(labels(L::LeftShoulder), V{"Channel156"});
  EXPECT_EQ(labels(L::RightShoulder), V{"Channel117"});
  EXPECT_EQ(labels(L::LeftHand), V{"Channel148"});
  EXPECT_EQ(labels(L::RightHand), V{"Channel128"});
  EXPECT_TRUE(s.missing.empty());
  EXPECT_FALSE(s.from_names_only);
}

}  // namespace
}  // namespace kp
