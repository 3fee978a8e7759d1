#pragma once
// Zero-phase Butterworth low-pass filtering: the filter runs forward then backward, so phase
// cancels and a stop stays where it was (a causal 6 Hz filter delays motion by 40-70 ms, as much
// as the method's whole snap window; docs/method.md, "Motion: speeds").
#include <vector>

namespace kp {

// Second-order sections of a digital Butterworth low-pass (bilinear transform with pre-warping).
struct ButterworthLowpass {
  struct Section {
    double b0, b1, b2, a1, a2;  // a0 = 1
  };
  std::vector<Section> sections;
  int settle_samples = 0;  // ~ length of the impulse response: how far the ends are extended

  // order 1..8 per pass; cutoff_hz must be inside (0, sample_rate / 2).
  ButterworthLowpass(int order, double cutoff_hz, double sample_rate_hz);

  // Filters n samples spaced `stride` floats apart, in place, forward and backward. The ends are
  // extended by odd reflection (as MATLAB's filtfilt does) and each pass starts in the steady
  // state of its first sample, so neither end rings.
  void filtfilt(float* data, int n, int stride, std::vector<double>& scratch) const;

  // The same for n xyz triples (contiguous), the three axes filtered together: three
  // independent recursions in one loop run about three times faster than one after another.
  void filtfilt_xyz(float* xyz, int n, std::vector<double>& scratch) const;
};

}  // namespace kp
