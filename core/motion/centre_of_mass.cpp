// Centre of mass by a segment model. Mass fractions and longitudinal CoM positions (per cent of
// the segment's length from its proximal end) are de Leva's adjusted Zatsiorsky-Seluyanov values
// for men (de Leva P., "Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters",
// J. Biomech. 29(9):1223-1230, 1996, Table 4):
//   head   VERT->CERV   6.94 %  50.02 %      trunk    CERV->MIDH  43.46 %  51.38 %
//   upper arm SJC->EJC  2.71 %  57.72 %      forearm  EJC->WJC     1.62 %  45.74 %
//   hand   WJC->MET3    0.61 %  79.00 %      thigh    HJC->KJC    14.16 %  40.95 %
//   shank  KJC->LMAL    4.33 %  44.59 %      foot     HEEL->TTIP   1.37 %  44.15 %
// (the fractions sum to 100 %). Endpoints come from the landmarks: CERV = neck (else the
// shoulders' midpoint), MIDH = the hips' midpoint (else the waist); the head segment, without a
// head-top point, is centred on the head landmark (the mean of the head markers sits close to the
// head's CoM); the hand and foot run from the wrist / ankle to the hand / toe landmark and
// collapse onto their one point when the file has only one (their mass is small).
//
// Sparse fallback (no elbows or knees, e.g. a few markers): the same total mass in 6 pieces:
// head 6.94 % at the head, trunk 43.46 % at 51.38 % from the shoulders' midpoint to the waist,
// each arm 4.94 % halfway from shoulder to hand, each leg 19.86 % at 40 % from the waist to the
// foot (the thigh carries most of the leg's mass). It follows the body's translation well and its
// bending only roughly, which is what the CoM speed curve needs.
#include "motion/centre_of_mass.h"

#include <cmath>

namespace kp {

namespace {

using L = Landmark;
using V = Eigen::Vector3f;

V lerp(const V& a, const V& b, float t) {
  return a + t * (b - a);
}

V segment_model(const LandmarkTracks& body, int f) {
  auto at = [&](L l) { return body[l][std::size_t(f)]; };
  auto mid = [&](L a, L b) { return V(0.5f * (at(a) + at(b))); };
  const V neck = body.has(L::Neck) ? at(L::Neck) : mid(L::LeftShoulder, L::RightShoulder);
  const V midh =
      body.has(L::LeftHip) && body.has(L::RightHip) ? mid(L::LeftHip, L::RightHip) : at(L::Waist);
  V sum = V::Zero();
  auto add = [&](float mass_percent, const V& centre) { sum += mass_percent * centre; };
  add(6.94f, body.has(L::HeadTop) ? lerp(at(L::HeadTop), neck, 0.5002f) : at(L::Head));
  add(43.46f, lerp(neck, midh, 0.5138f));
  const struct Side {
    L shoulder, elbow, wrist, hand, hip, knee, ankle, foot, toe;
  } sides[2] = {{L::LeftShoulder, L::LeftElbow, L::LeftWrist, L::LeftHand, L::LeftHip, L::LeftKnee,
                 L::LeftAnkle, L::LeftFoot, L::LeftToe},
                {L::RightShoulder, L::RightElbow, L::RightWrist, L::RightHand, L::RightHip,
                 L::RightKnee, L::RightAnkle, L::RightFoot, L::RightToe}};
  for (const Side& s : sides) {
    const V wrist = body.has(s.wrist) ? at(s.wrist) : at(s.hand);
    const V hip = body.has(s.hip) ? at(s.hip) : at(L::Waist);
    const V ankle = body.has(s.ankle) ? at(s.ankle) : at(s.foot);
    const V toe = body.has(s.toe) ? at(s.toe) : at(s.foot);
    add(2.71f, lerp(at(s.shoulder), at(s.elbow), 0.5772f));
    add(1.62f, lerp(at(s.elbow), wrist, 0.4574f));
    add(0.61f, lerp(wrist, at(s.hand), 0.79f));
    add(14.16f, lerp(hip, at(s.knee), 0.4095f));
    add(4.33f, lerp(at(s.knee), ankle, 0.4459f));
    add(1.37f, lerp(ankle, toe, 0.4415f));
  }
  return sum / 100.0f;
}

V sparse_model(const LandmarkTracks& body, int f) {
  auto at = [&](L l) { return body[l][std::size_t(f)]; };
  const V waist = at(L::Waist);
  const V shoulders = 0.5f * (at(L::LeftShoulder) + at(L::RightShoulder));
  V sum = 6.94f * at(L::Head) + 43.46f * lerp(shoulders, waist, 0.5138f);
  sum += 4.94f * (lerp(at(L::LeftShoulder), at(L::LeftHand), 0.5f) +
                  lerp(at(L::RightShoulder), at(L::RightHand), 0.5f));
  sum += 19.86f * (lerp(waist, at(L::LeftFoot), 0.4f) + lerp(waist, at(L::RightFoot), 0.4f));
  return sum / 100.0f;
}

}  // namespace

bool has_segment_model(const BodyModel& body) {
  return body.has(L::LeftElbow) && body.has(L::RightElbow) && body.has(L::LeftKnee) &&
         body.has(L::RightKnee);
}

std::vector<Eigen::Vector3f> centre_of_mass(const LandmarkTracks& tracks) {
  std::vector<Eigen::Vector3f> com(std::size_t(tracks.frame_count), V::Constant(NAN));
  // Both models need every required landmark: a partial body has no centre of mass.
  for (int l = 0; l < kRequiredLandmarkCount; ++l)
    if (!tracks.has(L(l))) return com;
  const bool segments = tracks.has(L::LeftElbow) && tracks.has(L::RightElbow) &&
                        tracks.has(L::LeftKnee) && tracks.has(L::RightKnee);
  for (int f = 0; f < tracks.frame_count; ++f)
    com[std::size_t(f)] = segments ? segment_model(tracks, f) : sparse_model(tracks, f);
  return com;
}

std::vector<Eigen::Vector3f> centre_of_mass(const MotionClip& clip, const BodyModel& body) {
  return centre_of_mass(LandmarkTracks::from_clip(clip, body));
}

}  // namespace kp
