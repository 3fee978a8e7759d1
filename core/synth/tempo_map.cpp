#include "synth/tempo_map.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace kp::synth {
namespace {

constexpr double kMinBpm = 1.0;
constexpr double kMaxBpm = 1000.0;

}  // namespace

TempoMap::TempoMap(std::vector<TempoNode> nodes) : nodes_(std::move(nodes)) {
  if (nodes_.empty())
    throw std::invalid_argument("a tempo map needs at least one (time, BPM) node");
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const TempoNode& n = nodes_[i];
    if (!std::isfinite(n.time_s) || !std::isfinite(n.bpm) || n.bpm <= kMinBpm || n.bpm >= kMaxBpm)
      throw std::invalid_argument("tempo map node " + std::to_string(i) +
                                  ": BPM must lie in (1, 1000)");
    if (i > 0 && n.time_s <= nodes_[i - 1].time_s)
      throw std::invalid_argument("tempo map node " + std::to_string(i) + ": times must increase");
  }
}

TempoMap TempoMap::constant(double bpm) {
  return TempoMap({{0.0, bpm}});
}

TempoMap TempoMap::ramp(double from_bpm, double to_bpm, double start_s, double end_s) {
  if (!(end_s > start_s)) return constant(from_bpm);
  return TempoMap({{start_s, from_bpm}, {end_s, to_bpm}});
}

TempoMap TempoMap::parse(const std::string& text) {
  std::vector<TempoNode> nodes;
  std::stringstream all(text);
  std::string item;
  while (std::getline(all, item, ',')) {
    const auto colon = item.find(':');
    if (colon == std::string::npos)
      throw std::invalid_argument("tempo map item '" + item + "' is not TIME:BPM");
    try {
      std::size_t used_t = 0, used_b = 0;
      const std::string t = item.substr(0, colon), b = item.substr(colon + 1);
      TempoNode n{std::stod(t, &used_t), std::stod(b, &used_b)};
      if (used_t != t.size() || used_b != b.size()) throw std::invalid_argument("trailing text");
      nodes.push_back(n);
    } catch (const std::logic_error&) {
      throw std::invalid_argument("tempo map item '" + item + "' is not TIME:BPM");
    }
  }
  return TempoMap(std::move(nodes));
}

bool TempoMap::is_constant() const {
  return std::all_of(nodes_.begin(), nodes_.end(),
                     [&](const TempoNode& n) { return n.bpm == nodes_.front().bpm; });
}

double TempoMap::bpm_at(double t) const {
  if (t <= nodes_.front().time_s) return nodes_.front().bpm;
  if (t >= nodes_.back().time_s) return nodes_.back().bpm;
  const auto it = std::upper_bound(nodes_.begin(), nodes_.end(), t,
                                   [](double v, const TempoNode& n) { return v < n.time_s; });
  const TempoNode& b = *it;
  const TempoNode& a = *(it - 1);
  return a.bpm + (b.bpm - a.bpm) * (t - a.time_s) / (b.time_s - a.time_s);
}

// The integral of a linear BPM over [t0, t1] is exact by the trapezoid rule.
double TempoMap::beats_between(double from_s, double to_s) const {
  std::vector<double> cuts{from_s};
  for (const TempoNode& n : nodes_)
    if (n.time_s > from_s && n.time_s < to_s) cuts.push_back(n.time_s);
  cuts.push_back(to_s);
  double beats = 0.0;
  for (std::size_t i = 1; i < cuts.size(); ++i)
    beats += 0.5 * (bpm_at(cuts[i - 1]) + bpm_at(cuts[i])) * (cuts[i] - cuts[i - 1]) / 60.0;
  return beats;
}

double TempoMap::time_after_beats(double from_s, double beats) const {
  double t = from_s;
  double left = beats;
  for (;;) {
    // The next node after t bounds the piece on which BPM is linear (or constant beyond the map).
    const auto it = std::upper_bound(nodes_.begin(), nodes_.end(), t,
                                     [](double v, const TempoNode& n) { return v < n.time_s; });
    const double b0 = bpm_at(t);
    if (it == nodes_.end()) return t + 60.0 * left / b0;
    const double piece_end = it->time_s;
    const double piece_beats = beats_between(t, piece_end);
    if (piece_beats >= left) {
      // Solve slope/2 u^2 + b0 u = 60 left for u >= 0, in the form that is stable at slope 0.
      const double slope = (bpm_at(piece_end) - b0) / (piece_end - t);
      const double q = 60.0 * left;
      return t + 2.0 * q / (b0 + std::sqrt(std::max(0.0, b0 * b0 + 2.0 * slope * q)));
    }
    left -= piece_beats;
    t = piece_end;
  }
}

std::vector<double> TempoMap::beat_times(double first_beat_s, double last_s) const {
  // Each beat from the first one directly, so that rounding never accumulates over a piece.
  std::vector<double> beats;
  for (double t = first_beat_s; t <= last_s + 1e-9;
       t = time_after_beats(first_beat_s, double(beats.size())))
    beats.push_back(t);
  return beats;
}

}  // namespace kp::synth
