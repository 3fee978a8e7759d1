// The benchmarks' held-out sets depend on every existing seed and setting generating exactly what
// it did when they were measured: a fingerprint (FNV-1a over the music samples, the markers, the
// BVH values, the beats and the key poses) of a few performances of the original generator. A
// new option that changed them would fail here; the expected values come from the generator
// before the harder material (synth/styled_music.h, synth/continuous_dance.h, synth/rubato.h)
// was added.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "synth/performance_synth.h"
#include "synth/synthetic_set.h"

namespace kp::synth {
namespace {

struct Fnv {
  uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  }
  template <typename T>
  void all(const std::vector<T>& v) {
    bytes(v.data(), v.size() * sizeof(T));
  }
};

uint64_t fingerprint(const SynthSettings& s) {
  const Performance p = synthesize_performance(s);
  Fnv f;
  f.all(p.music.samples);
  f.all(p.markers.xyz);
  f.all(p.bvh.values);
  f.all(p.beats_s);
  for (const TruthKeyPose& k : p.dance.key_poses) {
    f.bytes(&k.time_s, sizeof k.time_s);
    f.all(k.part_times_s);
  }
  return f.h;
}

TEST(FrozenGenerator, OriginalSettingsGiveTheSamePerformancesAsBefore) {
  SynthSettings plain;
  plain.duration_s = 8.0;
  plain.fps = 100.0;
  plain.sample_rate = 22050.0;
  EXPECT_EQ(fingerprint(plain), 10696466752084224462ull) << "default settings, seed 1, 8 s";
  const std::vector<SynthSettings> set = measurement_set(4, kMeasurementFirstSeed, 8.0);
  const uint64_t expected[4] = {8344547935756791772ull, 1591858032451295949ull,
                                1980181254782407946ull, 9826265307447274676ull};
  for (std::size_t i = 0; i < set.size(); ++i)
    EXPECT_EQ(fingerprint(set[i]), expected[i]) << "measurement set, seed " << set[i].seed;
}

}  // namespace
}  // namespace kp::synth
