// Beat tracking quality on synthesized music with known beats: tempo from 70 to 140 BPM, tempo
// changes, strong off-beat notes, intros and breaks of silence; the madmom sample (real audio,
// CC BY-NC-SA 4.0, see shared/data/beat_audio/madmom_sample/SOURCE.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "audio/audio_analysis.h"
#include "audio/audio_file.h"
#include "eval/beat_metrics.h"
#include "synthetic_music.h"

#include "shared_data.h"

namespace {

using kp::BeatTrackerParams;
using kp::testing::PieceSpec;

PieceSpec piece_spec(double rate, double bpm0, double bpm1, bool drums, double offbeat,
                     double intro, int seed) {
  return kp::testing::piece_spec(rate, bpm0, bpm1, drums, offbeat, intro, std::uint32_t(seed),
                                 30.0);
}

// Untrimmed F-measure (+-70 ms): the start of the piece counts too.
double f_measure(const kp::testing::Piece& piece, const kp::BeatTrack& beats) {
  return kp::beat_f_measure(piece.beats, beats.times_s);
}

TEST(BeatTracking, ConstantTempoFrom70To140BpmWithoutOctaveErrors) {
  int seed = 1;
  for (double bpm : {70.0, 84.0, 97.0, 111.0, 126.0, 140.0}) {
    for (bool drums : {false, true}) {
      const auto piece =
          kp::testing::make_piece(piece_spec(44100, bpm, bpm, drums, 0.0, 0.0, seed++));
      const kp::AudioAnalysis a = kp::analyze_audio(piece.audio, {});
      EXPECT_GE(f_measure(piece, a.beats), 0.97) << bpm << " BPM, drums " << drums;
      EXPECT_NEAR(a.beats.bpm, bpm, 0.01 * bpm) << bpm << " BPM, drums " << drums;
    }
  }
}

TEST(BeatTracking, PaperModeFindsTheConstantTempo) {
  for (double bpm : {85.0, 104.0, 132.0}) {
    const auto piece =
        kp::testing::make_piece(piece_spec(32000, bpm, bpm, true, 0.0, 0.0, int(bpm)));
    BeatTrackerParams p;
    p.mode = BeatTrackerParams::Mode::Paper;
    const kp::AudioAnalysis a = kp::analyze_audio(piece.audio, p);
    EXPECT_NEAR(a.beats.bpm, bpm, 0.01 * bpm);
    EXPECT_GE(f_measure(piece, a.beats), 0.9) << bpm;
    for (double period : a.beats.local_period_s) EXPECT_DOUBLE_EQ(period, a.beats.period_s);
  }
}

TEST(BeatTracking, FollowsAccelerandoAndRitardandoWherePaperModeCannot) {
  struct Case {
    double rate, bpm0, bpm1;
    bool drums;
  };
  for (const Case& c : {Case{22050, 80, 125, true}, Case{32000, 90, 135, false},
                        Case{48000, 130, 95, true}, Case{44100, 75, 110, false}}) {
    const auto piece =
        kp::testing::make_piece(piece_spec(c.rate, c.bpm0, c.bpm1, c.drums, 0.0, 0.0, 5));
    const kp::AudioAnalysis a = kp::analyze_audio(piece.audio, {});
    EXPECT_GE(f_measure(piece, a.beats), 0.95) << c.bpm0 << " -> " << c.bpm1;
    ASSERT_GT(a.beats.local_period_s.size(), 10u);
    // The local period follows the tempo: near 60/bpm0 at the start, 60/bpm1 at the end.
    EXPECT_NEAR(a.beats.local_period_s[2], 60.0 / c.bpm0, 0.05 * 60.0 / c.bpm0);
    EXPECT_NEAR(a.beats.local_period_s[a.beats.local_period_s.size() - 3], 60.0 / c.bpm1,
                0.05 * 60.0 / c.bpm1);
    BeatTrackerParams paper;
    paper.mode = BeatTrackerParams::Mode::Paper;
    EXPECT_LT(f_measure(piece, kp::analyze_audio(piece.audio, paper).beats), 0.8)
        << "the constant-tempo method should fail here; if not, the test piece is too easy";
  }
}

TEST(BeatTracking, StrongOffBeatNotesDoNotPullTheBeatOffTheBeat) {
  // Off-beat chords as loud as, then twice and three times as loud as the beat's notes, no
  // drums: only the bass marks the beat.
  for (double gain : {1.0, 2.0, 3.0}) {
    for (double rate : {22050.0, 48000.0}) {
      const auto piece = kp::testing::make_piece(piece_spec(rate, 100, 100, false, gain, 0.0, 9));
      const kp::AudioAnalysis a = kp::analyze_audio(piece.audio, {});
      EXPECT_GE(f_measure(piece, a.beats), 0.95) << "off-beat gain " << gain << " at " << rate;
      EXPECT_NEAR(a.beats.bpm, 100.0, 1.0);
    }
  }
}

TEST(BeatTracking, WeakOffBeatsDoNotDoubleTheTempo) {
  // 75 BPM with off-beat notes: 150 BPM is a pulse too, but every other one is weak.
  const auto piece = kp::testing::make_piece(piece_spec(48000, 75, 75, false, 0.8, 0.0, 12));
  const kp::AudioAnalysis a = kp::analyze_audio(piece.audio, {});
  EXPECT_NEAR(a.beats.bpm, 75.0, 0.75);
  EXPECT_GE(f_measure(piece, a.beats), 0.95);
}

TEST(BeatTracking, NoBeatsInAnIntroOrABreakOfSilence) {
  auto spec = piece_spec(44100, 118, 118, true, 0.5, 7.0, 21);
  spec.duration_s = 40.0;
  auto piece = kp::testing::make_piece(spec);
  // A 6-second break: silence from 20 to 26 s (the notes ringing into it are cut).
  const double gap0 = 20.0, gap1 = 26.0;
  for (std::size_t i = std::size_t(gap0 * 44100); i < std::size_t(gap1 * 44100); ++i)
    piece.audio.samples[i] = 0.0f;
  std::vector<double> truth;
  for (double b : piece.beats)
    if (b < gap0 || b >= gap1) truth.push_back(b);
  piece.beats = truth;
  const kp::AudioAnalysis a = kp::analyze_audio(piece.audio, {});
  ASSERT_FALSE(a.beats.times_s.empty());
  EXPECT_GT(a.beats.times_s.front(), 7.0 - 0.02) << "a beat in the intro";
  for (double t : a.beats.times_s)
    EXPECT_FALSE(t > gap0 + 0.1 && t < gap1 - 0.02) << "a beat in the break at " << t;
  EXPECT_GE(f_measure(piece, a.beats), 0.95);
  for (double c : a.beats.confidence) {
    EXPECT_GE(c, 0.0);
    EXPECT_LE(c, 1.0);
  }
}

// Music for 12 s, then 28 s of silence (a rehearsal recording that runs on): the beats of the
// music are all found, and none in the silence. A typical beat's onset used to be the median
// over the whole grid, which was nothing once most of the grid lay in the silence.
TEST(BeatTracking, MusicFollowedByALongSilenceKeepsItsBeats) {
  auto spec = piece_spec(22050, 110, 110, true, 0.5, 1.0, 43);
  spec.duration_s = 40.0;
  auto piece = kp::testing::make_piece(spec);
  const double end = 12.0;
  for (std::size_t i = std::size_t(end * 22050); i < piece.audio.samples.size(); ++i)
    piece.audio.samples[i] = 0.0f;
  std::vector<double> truth;
  for (double b : piece.beats)
    if (b < end) truth.push_back(b);
  piece.beats = truth;
  const kp::AudioAnalysis a = kp::analyze_audio(piece.audio, {});
  EXPECT_GE(f_measure(piece, a.beats), 0.95);
  for (double t : a.beats.times_s) EXPECT_LT(t, end + 0.1) << "a beat in the silence";
}

// A beat the master marked (a tap, with its tempo) decides the phase, whatever the bass and the
// onsets say: here they tap the off-beats of music whose bass and kick are on the beat, and the
// beats are then the off-beats all along.
TEST(BeatTracking, AMarkedBeatDecidesThePhaseEvenOnAnOffBeat) {
  const auto piece = kp::testing::make_piece(piece_spec(22050, 100, 100, true, 0.5, 1.0, 41));
  std::vector<double> offbeats;
  for (std::size_t k = 0; k + 1 < piece.beats.size(); ++k)
    offbeats.push_back(0.5 * (piece.beats[k] + piece.beats[k + 1]));
  BeatTrackerParams params;
  params.prior_bpm = 100.0;
  params.prior_beat_s = offbeats[10];
  const kp::AudioAnalysis tapped = kp::analyze_audio(piece.audio, params);
  EXPECT_GE(kp::beat_f_measure(offbeats, tapped.beats.times_s), 0.95);
  // Marked on a beat, the same music keeps its beats.
  params.prior_beat_s = piece.beats[10];
  EXPECT_GE(f_measure(piece, kp::analyze_audio(piece.audio, params).beats), 0.95);
}

TEST(BeatTracking, WorksAt8And192kHz) {
  // A 1024-sample window is 128 ms at 8 kHz and 5.3 ms at 192 kHz; the beats stay on time.
  for (double rate : {8000.0, 192000.0}) {
    const auto piece =
        kp::testing::make_piece(kp::testing::piece_spec(rate, 104, 104, true, 0.5, 2.0, 5, 20.0));
    const kp::AudioAnalysis a = kp::analyze_audio(piece.audio, {});
    EXPECT_GE(f_measure(piece, a.beats), 0.97) << rate;
    double sum = 0.0;
    int n = 0;
    for (double b : piece.beats) {
      double nearest = 1e9;
      for (double t : a.beats.times_s) nearest = std::min(nearest, std::abs(t - b));
      if (nearest < 0.07) sum += nearest, ++n;
    }
    ASSERT_GT(n, 20) << rate;
    EXPECT_LT(sum / n, 0.002) << rate;
  }
}

TEST(BeatTracking, MadmomSampleMatchesItsHandAnnotatedBeats) {
  KP_REQUIRE_SHARED_DATA();
  const std::string dir = std::string(KP_SHARED_DATA_DIR) + "/beat_audio/madmom_sample/";
  std::ifstream in(dir + "sample.beats");
  std::vector<double> truth;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#')
      truth.push_back(std::stod(line));  // "time<TAB>bar position"
  ASSERT_EQ(truth.size(), 4u);
  const kp::AudioAnalysis a = kp::analyze_audio(kp::load_audio(dir + "sample.wav"), {});
  // The annotation says 87.5 BPM with 175 as the other reading (sample.tempo); madmom's own
  // tracker answers 175. Either level, but every annotated beat must have a beat within 70 ms.
  const double bpm = a.beats.bpm;
  EXPECT_TRUE(std::abs(bpm - 87.5) < 0.04 * 87.5 || std::abs(bpm - 175.0) < 0.04 * 175.0) << bpm;
  for (double b : truth) {
    double nearest = 1e9;
    for (double t : a.beats.times_s) nearest = std::min(nearest, std::abs(t - b));
    EXPECT_LT(nearest, 0.07) << "annotated beat " << b;
  }
  EXPECT_GE(kp::beat_continuity(truth, a.beats.times_s).amlt, 0.75);
}

}  // namespace
