#pragma once
// The tempo of a synthetic piece: BPM as a piecewise-linear function of time (constant, an
// accelerando, or any map of (time, BPM) nodes), and the beat times it implies. Beat k lies where
// the integral of BPM/60 since the first beat reaches k, so beats are known exactly.
#include <string>
#include <vector>

namespace kp::synth {

struct TempoNode {
  double time_s = 0.0;
  double bpm = 0.0;
};

class TempoMap {
public:
  TempoMap() = default;
  // Nodes sorted by time; BPM is held constant before the first and after the last node.
  // Throws std::invalid_argument for no nodes, unsorted times or a BPM outside (1, 1000).
  explicit TempoMap(std::vector<TempoNode> nodes);
  static TempoMap constant(double bpm);
  // BPM changes linearly from `from_bpm` at start_s to `to_bpm` at end_s.
  static TempoMap ramp(double from_bpm, double to_bpm, double start_s, double end_s);
  // "0:90,20:110,40:120" (time_s:bpm pairs). Throws std::invalid_argument naming what is wrong.
  static TempoMap parse(const std::string& text);

  const std::vector<TempoNode>& nodes() const { return nodes_; }
  bool is_constant() const;
  double bpm_at(double time_s) const;

  // Beats elapsed between `from_s` and `to_s` (to_s >= from_s): the integral of BPM/60.
  double beats_between(double from_s, double to_s) const;
  // The time at which `beats` beats have elapsed since from_s (beats >= 0).
  double time_after_beats(double from_s, double beats) const;
  // Beat times starting at first_beat_s, every whole beat, up to and including last_s.
  std::vector<double> beat_times(double first_beat_s, double last_s) const;

private:
  std::vector<TempoNode> nodes_;
};

}  // namespace kp::synth
