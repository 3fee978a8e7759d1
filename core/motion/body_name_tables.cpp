// Name tables. Sources: Vicon Plug-in Gait marker placement guide (LFHD, LSHO, LASI, LANK, ...);
// CMU Graphics Lab mocap database (its C3D marker set LFWT/LBWT, its ASF bones lhumerus/lradius,
// its BVH exports lShldr/lForeArm); Mixamo rigs (mixamorig:LeftArm, ...); Bandai Namco Research
// Motiondataset (UpperArm_L, ...); MoCap Toolbox demo data (Qualisys, Head_FL ... BigToe_R) and the
// Qualisys Sports Marker Set (LShoulderTop, WaistLFront, ...).
#include "motion/body_name_tables.h"

#include <cctype>
#include <string>

namespace kp {

std::string normalised_point_name(std::string_view name) {
  const std::size_t colon = name.find_last_of(":|");
  if (colon != std::string_view::npos) name.remove_prefix(colon + 1);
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
  return {"Mixamo / HumanIK skeleton",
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

}  // namespace

const std::vector<NamingConvention>& naming_conventions() {
  static const std::vector<NamingConvention> all = {plug_in_gait(), mocap_toolbox(), cmu_asf(),
                                                    cmu_bvh(),      bandai_namco(),  humanik()};
  return all;
}

}  // namespace kp
