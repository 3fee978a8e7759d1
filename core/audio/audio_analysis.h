#pragma once
// The audio half of the method (paper section 3; docs/method.md): spectrogram, onset
// function D(t), tempo and beats. Times here are seconds on the AUDIO clock; the analysis
// pipeline converts them to the motion clock (motion time = audio time - offset).
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "audio/audio_buffer.h"

namespace kp {

class SampleSource;

// Power spectrogram p(t, f), frames x bins, row-major. Frame i is centred at
// first_frame_time_s + i / frame_rate (the centre of its window, not its start).
struct Spectrogram {
  int frames = 0;
  int bins = 0;
  double frame_rate = 0.0;        // frames per second (sample_rate / hop)
  double first_frame_time_s = 0;  // time of frame 0's window centre
  double bin_hz = 0.0;            // width of one frequency bin
  // frames * bins; empty when the power went to a PowerSink instead (the pipeline's case: its
  // consumer receives it a chunk at a time), and then at() must not be used.
  std::vector<float> power;

  float at(int frame, int bin) const { return power[std::size_t(frame) * bins + bin]; }
  double frame_time(int frame) const { return first_frame_time_s + frame / frame_rate; }
};

// Frames [first, first + count) of a spectrogram's power (its `bins` per frame, frame-major), as
// the STFT makes them: a chunk at a time and in order, `power` valid only during the call.
struct PowerChunk {
  long first = 0;
  long count = 0;
  const float* power = nullptr;
};
// Receives the chunks with the spectrogram's shape (frames, bins, rates; its power empty). A
// consumer that keeps a picture of the power then never needs all of it as floats at once
// (174 MB for an hour of 44.1 kHz music).
using PowerSink = std::function<void(const Spectrogram& shape, const PowerChunk& chunk)>;

// The onset function D(t) (eq. 1-2), one value per spectrogram frame. Value i belongs to time
// first_time_s + i / frame_rate, already corrected for where the onset really is in the frame.
struct OnsetFunction {
  double frame_rate = 0.0;
  double first_time_s = 0.0;
  std::vector<float> values;

  double time(int i) const { return first_time_s + i / frame_rate; }
};

// A tempo the evidence supports, and how well (1: the best supported), for the UI to offer.
struct TempoCandidate {
  double bpm = 0.0;
  double support = 0.0;
  // The evidence: "motion" (the stops and the body's pulses together, analysis/motion_tempo.h),
  // or "bounce" / "steps" (that pulse alone, its periodicity as the support:
  // analysis/body_pulses.h).
  std::string from = "motion";
};

struct BeatTrack {
  double period_s = 0.0;           // the (median) beat period t_rhythm
  double bpm = 0.0;                // 60 / period_s
  std::vector<double> times_s;     // beat times, ascending
  std::vector<double> confidence;  // one per beat, in [0, 1]
  // Local beat period at each beat (equals period_s for constant tempo).
  std::vector<double> local_period_s;
  // Bars (default mode, from the music; audio/meter.h): beats to the bar (2, 3 or 4; twice that
  // when the half-tempo guard doubled the beats, analysis/tempo_guard.h; 4 on a rhythm without
  // bars where the master marked one; 0 when not known) and the bars' first beats, a subset of
  // times_s.
  int meter = 0;
  std::vector<double> downbeats_s;
  // The metrical levels the evidence supports (from the motion: analysis/motion_tempo.h), the
  // chosen one among them; empty when not computed.
  std::vector<TempoCandidate> tempo_candidates;
};

struct BeatTrackerParams {
  enum class Mode { Default, Paper };
  Mode mode = Mode::Default;
  int window = 1024;      // Gaussian window length in samples (paper: 1024)
  int hop = 256;          // hop in samples (paper: 256)
  double min_bpm = 60.0;  // tempo search range
  double max_bpm = 200.0;
  // The spectrogram kept for the UI holds the bins up to this frequency (<= 0: all of them), at
  // full time resolution; D(t) always sums over all bins. 3 kHz (bass, melody, voice and their
  // first harmonics; a drum hit still shows as a vertical line) is 29 MB of floats for ten
  // minutes at 44.1 kHz (all bins: 212 MB), which is why a consumer takes them a chunk at a
  // time (power_sink) rather than all at once.
  double spectrogram_max_hz = 3000.0;
  // When set, the kept bins' power goes here a chunk at a time (spectrogram.power stays empty).
  PowerSink power_sink;
  int threads = 2;           // STFT worker threads
  double tightness = 100.0;  // Default mode: how strongly beat intervals follow the local period
  double bass_gain =
      6.0;  // Default mode: weight of the bass band's rise (< 250 Hz) in beat placement
  // Default mode: a tempo the user gave (typed, tapped or a x2 / x1/2 / x3/2 / x2/3 of the
  // readout) guides the tracker instead of replacing it: the tempogram's prior is centred there
  // and narrow (+-5 % at one standard deviation), so the beats follow the music's own tempo changes
  // at that metrical level. 0: none.
  double prior_bpm = 0.0;
  // With prior_bpm: a beat the user marked (audio clock, s; e.g. the first tap or a downbeat):
  // the beats pass through the onset nearest it. Negative: none.
  double prior_beat_s = -1.0;
};

struct AudioAnalysis {
  Spectrogram spectrogram;
  OnsetFunction onset;
  std::vector<float> low_power;  // the bass band's power at each onset frame (to track again)
  BeatTrack beats;
};

// Progress in [0, 1]; returning false from it (or setting *cancel) stops the work early with an
// empty result.
using ProgressCallback = std::function<void(double)>;

// Reads the music a block at a time (audio/sample_source.h): the samples are never all held.
AudioAnalysis analyze_audio(const SampleSource& audio, const BeatTrackerParams& params,
                            const ProgressCallback& progress = {},
                            const std::atomic<bool>* cancel = nullptr);
// The same for samples in memory.
AudioAnalysis analyze_audio(const AudioBuffer& audio, const BeatTrackerParams& params,
                            const ProgressCallback& progress = {},
                            const std::atomic<bool>* cancel = nullptr);

// The beats tracked again from an analysis of the same music with other parameters: a tempo
// prior and a marked beat (BeatTrackerParams::prior_bpm, prior_beat_s) from the master. Default
// mode; the music is read again only near the beats (their attacks) and for its lowest band.
BeatTrack track_beats_again(const SampleSource& audio, const AudioAnalysis& analysis,
                            const BeatTrackerParams& params);

}  // namespace kp
