// Bars from the beats' accents (audio/meter.h).
#include "audio/meter.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace kp {
namespace {

// `bars` bars of the accent pattern, starting `lead` beats into it, with a little noise.
std::vector<double> accents(const std::vector<double>& pattern, int bars, int lead, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-0.08, 0.08);
  std::vector<double> a;
  for (int k = lead; k < lead + bars * int(pattern.size()); ++k)
    a.push_back(pattern[std::size_t(k) % pattern.size()] + noise(rng));
  return a;
}

TEST(Meter, FourThreeAndTwoBeatBarsWithTheirDownbeats) {
  struct Case {
    std::vector<double> pattern;
    int meter;
  };
  const Case cases[] = {{{1.0, 0.3, 0.7, 0.3}, 4}, {{1.0, 0.35, 0.35}, 3}, {{1.0, 0.3}, 2}};
  for (const Case& c : cases)
    for (int lead = 0; lead < int(c.pattern.size()); ++lead) {
      const MeterEstimate m = estimate_meter(accents(c.pattern, 12, lead, 7u + unsigned(lead)));
      EXPECT_EQ(m.meter, c.meter) << "lead " << lead;
      // The first downbeat is the first beat where the pattern starts again.
      EXPECT_EQ(m.first_downbeat, (int(c.pattern.size()) - lead) % int(c.pattern.size()))
          << "meter " << c.meter << " lead " << lead;
    }
}

TEST(Meter, TooFewBeatsOrNoAccentsSayNothingFalse) {
  EXPECT_EQ(estimate_meter({1, 0.3, 0.3, 1, 0.3}).meter, 0);
  const MeterEstimate flat = estimate_meter(std::vector<double>(32, 1.0));
  EXPECT_EQ(flat.meter, 0);
}

}  // namespace
}  // namespace kp
