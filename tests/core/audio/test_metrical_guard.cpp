// The metrical checks of a beat grid (audio/metrical_guard.h): the bar the beats carry and the
// off-beats do not.
#include "audio/metrical_guard.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "audio/audio_analysis.h"
#include "eval/beat_metrics.h"
#include "synth/music_synth.h"
#include "synth/synth_random.h"
#include "synth/tempo_map.h"

namespace kp {
namespace {

// `bars` bars of `pattern` with uniform noise of +-`noise`.
std::vector<double> accents(const std::vector<double>& pattern, int bars, double noise,
                            unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-noise, noise);
  std::vector<double> a;
  for (int k = 0; k < bars * int(pattern.size()); ++k)
    a.push_back(pattern[std::size_t(k) % pattern.size()] + u(rng));
  return a;
}

TEST(BarContrast, ADownbeatStandsOutAndEvenPulsesDoNot) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    // Accents of 1.0 against 0.8 (a plucked downbeat), notes varying by +-0.15.
    EXPECT_GT(bar_contrast(accents({1.0, 0.8, 0.8, 0.8}, 20, 0.15, seed)), 4.0) << seed;
    EXPECT_GT(bar_contrast(accents({1.0, 0.8, 0.8}, 20, 0.15, seed)), 4.0) << seed;
    EXPECT_LT(bar_contrast(accents({0.9}, 80, 0.15, seed)), 4.0) << seed;
  }
  EXPECT_EQ(bar_contrast({1.0, 0.5, 1.0, 0.5, 1.0, 0.5}), 0.0);  // fewer than four bars
  // A pattern repeated exactly has no spread at all: the plainest bar there is.
  EXPECT_GT(bar_contrast(accents({1.0, 0.5, 0.5}, 12, 0.0, 1)), 1e3);
  EXPECT_EQ(bar_contrast(accents({0.7}, 48, 0.0, 1)), 0.0);
}

TEST(BassPhase, BetweenOnTheBeatsOrUnclear) {
  MetricalGuardSettings s;
  s.frame_rate = 100.0;
  s.radius = 2;
  std::vector<double> beats;
  for (int k = 0; k < 20; ++k) beats.push_back(20.0 + 50.0 * k);
  const auto bass_at = [&](double on, double between) {
    std::vector<float> bass(1100, 0.0f);
    for (double b : beats) {
      bass[std::size_t(b)] = float(on);
      bass[std::size_t(b + 25)] = float(between);
    }
    return bass_phase(bass, beats, s);
  };
  EXPECT_EQ(bass_at(0.1, 1.0), BassPhase::Between);
  EXPECT_EQ(bass_at(1.0, 0.1), BassPhase::OnBeats);
  EXPECT_EQ(bass_at(1.0, 0.5), BassPhase::Unclear);  // twice: leakage, not a bass line
  EXPECT_EQ(bass_at(0.0, 0.0), BassPhase::Unclear);
}

// An onset strength curve (100 frames a second) with a pulse of `level(k)` at frame `at(k)`.
std::vector<float> pulses(int frames, const std::vector<std::pair<double, double>>& at_level) {
  std::vector<float> d(std::size_t(frames), 0.01f);
  for (const auto& [at, level] : at_level) {
    const long c = std::lround(at);
    if (c >= 0 && c < frames) d[std::size_t(c)] = float(level);
  }
  return d;
}

TEST(BarBetweenBeats, LoudEvenOffBeatsBetweenAccentedBeatsMeanTheGridIsOnTheOffBeats) {
  // 40 beats of 50 frames: notes on the beats accented 1.0/0.8 in bars of four, louder off-beat
  // chords (1.5) all alike, each note's strength varying by +-10 %.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> vary(0.9, 1.1);
  std::vector<std::pair<double, double>> notes;
  std::vector<double> beats, offbeats;
  for (int k = 0; k < 40; ++k) {
    const double b = 25.0 + 50.0 * k;
    beats.push_back(b);
    offbeats.push_back(b + 25.0);
    notes.push_back({b, (k % 4 == 0 ? 1.0 : 0.8) * vary(rng)});
    notes.push_back({b + 25.0, 1.5 * vary(rng)});
  }
  const std::vector<float> d = pulses(2100, notes);
  MetricalGuardSettings s;
  s.frame_rate = 100.0;
  s.radius = 3;
  EXPECT_TRUE(bar_between_beats(d, offbeats, s));
  EXPECT_FALSE(bar_between_beats(d, beats, s));
  // Without the downbeat's accent nothing tells the two grids apart: the grid stays.
  for (std::size_t k = 0; k < notes.size(); k += 2) notes[k].second = 0.8 * vary(rng);
  EXPECT_FALSE(bar_between_beats(pulses(2100, notes), offbeats, s));
}

// The harder music's "loud off-beats, no drums" (core/synth/harder_sets.cpp): plucked notes on
// the beats with the downbeat's accent, off-beat notes 1.5 to 2 times as loud, no bass and no
// drums. The louder pulse is the off-beat, and only the bar says which is the beat.
TEST(BarBetweenBeats, LoudOffBeatNotesWithoutDrumsAreTrackedOnTheBeat) {
  const struct {
    double bpm, offbeat_level;
    uint64_t seed;
  } cases[] = {{96.0, 1.5, 31}, {112.0, 1.75, 32}, {128.0, 2.0, 33}};
  for (const auto& c : cases) {
    const std::vector<double> beats = synth::TempoMap::constant(c.bpm).beat_times(2.0, 31.0);
    synth::MusicSettings settings;
    settings.drums = false;
    settings.offbeat_level = c.offbeat_level;
    settings.sample_rate = 22050.0;
    synth::RandomSource random(c.seed);
    const AudioBuffer audio = synth::synthesize_music(beats, 32.0, settings, random);
    const AudioAnalysis a = analyze_audio(audio, BeatTrackerParams{});
    EXPECT_GE(beat_f_measure(trim_beats(beats), trim_beats(a.beats.times_s)), 0.95)
        << c.bpm << " BPM, off-beats " << c.offbeat_level << " times as loud";
  }
}

}  // namespace
}  // namespace kp
