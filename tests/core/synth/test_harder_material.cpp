// The harder material (synth/styled_music.h, synth/rubato.h, synth/continuous_dance.h) and the
// frozen sets built from it (synth/harder_sets.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "synth/harder_sets.h"
#include "synth/performance_synth.h"
#include "synth/styled_music.h"

namespace kp::synth {
namespace {

SynthSettings small(uint64_t seed) {
  SynthSettings s;
  s.seed = seed;
  s.duration_s = 16.0;
  s.fps = 100.0;
  s.sample_rate = 22050.0;
  return s;
}

// The loudest sample within 30 ms after t, relative to the mix's peak.
double level_after(const AudioBuffer& a, double t) {
  const std::size_t i0 = std::size_t(t * a.sample_rate);
  float peak = 0.0f, all = 0.0f;
  for (float v : a.samples) all = std::max(all, std::abs(v));
  for (std::size_t i = i0; i < std::min(a.samples.size(), i0 + std::size_t(0.03 * a.sample_rate));
       ++i)
    peak = std::max(peak, std::abs(a.samples[i]));
  return peak / all;
}

TEST(StyledMusic, DefaultSettingsKeepTheOriginalScore) {
  EXPECT_FALSE(uses_styled_score(MusicSettings{}));
  MusicSettings waltz;
  waltz.beats_per_bar = 3;
  EXPECT_TRUE(uses_styled_score(waltz));
}

TEST(StyledMusic, SwingPutsTheOffBeatsLateInTheBeat) {
  SynthSettings s = small(5);
  s.swing = 2.0 / 3.0;
  const Performance p = synthesize_performance(s);
  ASSERT_GT(p.score.offbeat_onsets_s.size(), 10u);
  for (std::size_t i = 0; i + 1 < p.beats_audio_s.size() && i < p.score.offbeat_onsets_s.size();
       ++i) {
    const double b = p.beats_audio_s[i], period = p.beats_audio_s[i + 1] - b;
    EXPECT_NEAR((p.score.offbeat_onsets_s[i] - b) / period, 2.0 / 3.0, 1e-3);
  }
}

TEST(StyledMusic, CompoundTimeHasThreeNotesToTheBeatAndBarsOfTwo) {
  SynthSettings s = small(6);
  s.beats_per_bar = 2;
  s.subdivision = 3;
  s.drums = false;
  s.bpm = 70;
  const Performance p = synthesize_performance(s);
  EXPECT_EQ(p.score.offbeat_onsets_s.size(), 2 * (p.beats_audio_s.size() - 1));
}

TEST(StyledMusic, LoudOffBeatsAreLouderThanTheBeats) {
  SynthSettings s = small(7);
  s.offbeat_level = 2.0;
  s.drums = false;
  s.beats_per_bar = 2;  // the styled score
  const Performance p = synthesize_performance(s);
  double on = 0, off = 0;
  for (double b : p.beats_audio_s) on += level_after(p.music, b);
  for (double o : p.score.offbeat_onsets_s) off += level_after(p.music, o);
  EXPECT_GT(off / double(p.score.offbeat_onsets_s.size()),
            1.2 * on / double(p.beats_audio_s.size()));
}

TEST(StyledMusic, SyncopationLeavesSomeWeakBeatsWithoutANote) {
  SynthSettings s = small(8);
  s.syncopation = 0.5;
  s.drums = false;
  s.offbeat_notes = false;
  const Performance p = synthesize_performance(s);
  const std::set<double> notes(p.score.note_onsets_s.begin(), p.score.note_onsets_s.end());
  int silent_beats = 0;
  for (double b : p.beats_audio_s) silent_beats += notes.count(b) == 0;
  EXPECT_GT(silent_beats, 2);
  EXPECT_GT(p.score.note_onsets_s.size(), p.beats_audio_s.size() - 2);  // moved, not dropped
}

TEST(Rubato, BeatsWanderAroundTheTempoAndStayInOrder) {
  SynthSettings s = small(9);
  s.rubato = 0.1;
  s.bpm = 100;
  const Performance p = synthesize_performance(s);
  double lo = 1e9, hi = 0;
  for (std::size_t i = 1; i < p.beats_audio_s.size(); ++i) {
    const double d = p.beats_audio_s[i] - p.beats_audio_s[i - 1];
    ASSERT_GT(d, 0.0);
    lo = std::min(lo, d), hi = std::max(hi, d);
  }
  EXPECT_LT(lo, 0.6 * 0.97);
  EXPECT_GT(hi, 0.6 * 1.08);
  EXPECT_LE(p.beats_audio_s.back(), s.duration_s - 0.5);
}

TEST(HarderSets, FrozenListsCoverEveryKindAndDifferFromTheMeasurementSet) {
  const auto music = harder_music_set(16);
  ASSERT_EQ(music.size(), 16u);
  EXPECT_EQ(music.front().seed, kHarderMusicHeldOutSeed);
  std::set<std::string> kinds;
  for (int i = 0; i < 16; ++i) kinds.insert(harder_music_kind(i));
  EXPECT_EQ(kinds.size(), 8u);
  int waltz = 0, compound = 0, folk = 0, rubato = 0, loud = 0, no_drums = 0;
  for (const auto& s : music) {
    EXPECT_NO_THROW(validate(s));
    waltz += s.beats_per_bar == 3;
    compound += s.subdivision == 3;
    folk += s.style == MusicStyle::FolkVoice;
    rubato += s.rubato > 0;
    loud += s.offbeat_level > 1.0;
    no_drums += !s.drums;
  }
  EXPECT_EQ(waltz, 2);
  EXPECT_EQ(compound, 2);
  EXPECT_EQ(folk, 4);
  EXPECT_EQ(rubato, 2);
  EXPECT_EQ(loud, 4);
  EXPECT_GE(no_drums, 8);
  const auto dancers = continuous_dance_set(8);
  for (const auto& s : dancers) {
    EXPECT_TRUE(s.dance.continuous);
    EXPECT_NO_THROW(validate(s));
  }
  EXPECT_EQ(dancers.front().seed, kContinuousHeldOutSeed);
}

}  // namespace
}  // namespace kp::synth
