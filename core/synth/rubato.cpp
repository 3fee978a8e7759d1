#include "synth/rubato.h"

#include <cmath>
#include <numbers>

namespace kp::synth {

std::vector<double> apply_rubato(const std::vector<double>& beats, double amount, int phrase_beats,
                                 double last_s, RandomSource& random) {
  if (beats.size() < 2 || !(amount > 0.0)) return beats;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const double p1 = random.uniform(7.0, 13.0), p2 = random.uniform(3.0, 5.0);
  const double f1 = random.uniform(0.0, kTwoPi), f2 = random.uniform(0.0, kTwoPi);
  std::vector<double> out{beats.front()};
  const int phrase = phrase_beats > 1 ? phrase_beats : 8;
  for (std::size_t i = 1; i < beats.size(); ++i) {
    const double t = beats[i - 1];
    const double wave =
        0.75 * std::sin(kTwoPi * t / p1 + f1) + 0.35 * std::sin(kTwoPi * t / p2 + f2);
    double stretch = std::exp(amount * wave);
    const int in_phrase = int(i % std::size_t(phrase));
    if (in_phrase == 0 || in_phrase == phrase - 1) stretch *= 1.0 + 1.5 * amount;
    const double next = out.back() + (beats[i] - beats[i - 1]) * stretch;
    if (next > last_s) break;
    out.push_back(next);
  }
  return out;
}

}  // namespace kp::synth
