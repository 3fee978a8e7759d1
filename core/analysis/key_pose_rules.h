#pragma once
// Steps 8-11 of the method (paper 4.3-4.4): snap each part's stops to the beats, the key pose
// rule, the motion primitives between key poses, and the motion-only baseline (the paper's [8]).
// This is the pipeline's last stage, re-run on every threshold change: linear passes only.
#include <string>
#include <vector>

#include "analysis/analysis_result.h"
#include "analysis/parameters.h"
#include "analysis/part_candidates.h"
#include "audio/audio_analysis.h"
#include "motion/speed_curves.h"

namespace kp {

// Sets support[i] = 1 for every beat i whose window [beat - half_window, beat + half_window]
// meets a candidate's span [start_s, end_s]. `candidates` must be sorted and disjoint. When
// `arrival` is given, also sets arrival[i] = 1 when such a span began at or after
// beat - arrival_before[i] (and after `clip_start_s`, where it was merely already still): the part
// came to rest for this beat rather than holding from before. A foot's Start never arrives.
void mark_beat_support(const std::vector<Candidate>& candidates, const std::vector<double>& beats,
                       const std::vector<double>& half_windows, std::vector<uint8_t>& support,
                       const std::vector<double>* arrival_before = nullptr,
                       std::vector<uint8_t>* arrival = nullptr, double clip_start_s = 0.0);

// Half-width of each beat's window: rule.beat_window × the beat period (paper: the global
// t_rhythm; default: the local period at that beat, so an accelerating tempo keeps its window).
std::vector<double> beat_half_windows(const BeatTrack& beats, const Parameters& parameters,
                                      const std::string& ratio_key = "rule.beat_window");

// The baseline [8]: a key pose wherever both hands and both feet are still at once (one per such
// interval, at its slowest frame). Needs no beats; blind to the CoM, hence its walking errors.
std::vector<KeyPoseDetection> baseline_keyposes(const SpeedCurves& speeds,
                                                const std::vector<Candidate>& left_hand_stills,
                                                const std::vector<Candidate>& right_hand_stills,
                                                const std::vector<uint8_t>& feet_still,
                                                const SpeedScale& scale);

// Consecutive key poses bound one motion primitive.
std::vector<Segment> segments_between(const std::vector<KeyPoseDetection>& keyposes);

// The whole rule stage: fills result.thresholds, candidates, keyposes_by_method, keyposes and
// segments from the speeds and (optionally) the beats on the motion clock.
void run_rules(const SpeedCurves& speeds, const SpeedScale& scale, const BeatTrack* beats,
               Method method, const Parameters& parameters, AnalysisResult& result);

}  // namespace kp
