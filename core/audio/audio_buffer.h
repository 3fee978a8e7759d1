#pragma once
// Decoded audio: the mono mix the analysis works on.
#include <cstddef>
#include <vector>

namespace kp {

struct AudioBuffer {
  double sample_rate = 0.0;    // Hz
  int source_channels = 0;     // channels in the file before the mono mix
  std::vector<float> samples;  // mono mix, nominally in [-1, 1]

  std::size_t frame_count() const { return samples.size(); }
  double duration_s() const { return sample_rate > 0 ? double(samples.size()) / sample_rate : 0.0; }
};

}  // namespace kp
