// Name tables. Sources: Vicon Plug-in Gait marker placement guide (LFHD, LSHO, LASI, LANK, ...);
// CMU Graphics Lab mocap database (its C3D marker set LFWT/LBWT, its ASF bones lhumerus/lradius,
// its BVH exports lShldr/lForeArm); Mixamo rigs (mixamorig:LeftArm, ...); Bandai Namco Research
// Motiondataset (UpperArm_L, ...); MoCap Toolbox demo data (Qualisys, Head_FL ... BigToe_R) and the
// Qualisys Sports Marker Set (LShoulderTop, WaistLFront, ...). More sets, each documented in
// docs/body-mapping.md with its source: Helen Hayes (Kadaba et al. 1990: LASI/RASI, SACR, LTHI,
// LKNE, LTIB, LANK, LHEE, LTOE; the Plug-in Gait lower body keeps its names), OptiTrack Motive
// Conventional (Plug-in Gait names) and Baseline (HeadTop, WaistLFront, LShoulderTop, LHandOut,
// LAnkleOut, ...), CAST / ISB anatomical landmarks as Visual3D names them (Van Sint Jan: LIAS,
// LIPS, LCAJ, LHM2, LFAL, LFCC, ... with the older CAST aliases LASIS, LPSIS, LLM, LCA), Xsens MVN
// (Pelvis, LeftUpperArm, LeftForeArm, LeftUpperLeg, LeftLowerLeg, LeftToe), Kinect v2 and Azure
// Kinect (SpineBase, ShoulderLeft, HAND_LEFT, ...), OpenPose BODY_25 and COCO-style keypoints
// (Nose, LShoulder, LWrist, MidHip, left_hip, ...). The last convention is generic: any body part
// with a side written as a prefix or suffix, in any case and with any separator (L_, _L, Left,
// .L, ASISl / ASISr).
#include "motion/body_name_tables.h"

#include <cctype>
#include <deque>
#include <string>

namespace kp {

std::string normalised_point_name(std::string_view name) {
  const std::size_t colon = name.find_last_of(":|");
  if (colon != std::string_view::npos) name.remove_prefix(colon + 1);
  // Qualisys Track Manager's skeleton templates prefix their labels with "Q_".
  if (name.size() > 2 && (name[0] == 'Q' || name[0] == 'q') && name[1] == '_')
    name.remove_prefix(2);
  std::string out;
  for (char c : name) {
    if (c == '_' || c == '-' || c == '.' || c == ' ' || c == '\t') continue;
    out += char(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

namespace {

using L = Landmark;
using Alts = std::vector<std::vector<std::string_view>>;

NamingConvention plug_in_gait() {
  return {"Vicon Plug-in Gait / CMU markers",
          {{L::LeftHand, Alts{{"lfin"}, {"lwra", "lwrb"}, {"lwra"}}},
           {L::RightHand, Alts{{"rfin"}, {"rwra", "rwrb"}, {"rwra"}}},
           {L::LeftFoot, Alts{{"lank"}, {"lhee"}, {"ltoe"}}},
           {L::RightFoot, Alts{{"rank"}, {"rhee"}, {"rtoe"}}},
           {L::Waist, Alts{{"lasi", "rasi", "lpsi", "rpsi"},
                           {"lfwt", "rfwt", "lbwt", "rbwt"},
                           {"lasi", "rasi", "sacr"},
                           {"lasi", "rasi"},
                           {"lfwt", "rfwt"}}},
           {L::LeftShoulder, Alts{{"lsho"}}},
           {L::RightShoulder, Alts{{"rsho"}}},
           {L::Head, Alts{{"lfhd", "rfhd", "lbhd", "rbhd"}, {"lfhd", "rfhd"}}},
           {L::LeftElbow, Alts{{"lelb"}}},
           {L::RightElbow, Alts{{"relb"}}},
           {L::LeftWrist, Alts{{"lwra", "lwrb"}, {"lwra"}}},
           {L::RightWrist, Alts{{"rwra", "rwrb"}, {"rwra"}}},
           {L::LeftHip, Alts{{"lasi", "lpsi"}, {"lfwt", "lbwt"}}},
           {L::RightHip, Alts{{"rasi", "rpsi"}, {"rfwt", "rbwt"}}},
           {L::LeftKnee, Alts{{"lkne"}}},
           {L::RightKnee, Alts{{"rkne"}}},
           {L::LeftAnkle, Alts{{"lank"}}},
           {L::RightAnkle, Alts{{"rank"}}},
           {L::LeftToe, Alts{{"ltoe"}}},
           {L::RightToe, Alts{{"rtoe"}}},
           {L::Neck, Alts{{"c7", "clav"}, {"c7"}}}}};
}

NamingConvention mocap_toolbox() {
  return {"MoCap Toolbox / Qualisys markers",
          {{L::LeftHand,
            Alts{{"fingerl"}, {"radiusl", "ulnal"}, {"lhandout"}, {"lwristout", "lwristin"}}},
           {L::RightHand,
            Alts{{"fingerr"}, {"radiusr", "ulnar"}, {"rhandout"}, {"rwristout", "rwristin"}}},
           {L::LeftFoot, Alts{{"anklel"}, {"lankleout"}, {"lheelback"}}},
           {L::RightFoot, Alts{{"ankler"}, {"rankleout"}, {"rheelback"}}},
           {L::Waist, Alts{{"hipfl", "hipfr", "hipbl", "hipbr"},
                           {"waistlfront", "waistrfront", "waistlback", "waistrback"}}},
           {L::LeftShoulder, Alts{{"shoulderl"}, {"lshouldertop"}}},
           {L::RightShoulder, Alts{{"shoulderr"}, {"rshouldertop"}}},
           {L::Head, Alts{{"headfl", "headfr", "headbl", "headbr"},
                          {"headl", "headr", "headfront", "headtop"}}},
           {L::LeftElbow, Alts{{"elbowl"}, {"lelbowout"}}},
           {L::RightElbow, Alts{{"elbowr"}, {"relbowout"}}},
           {L::LeftWrist, Alts{{"radiusl", "ulnal"}, {"lwristout", "lwristin"}}},
           {L::RightWrist, Alts{{"radiusr", "ulnar"}, {"rwristout", "rwristin"}}},
           {L::LeftHip, Alts{{"hipfl", "hipbl"}, {"waistlfront", "waistlback"}}},
           {L::RightHip, Alts{{"hipfr", "hipbr"}, {"waistrfront", "waistrback"}}},
           {L::LeftKnee, Alts{{"kneel"}, {"lkneeout"}}},
           {L::RightKnee, Alts{{"kneer"}, {"rkneeout"}}},
           {L::LeftAnkle, Alts{{"anklel"}, {"lankleout"}}},
           {L::RightAnkle, Alts{{"ankler"}, {"rankleout"}}},
           {L::LeftToe, Alts{{"bigtoel"}, {"ltoetip"}}},
           {L::RightToe, Alts{{"bigtoer"}, {"rtoetip"}}},
           {L::Neck, Alts{{"spine", "sternum"}, {"spinetop"}}}}};
}

NamingConvention cmu_asf() {
  return {"CMU ASF skeleton",
          {{L::LeftHand, Alts{{"lhand"}}},
           {L::RightHand, Alts{{"rhand"}}},
           {L::LeftFoot, Alts{{"lfoot"}}},
           {L::RightFoot, Alts{{"rfoot"}}},
           {L::Waist, Alts{{"root"}}},
           {L::LeftShoulder, Alts{{"lhumerus"}}},
           {L::RightShoulder, Alts{{"rhumerus"}}},
           {L::Head, Alts{{"head"}}},
           {L::LeftElbow, Alts{{"lradius"}}},
           {L::RightElbow, Alts{{"rradius"}}},
           {L::LeftWrist, Alts{{"lwrist"}}},
           {L::RightWrist, Alts{{"rwrist"}}},
           {L::LeftHip, Alts{{"lfemur"}}},
           {L::RightHip, Alts{{"rfemur"}}},
           {L::LeftKnee, Alts{{"ltibia"}}},
           {L::RightKnee, Alts{{"rtibia"}}},
           {L::LeftAnkle, Alts{{"lfoot"}}},
           {L::RightAnkle, Alts{{"rfoot"}}},
           {L::LeftToe, Alts{{"ltoes"}}},
           {L::RightToe, Alts{{"rtoes"}}},
           {L::Neck, Alts{{"lowerneck"}}},
           {L::HeadTop, Alts{{"headend"}}}}};
}

NamingConvention cmu_bvh() {
  return {"CMU BVH skeleton",
          {{L::LeftHand, Alts{{"lhand"}}},
           {L::RightHand, Alts{{"rhand"}}},
           {L::LeftFoot, Alts{{"lfoot"}}},
           {L::RightFoot, Alts{{"rfoot"}}},
           {L::Waist, Alts{{"hip"}, {"hips"}}},
           {L::LeftShoulder, Alts{{"lshldr"}}},
           {L::RightShoulder, Alts{{"rshldr"}}},
           {L::Head, Alts{{"head"}}},
           {L::LeftElbow, Alts{{"lforearm"}}},
           {L::RightElbow, Alts{{"rforearm"}}},
           {L::LeftWrist, Alts{{"lhand"}}},
           {L::RightWrist, Alts{{"rhand"}}},
           {L::LeftHip, Alts{{"lthigh"}}},
           {L::RightHip, Alts{{"rthigh"}}},
           {L::LeftKnee, Alts{{"lshin"}}},
           {L::RightKnee, Alts{{"rshin"}}},
           {L::LeftAnkle, Alts{{"lfoot"}}},
           {L::RightAnkle, Alts{{"rfoot"}}},
           {L::Neck, Alts{{"neck"}}}}};
}

NamingConvention bandai_namco() {
  return {"Bandai Namco skeleton",
          {{L::LeftHand, Alts{{"handl"}}},
           {L::RightHand, Alts{{"handr"}}},
           {L::LeftFoot, Alts{{"footl"}}},
           {L::RightFoot, Alts{{"footr"}}},
           {L::Waist, Alts{{"hips"}}},
           {L::LeftShoulder, Alts{{"upperarml"}}},
           {L::RightShoulder, Alts{{"upperarmr"}}},
           {L::Head, Alts{{"head"}}},
           {L::LeftElbow, Alts{{"lowerarml"}}},
           {L::RightElbow, Alts{{"lowerarmr"}}},
           {L::LeftWrist, Alts{{"handl"}}},
           {L::RightWrist, Alts{{"handr"}}},
           {L::LeftHip, Alts{{"upperlegl"}}},
           {L::RightHip, Alts{{"upperlegr"}}},
           {L::LeftKnee, Alts{{"lowerlegl"}}},
           {L::RightKnee, Alts{{"lowerlegr"}}},
           {L::LeftAnkle, Alts{{"footl"}}},
           {L::RightAnkle, Alts{{"footr"}}},
           {L::LeftToe, Alts{{"toesl"}}},
           {L::RightToe, Alts{{"toesr"}}},
           {L::Neck, Alts{{"neck"}}},
           {L::HeadTop, Alts{{"headend"}}}}};
}

// Mixamo, MotionBuilder HumanIK and most game skeletons: "LeftArm" is the shoulder joint and
// "LeftShoulder" the clavicle, so the arm joint is preferred when both exist.
NamingConvention humanik() {
  return {"Mixamo / HumanIK / Xsens MVN skeleton",
          {{L::LeftHand, Alts{{"lefthand"}}},
           {L::RightHand, Alts{{"righthand"}}},
           {L::LeftFoot, Alts{{"leftfoot"}}},
           {L::RightFoot, Alts{{"rightfoot"}}},
           {L::Waist, Alts{{"hips"}, {"pelvis"}}},
           {L::LeftShoulder, Alts{{"leftarm"}, {"leftupperarm"}, {"leftshoulder"}}},
           {L::RightShoulder, Alts{{"rightarm"}, {"rightupperarm"}, {"rightshoulder"}}},
           {L::Head, Alts{{"head"}}},
           {L::LeftElbow, Alts{{"leftforearm"}, {"leftlowerarm"}}},
           {L::RightElbow, Alts{{"rightforearm"}, {"rightlowerarm"}}},
           {L::LeftWrist, Alts{{"lefthand"}}},
           {L::RightWrist, Alts{{"righthand"}}},
           {L::LeftHip, Alts{{"leftupleg"}, {"leftupperleg"}, {"leftthigh"}}},
           {L::RightHip, Alts{{"rightupleg"}, {"rightupperleg"}, {"rightthigh"}}},
           {L::LeftKnee, Alts{{"leftleg"}, {"leftlowerleg"}, {"leftshin"}}},
           {L::RightKnee, Alts{{"rightleg"}, {"rightlowerleg"}, {"rightshin"}}},
           {L::LeftAnkle, Alts{{"leftfoot"}}},
           {L::RightAnkle, Alts{{"rightfoot"}}},
           {L::LeftToe, Alts{{"lefttoebase"}, {"lefttoe"}}},
           {L::RightToe, Alts{{"righttoebase"}, {"righttoe"}}},
           {L::Neck, Alts{{"neck"}}},
           {L::HeadTop, Alts{{"headtopend"}, {"headend"}}}}};
}

// CAST and the ISB / Van Sint Jan landmark names (Visual3D's OptiTrack Biomech 57 tutorial), with
// the older CAST aliases.
NamingConvention cast_isb() {
  return {"CAST / ISB anatomical landmarks",
          {{L::LeftHand, Alts{{"lhm2"}, {"lusp", "lrsp"}, {"lus", "lrs"}}},
           {L::RightHand, Alts{{"rhm2"}, {"rusp", "rrsp"}, {"rus", "rrs"}}},
           {L::LeftFoot, Alts{{"lfal", "ltam"}, {"llm", "lmm"}, {"lfcc"}, {"lca"}}},
           {L::RightFoot, Alts{{"rfal", "rtam"}, {"rlm", "rmm"}, {"rfcc"}, {"rca"}}},
           {L::Waist, Alts{{"lias", "rias", "lips", "rips"},
                           {"lasis", "rasis", "lpsis", "rpsis"},
                           {"lias", "rias"},
                           {"lasis", "rasis"}}},
           {L::LeftShoulder, Alts{{"lcaj"}, {"lhgt"}, {"lac"}}},
           {L::RightShoulder, Alts{{"rcaj"}, {"rhgt"}, {"rac"}}},
           {L::Head, Alts{{"lah", "rah", "lph", "rph"}, {"lah", "rah"}}},
           {L::LeftElbow, Alts{{"lhle", "lhme"}, {"lhle"}}},
           {L::RightElbow, Alts{{"rhle", "rhme"}, {"rhle"}}},
           {L::LeftWrist, Alts{{"lusp", "lrsp"}, {"lus", "lrs"}}},
           {L::RightWrist, Alts{{"rusp", "rrsp"}, {"rus", "rrs"}}},
           {L::LeftHip, Alts{{"lftc"}, {"lgt"}}},
           {L::RightHip, Alts{{"rftc"}, {"rgt"}}},
           {L::LeftKnee, Alts{{"lfle", "lfme"}, {"lle", "lme"}}},
           {L::RightKnee, Alts{{"rfle", "rfme"}, {"rle", "rme"}}},
           {L::LeftAnkle, Alts{{"lfal", "ltam"}, {"llm", "lmm"}}},
           {L::RightAnkle, Alts{{"rfal", "rtam"}, {"rlm", "rmm"}}},
           {L::LeftToe, Alts{{"lfm2"}, {"lsm"}, {"lfm1"}, {"lfm"}}},
           {L::RightToe, Alts{{"rfm2"}, {"rsm"}, {"rfm1"}, {"rfm"}}},
           {L::Neck, Alts{{"cv7"}, {"sjn"}}}}};
}

// OptiTrack Motive Baseline (37/41 markers) and the Qualisys Sports Marker Set: one spelling.
NamingConvention optitrack_baseline() {
  return {"OptiTrack Motive Baseline / Qualisys Sports markers",
          {{L::LeftHand, Alts{{"lhandout"}, {"lwristout", "lwristin"}}},
           {L::RightHand, Alts{{"rhandout"}, {"rwristout", "rwristin"}}},
           {L::LeftFoot, Alts{{"lankleout"}, {"lheelback"}, {"ltoeout"}, {"ltoetip"}}},
           {L::RightFoot, Alts{{"rankleout"}, {"rheelback"}, {"rtoeout"}, {"rtoetip"}}},
           {L::Waist, Alts{{"waistlfront", "waistrfront", "waistlback", "waistrback"},
                           {"waistlfront", "waistrfront"}}},
           {L::LeftShoulder, Alts{{"lshouldertop"}, {"lshoulderback"}}},
           {L::RightShoulder, Alts{{"rshouldertop"}, {"rshoulderback"}}},
           {L::Head, Alts{{"headtop", "headfront", "headside"},
                          {"headl", "headr", "headfront", "headtop"},
                          {"headtop", "headfront"}}},
           {L::LeftElbow, Alts{{"lelbowout"}}},
           {L::RightElbow, Alts{{"relbowout"}}},
           {L::LeftWrist, Alts{{"lwristout", "lwristin"}}},
           {L::RightWrist, Alts{{"rwristout", "rwristin"}}},
           {L::LeftHip, Alts{{"waistlfront", "waistlback"}}},
           {L::RightHip, Alts{{"waistrfront", "waistrback"}}},
           {L::LeftKnee, Alts{{"lkneeout"}}},
           {L::RightKnee, Alts{{"rkneeout"}}},
           {L::LeftAnkle, Alts{{"lankleout"}}},
           {L::RightAnkle, Alts{{"rankleout"}}},
           {L::LeftToe, Alts{{"ltoetip"}, {"ltoeout"}}},
           {L::RightToe, Alts{{"rtoetip"}, {"rtoeout"}}},
           {L::Neck, Alts{{"backtop"}, {"spinetop"}}}}};
}

// Any body part with its side as a prefix or a suffix: "LShoulder", "ShoulderLeft",
// "left_shoulder", "SHOULDER_LEFT", "Shoulder.L", "ASISl" (Kinect, Azure Kinect, OpenPose, COCO,
// Blender, lab-made sets). Normalised names have no separators, so four spellings cover them.
std::vector<std::string_view> sided_spellings(std::string_view stem, bool left) {
  static std::deque<std::string> storage;  // owns the generated names; a deque never moves them
  std::vector<std::string_view> out;
  const std::string s(stem);
  for (const std::string& name :
       {std::string(left ? "l" : "r") + s, s + (left ? "l" : "r"),
        std::string(left ? "left" : "right") + s, s + (left ? "left" : "right")}) {
    storage.push_back(name);
    out.push_back(storage.back());
  }
  return out;
}

NamingConvention side_affixes() {
  NamingConvention c{"Body part names with side prefixes or suffixes (L_, _L, Left, .L)", {}};
  // Alternatives per landmark: for each stem, each spelling of the side alone; pairs of stems
  // (waist, head) as the four landmarks' centroid, spelled the same way on both sides.
  auto sided = [&](Landmark l, bool left, std::initializer_list<std::string_view> stems) {
    LandmarkNames entry{l, {}};
    for (std::string_view stem : stems)
      for (std::string_view spelled : sided_spellings(stem, left))
        entry.alternatives.push_back({spelled});
    c.landmarks.push_back(std::move(entry));
  };
  auto centre = [&](Landmark l, std::initializer_list<std::string_view> plain,
                    std::initializer_list<std::pair<std::string_view, std::string_view>> pairs) {
    LandmarkNames entry{l, {}};
    for (std::string_view p : plain) entry.alternatives.push_back({p});
    for (auto [front, back] : pairs) {
      for (int k = 0; k < 4; ++k) {
        std::vector<std::string_view> names = {sided_spellings(front, true)[std::size_t(k)],
                                               sided_spellings(front, false)[std::size_t(k)]};
        if (!back.empty()) {
          names.push_back(sided_spellings(back, true)[std::size_t(k)]);
          names.push_back(sided_spellings(back, false)[std::size_t(k)]);
        }
        entry.alternatives.push_back(names);
      }
    }
    c.landmarks.push_back(std::move(entry));
  };
  for (bool left : {true, false}) {
    const Landmark hand = left ? L::LeftHand : L::RightHand;
    sided(hand, left, {"hand", "handtip", "finger", "fin", "index", "wrist"});
  }
  for (bool left : {true, false})
    sided(left ? L::LeftFoot : L::RightFoot, left,
          {"foot", "ankle", "heel", "bigtoe", "toe", "malleolus"});
  centre(L::Waist, {"pelvis", "midhip", "spinebase", "hips", "hip", "sacrum", "sacr"},
         {{"asis", "psis"}, {"asi", "psi"}, {"asis", ""}, {"hip", ""}, {"waist", ""}});
  for (bool left : {true, false})
    sided(left ? L::LeftShoulder : L::RightShoulder, left, {"shoulder", "acromion", "acro", "sho"});
  centre(L::Head, {"head", "nose"}, {{"ear", ""}, {"eye", ""}, {"fhd", "bhd"}});
  for (bool left : {true, false}) {
    sided(left ? L::LeftElbow : L::RightElbow, left, {"elbow", "elb"});
    sided(left ? L::LeftWrist : L::RightWrist, left, {"wrist"});
    sided(left ? L::LeftHip : L::RightHip, left, {"hip", "upleg", "thigh"});
    sided(left ? L::LeftKnee : L::RightKnee, left, {"knee", "kne"});
    sided(left ? L::LeftAnkle : L::RightAnkle, left, {"ankle", "ank"});
    sided(left ? L::LeftToe : L::RightToe, left, {"bigtoe", "toe"});
  }
  c.landmarks.push_back({L::Neck, Alts{{"neck"}, {"spineshoulder"}, {"c7"}}});
  return c;
}
}  // namespace

const std::vector<NamingConvention>& naming_conventions() {
  static const std::vector<NamingConvention> all = {
      plug_in_gait(), mocap_toolbox(), optitrack_baseline(), cast_isb(), cmu_asf(), cmu_bvh(),
      bandai_namco(), humanik(),       side_affixes()};
  return all;
}

}  // namespace kp
