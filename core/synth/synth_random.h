#pragma once
// A small deterministic random source for the synthesizer. The standard library's distributions
// are implementation-defined (libstdc++ and libc++ give different numbers for one seed), so a
// performance generated from a seed must not depend on them: this is xoshiro256** seeded through
// splitmix64 (Blackman & Vigna, https://prng.di.unimi.it/), with our own uniform and normal draws.
#include <cmath>
#include <cstdint>
#include <numbers>

namespace kp::synth {

class RandomSource {
public:
  explicit RandomSource(uint64_t seed) {
    uint64_t x = seed;
    for (uint64_t& word : state_) word = splitmix64(x);
  }

  // An independent stream for one purpose (music, choreography, noise...), so that changing one
  // control (say the marker noise) leaves everything else of the same seed unchanged.
  static RandomSource stream(uint64_t seed, uint64_t purpose) {
    uint64_t x = seed ^ (purpose * 0x9E3779B97F4A7C15ull);
    return RandomSource(splitmix64(x));
  }

  uint64_t next() {
    const uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) {  // inclusive
    return lo + int(uniform() * double(hi - lo + 1));
  }
  bool chance(double p) { return uniform() < p; }
  double sign() { return chance(0.5) ? 1.0 : -1.0; }

  double normal() {  // Box-Muller; the second value is not cached, to keep the state simple
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  // Normal with standard deviation sigma, truncated to +-limit * sigma (a dancer's timing error
  // is bounded; a 4-sigma outlier would make a truth file that no rule could meet).
  double normal(double sigma, double limit) {
    if (sigma <= 0.0) return 0.0;
    for (;;) {
      const double z = normal();
      if (std::abs(z) <= limit) return z * sigma;
    }
  }

private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static uint64_t splitmix64(uint64_t& x) {
    uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  uint64_t state_[4];
};

}  // namespace kp::synth
