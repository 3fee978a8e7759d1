#include "synth/performance_synth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "synth/continuous_dance.h"
#include "synth/rubato.h"
#include "synth/skeleton_rig.h"
#include "synth/synth_random.h"

namespace kp::synth {
namespace {

// Independent random streams, one per purpose (see RandomSource::stream).
enum Stream : uint64_t {
  kMusicStream = 1,
  kDanceStream = 2,
  kNoiseStream = 3,
  kGapStream = 4,
  kTimingStream = 5,
  kSecondNoiseStream = 6,  // the second dancer's capture has noise and gaps of its own
  kSecondGapStream = 7,
  kRubatoStream = 8
};

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

double com_speed(const Choreography& dance, const SkeletonRig& rig, const DancerClock& clock,
                 double t) {
  constexpr double h = 0.004;
  const auto com = [&](double at) {
    return rig.centre_of_mass(rig.solve(dance.pose_at(clock.choreography_time(at))));
  };
  return (com(t + h) - com(t - h)).norm() / (2 * h);
}

}  // namespace

void validate(const SynthSettings& s) {
  require(s.duration_s >= 2.0 && s.duration_s <= 1200.0, "duration must lie between 2 and 1200 s");
  require(s.bpm >= 30.0 && s.bpm <= 300.0, "BPM must lie between 30 and 300");
  require(!s.accelerate_to_bpm || (*s.accelerate_to_bpm >= 30.0 && *s.accelerate_to_bpm <= 300.0),
          "the accelerando's final BPM must lie between 30 and 300");
  require(s.fps >= 10.0 && s.fps <= 1000.0, "frame rate must lie between 10 and 1000 fps");
  require(s.sample_rate >= 8000.0 && s.sample_rate <= 192000.0,
          "sample rate must lie between 8000 and 192000 Hz");
  // Bounded memory: about 1.2 kB a motion frame and 20 bytes an audio sample while generating.
  require(s.duration_s * s.fps <= 360000.0, "duration x frame rate must stay within 360000 frames");
  require(s.duration_s * s.sample_rate <= 60e6,
          "duration x sample rate must stay within 60 million samples");
  require(s.intro_s >= 0.0 && s.intro_s < s.duration_s - 1.0,
          "the intro must be at least 0 s and end a second before the performance does");
  require(s.offbeat_level >= 0.0 && s.offbeat_level <= 2.0,
          "off-beat level must lie between 0 and 2");
  require(s.noise_mm >= 0.0 && s.noise_mm <= 50.0, "marker noise must lie between 0 and 50 mm");
  require(s.gaps >= 0 && s.gaps <= 100000, "gap count must lie between 0 and 100000");
  require(s.gap_min_s > 0.0 && s.gap_max_s >= s.gap_min_s && s.gap_max_s <= s.duration_s / 2,
          "gap lengths need 0 < min <= max <= half the duration");
  require(std::abs(s.offset_s) <= 60.0, "clock offset must lie within +-60 s");
  require(std::abs(s.drift_ppm) <= 10000.0, "clock drift must lie within +-10000 ppm");
  require(s.dance.jitter_s >= 0.0 && s.dance.jitter_s <= 0.2,
          "timing jitter must lie between 0 and 0.2 s");
  require(s.dance.sloppy_probability >= 0.0 && s.dance.sloppy_probability <= 1.0,
          "sloppy-stop probability must lie between 0 and 1");
  require(s.dance.decoys >= -1 && s.dance.decoys <= 10000,
          "decoy count must be -1 (auto) or 0..10000");
  require(s.dance.hold_max_s >= 0.0 && s.dance.hold_max_s <= 1.0,
          "hold must lie between 0 and 1 s");
  require(s.dance.pause_probability >= 0.0 && s.dance.pause_probability <= 1.0,
          "pause probability must lie between 0 and 1");
  require(s.dance.phrase_min_beats >= 1 && s.dance.phrase_max_beats >= s.dance.phrase_min_beats &&
              s.dance.phrase_max_beats <= 16,
          "beats between key poses need 1 <= min <= max <= 16");
  if (s.phrases)
    require(s.phrases->phrase_count >= 1 && s.phrases->phrase_count <= 26 &&
                s.phrases->moves_min >= 1 && s.phrases->moves_max >= s.phrases->moves_min &&
                s.phrases->moves_max <= 8 && s.phrases->mirror_probability >= 0.0 &&
                s.phrases->mirror_probability <= 1.0,
            "phrases need 1..26 phrases of 1 <= min <= max <= 8 movements and a mirror "
            "probability between 0 and 1");
  if (s.second_dancer) {
    const BodyProportions& b = s.second_dancer->body;
    for (double scale : {b.legs, b.arms, b.torso})
      require(scale >= 0.7 && scale <= 1.4, "the second dancer's proportions must lie in 0.7..1.4");
    require(s.second_dancer->timing_error_s >= 0.0 && s.second_dancer->timing_error_s <= 0.1,
            "the second dancer's timing error must lie between 0 and 0.1 s");
  }
  require(s.beats_per_bar >= 2 && s.beats_per_bar <= 4, "beats per bar must be 2, 3 or 4");
  require(s.subdivision == 2 || s.subdivision == 3, "notes per beat must be 2 or 3");
  require(s.swing >= 0.5 && s.swing <= 0.75, "swing must lie between 0.5 (straight) and 0.75");
  require(s.syncopation >= 0.0 && s.syncopation <= 1.0, "syncopation must lie between 0 and 1");
  require(s.rubato >= 0.0 && s.rubato <= 0.3, "rubato must lie between 0 and 0.3");
  require(s.dance.stop_every_beats >= 2 && s.dance.stop_every_beats <= 64,
          "beats between stops must lie between 2 and 64");
  require(s.dance.bounce_m >= 0.0 && s.dance.bounce_m <= 0.1,
          "bounce must lie between 0 and 0.1 m");
  require(s.dance.dip_min > 0.0 && s.dance.dip_max >= s.dance.dip_min && s.dance.dip_max <= 1.0,
          "the speed at a boundary needs 0 < min <= max <= 1");
  tempo_map_of(s);  // throws for a malformed map
}

TempoMap tempo_map_of(const SynthSettings& s) {
  if (!s.tempo_map.empty()) return TempoMap::parse(s.tempo_map);
  if (s.accelerate_to_bpm)
    return TempoMap::ramp(s.bpm, *s.accelerate_to_bpm, s.intro_s, s.duration_s);
  return TempoMap::constant(s.bpm);
}

Performance synthesize_performance(const SynthSettings& settings) {
  validate(settings);
  Performance p;
  p.settings = settings;
  p.tempo = tempo_map_of(settings);
  // The music ends on a beat half a second before the end, so that every beat has music.
  p.beats_audio_s = p.tempo.beat_times(settings.intro_s, settings.duration_s - 0.5);
  if (settings.rubato > 0.0) {
    RandomSource rubato_random = RandomSource::stream(settings.seed, kRubatoStream);
    p.beats_audio_s = apply_rubato(p.beats_audio_s, settings.rubato, 4 * settings.beats_per_bar,
                                   settings.duration_s - 0.5, rubato_random);
  }
  for (double b : p.beats_audio_s) p.beats_s.push_back(p.motion_time(b));

  // The dance is planned first (its random stream is its own, so the order changes nothing), so
  // that the music can accent its key poses.
  const SkeletonRig planned_rig;  // the choreography is planned for the default body
  RandomSource dance_random = RandomSource::stream(settings.seed, kDanceStream);
  if (settings.phrases)
    p.dance = plan_phrase_choreography(p.beats_audio_s, settings.dance, *settings.phrases,
                                       planned_rig, dance_random, p.primitives);
  else if (settings.dance.continuous)
    p.dance = plan_continuous_dance(p.beats_audio_s, settings.duration_s, settings.dance,
                                    planned_rig, dance_random);
  else
    p.dance = plan_choreography(p.beats_audio_s, settings.duration_s, settings.dance, planned_rig,
                                dance_random);
  const SkeletonRig rig =
      settings.second_dancer ? SkeletonRig(settings.second_dancer->body) : SkeletonRig();
  DancerClock clock;
  if (settings.second_dancer) {
    p.dance = retarget_choreography(p.dance, planned_rig, rig);
    RandomSource timing = RandomSource::stream(settings.seed, kTimingStream);
    p.timing_errors_s =
        key_pose_timing_errors(p.dance.key_poses.size(), *settings.second_dancer, timing);
    std::vector<double> times;
    for (const TruthKeyPose& k : p.dance.key_poses) times.push_back(k.time_s);
    clock = DancerClock(times, p.timing_errors_s, p.beats_audio_s);
    for (std::size_t k = 0; k < p.dance.key_poses.size(); ++k)
      for (double& t : p.dance.key_poses[k].part_times_s) t += p.timing_errors_s[k];
  }

  RandomSource music_random = RandomSource::stream(settings.seed, kMusicStream);
  MusicSettings music;
  music.sample_rate = settings.sample_rate;
  music.drums = settings.drums;
  music.offbeat_notes = settings.offbeat_notes;
  music.offbeat_level = settings.offbeat_level;
  music.intro = settings.intro;
  music.style = settings.style;
  music.beats_per_bar = settings.beats_per_bar;
  music.subdivision = settings.subdivision;
  music.swing = settings.swing;
  music.syncopation = settings.syncopation;
  if (settings.accent_key_poses)
    for (const TruthKeyPose& k : p.dance.key_poses) music.accents.push_back(k.time_s);
  p.music = synthesize_music(p.beats_audio_s, settings.duration_s, music, music_random, &p.score,
                             settings.stereo ? &p.music_stereo : nullptr);
  if (settings.stereo) p.music.source_channels = 2;

  const int frames = int(std::lround(settings.duration_s * settings.fps));
  const auto& marker_names = SkeletonRig::marker_names();
  const auto& joint_names = SkeletonRig::joint_names();
  MotionClip& m = p.markers;
  m.frame_rate = settings.fps;
  m.frame_count = frames;
  m.point_names.assign(marker_names.begin(), marker_names.end());
  m.xyz.resize(std::size_t(frames) * kPlugInGaitMarkerCount * 3);
  MotionClip& j = p.joints;
  j.frame_rate = settings.fps;
  j.frame_count = frames;
  j.point_names.assign(joint_names.begin(), joint_names.end());
  for (int k = 0; k < kRigJointCount; ++k) j.parent.push_back(rig.parent(RigJoint(k)));
  j.xyz.resize(std::size_t(frames) * kRigJointCount * 3);
  p.bvh = rig.bvh_hierarchy(settings.fps);
  p.bvh.values.reserve(std::size_t(frames) * (3 + 3 * kRigJointCount));
  for (int f = 0; f < frames; ++f) {
    const double t_audio = p.audio_time(f / settings.fps);
    const RigPose pose = p.dance.pose_at(clock.choreography_time(t_audio));
    const RigFrame frame = rig.solve(pose);
    rig.place_markers(frame, pose, &m.xyz[std::size_t(f) * kPlugInGaitMarkerCount * 3]);
    for (int k = 0; k < kRigJointCount; ++k)
      for (int a = 0; a < 3; ++a)
        j.xyz[(std::size_t(f) * kRigJointCount + k) * 3 + a] = float(frame.position[k][a]);
    rig.append_bvh_frame(frame, p.bvh);
  }

  if (settings.noise_mm > 0.0) {
    RandomSource noise = RandomSource::stream(
        settings.seed, settings.second_dancer ? kSecondNoiseStream : kNoiseStream);
    const double sigma = settings.noise_mm / 1000.0;
    for (float& v : m.xyz) v += float(noise.normal() * sigma);
  }
  RandomSource gap_random =
      RandomSource::stream(settings.seed, settings.second_dancer ? kSecondGapStream : kGapStream);
  for (int g = 0; g < settings.gaps && frames > 0; ++g) {
    TruthGap gap;
    const int marker = gap_random.integer(0, kPlugInGaitMarkerCount - 1);
    const double length = gap_random.uniform(settings.gap_min_s, settings.gap_max_s);
    const double start = gap_random.uniform(0.0, std::max(0.0, settings.duration_s - length));
    gap.marker = marker_names[std::size_t(marker)];
    gap.first_frame = std::min(frames - 1, int(std::lround(start * settings.fps)));
    gap.frame_count =
        std::clamp(int(std::lround(length * settings.fps)), 1, frames - gap.first_frame);
    gap.start_s = gap.first_frame / settings.fps;
    gap.end_s = (gap.first_frame + gap.frame_count) / settings.fps;
    for (int f = gap.first_frame; f < gap.first_frame + gap.frame_count; ++f)
      for (int a = 0; a < 3; ++a)
        m.xyz[(std::size_t(f) * kPlugInGaitMarkerCount + marker) * 3 + a] =
            std::numeric_limits<float>::quiet_NaN();
    p.gaps.push_back(gap);
  }
  for (const TruthKeyPose& k : p.dance.key_poses)
    p.key_pose_com_speed.push_back(com_speed(p.dance, rig, clock, k.time_s));
  for (const TruthDecoy& d : p.dance.decoys)
    p.decoy_com_speed.push_back(com_speed(p.dance, rig, clock, d.time_s));
  return p;
}

}  // namespace kp::synth
