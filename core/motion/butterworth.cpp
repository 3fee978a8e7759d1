// Butterworth low-pass as cascaded biquads. The analogue prototype's poles sit on the unit circle
// at angles (2k + 1) pi / (2 n); each conjugate pair becomes one section with
// Q = 1 / (2 sin((2k + 1) pi / (2 n))), mapped by the bilinear transform with the cut-off
// pre-warped (K = tan(pi fc / fs)). An odd order adds one first-order section.
#include "motion/butterworth.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kp {

ButterworthLowpass::ButterworthLowpass(int order, double cutoff_hz, double sample_rate_hz) {
  if (order < 1 || order > 8 || !(cutoff_hz > 0) || !(cutoff_hz < sample_rate_hz / 2))
    throw std::invalid_argument("Butterworth: order 1-8 and 0 < cut-off < Nyquist required");
  const double k = std::tan(M_PI * cutoff_hz / sample_rate_hz);
  settle_samples = int(std::ceil(3.0 * sample_rate_hz / cutoff_hz)) + 3 * order;
  for (int i = 0; i < order / 2; ++i) {
    const double q = 1.0 / (2.0 * std::sin(M_PI * (2 * i + 1) / (2.0 * order)));
    const double norm = 1.0 / (1.0 + k / q + k * k);
    const double b0 = k * k * norm;
    sections.push_back({b0, 2 * b0, b0, 2 * (k * k - 1) * norm, (1 - k / q + k * k) * norm});
  }
  if (order % 2) {
    const double norm = 1.0 / (1.0 + k);
    sections.push_back({k * norm, k * norm, 0.0, (k - 1) * norm, 0.0});
  }
}

namespace {

// One pass over x (contiguous), transposed direct form II per section, starting steady.
void pass(const std::vector<ButterworthLowpass::Section>& sections, double* x, std::size_t n) {
  for (const auto& s : sections) {
    const double c = x[0];
    double z1 = c * (1.0 - s.b0), z2 = c * (s.b2 - s.a2);
    for (std::size_t i = 0; i < n; ++i) {
      const double in = x[i];
      const double out = s.b0 * in + z1;
      z1 = s.b1 * in - s.a1 * out + z2;
      z2 = s.b2 * in - s.a2 * out;
      x[i] = out;
    }
  }
}

// One pass over interleaved triples, forward (step +1) or backward (step -1).
void pass_xyz(const std::vector<ButterworthLowpass::Section>& sections, double* x, std::size_t n,
              bool forward) {
  for (const auto& s : sections) {
    const std::ptrdiff_t step = forward ? 3 : -3;
    double* p = forward ? x : x + (n - 1) * 3;
    double z1[3], z2[3];
    for (int a = 0; a < 3; ++a) z1[a] = p[a] * (1.0 - s.b0), z2[a] = p[a] * (s.b2 - s.a2);
    for (std::size_t i = 0; i < n; ++i, p += step) {
      for (int a = 0; a < 3; ++a) {
        const double in = p[a];
        const double out = s.b0 * in + z1[a];
        z1[a] = s.b1 * in - s.a1 * out + z2[a];
        z2[a] = s.b2 * in - s.a2 * out;
        p[a] = out;
      }
    }
  }
}

}  // namespace

void ButterworthLowpass::filtfilt_xyz(float* xyz, int n, std::vector<double>& scratch) const {
  if (n < 2) return;
  const int pad = std::min(n - 1, settle_samples);
  const std::size_t total = std::size_t(n + 2 * pad);
  scratch.resize(total * 3);
  double* x = scratch.data();
  for (int a = 0; a < 3; ++a) {
    const double first = xyz[a], last = xyz[std::size_t(n - 1) * 3 + std::size_t(a)];
    for (int i = 0; i < pad; ++i) {
      x[std::size_t(i) * 3 + std::size_t(a)] =
          2 * first - xyz[std::size_t(pad - i) * 3 + std::size_t(a)];
      x[std::size_t(pad + n + i) * 3 + std::size_t(a)] =
          2 * last - xyz[std::size_t(n - 2 - i) * 3 + std::size_t(a)];
    }
  }
  for (std::size_t i = 0; i < std::size_t(n) * 3; ++i) x[std::size_t(pad) * 3 + i] = xyz[i];
  pass_xyz(sections, x, total, true);
  pass_xyz(sections, x, total, false);
  for (std::size_t i = 0; i < std::size_t(n) * 3; ++i) xyz[i] = float(x[std::size_t(pad) * 3 + i]);
}

void ButterworthLowpass::filtfilt(float* data, int n, int stride,
                                  std::vector<double>& scratch) const {
  if (n < 2) return;
  const int pad = std::min(n - 1, settle_samples);
  const std::size_t total = std::size_t(n + 2 * pad);
  scratch.resize(total);
  double* x = scratch.data();
  const double first = data[0], last = data[std::size_t(n - 1) * std::size_t(stride)];
  for (int i = 0; i < pad; ++i) x[i] = 2 * first - data[std::size_t(pad - i) * std::size_t(stride)];
  for (int i = 0; i < n; ++i) x[pad + i] = data[std::size_t(i) * std::size_t(stride)];
  for (int i = 0; i < pad; ++i)
    x[pad + n + i] = 2 * last - data[std::size_t(n - 2 - i) * std::size_t(stride)];
  pass(sections, x, total);
  std::reverse(x, x + total);
  pass(sections, x, total);
  std::reverse(x, x + total);
  for (int i = 0; i < n; ++i) data[std::size_t(i) * std::size_t(stride)] = float(x[pad + i]);
}

}  // namespace kp
