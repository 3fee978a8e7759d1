#include "audio/audio_analysis.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "audio/attack_refinement.h"
#include "audio/beat_period_refinement.h"
#include "audio/beat_tracker.h"
#include "audio/low_band.h"
#include "audio/meter.h"
#include "audio/metrical_guard.h"
#include "audio/sample_source.h"
#include "audio/spectrogram.h"
#include "audio/tempo_estimator.h"

namespace kp {
namespace {

void check(const BeatTrackerParams& p) {
  if (p.window < 16 || p.window > (1 << 20))
    throw std::invalid_argument("beat tracker: window must be 16..1048576 samples");
  if (p.hop < 1 || p.hop > p.window)
    throw std::invalid_argument("beat tracker: hop must be 1..window samples");
  if (!(p.min_bpm > 0.0) || !(p.max_bpm > p.min_bpm) || p.max_bpm > 2000.0)
    throw std::invalid_argument(
        "beat tracker: tempo range must satisfy 0 < min_bpm < max_bpm <= 2000");
  if (!(p.tightness >= 0.0)) throw std::invalid_argument("beat tracker: tightness must be >= 0");
}

bool cancelled(const std::atomic<bool>* cancel) {
  return cancel && cancel->load();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

BeatTrack paper_track(const OnsetFunction& d, const BeatTrackerParams& p) {
  BeatTrack track;
  const double period = autocorrelation_period(d.values, 60.0 * d.frame_rate / p.max_bpm,
                                               60.0 * d.frame_rate / p.min_bpm);
  if (!(period > 0.0)) return track;
  const std::vector<double> frames = paper_beat_frames(d.values, period);
  track.period_s = period / d.frame_rate;
  track.bpm = 60.0 / track.period_s;
  track.confidence = beat_confidence(d.values, 2, frames);
  for (double f : frames) track.times_s.push_back(d.first_time_s + f / d.frame_rate);
  track.local_period_s.assign(frames.size(), track.period_s);
  return track;
}

// Where bass notes and kicks start: the rise of the bass band's amplitude (sqrt of its power,
// smoothed over +-12 ms so that neither a low note's own period nor the brief spectral splash of
// a higher note's attack counts) across 24 ms. In amplitude, like sqrt(D), so that the two add
// up in the same units and quiet fluctuations weigh little. Marks the beat when off-beat notes
// are as loud as the beat's: bass and drums on the beat, chords between, as in most dance music.
std::vector<float> bass_rise(const std::vector<float>& low_power, double frame_rate) {
  const long T = long(low_power.size());
  const long k = std::max(1L, std::lround(0.012 * frame_rate));
  std::vector<double> prefix(std::size_t(T) + 1, 0.0);
  for (long t = 0; t < T; ++t)
    prefix[std::size_t(t) + 1] =
        prefix[std::size_t(t)] + std::sqrt(std::max(0.0f, low_power[std::size_t(t)]));
  auto level = [&](long t) {
    const long a = std::clamp(t - k, 0L, T), b = std::clamp(t + k + 1, 0L, T);
    return b > a ? (prefix[std::size_t(b)] - prefix[std::size_t(a)]) / double(b - a) : 0.0;
  };
  std::vector<float> rise(low_power.size());
  for (long t = 0; t < T; ++t)
    rise[std::size_t(t)] = float(std::max(0.0, level(t + k) - level(t - k)));
  return rise;
}

// True when the grid's beat nearest `mark` (a frame) is more than a quarter of the local period
// from it: the grid is nearer half a beat off the mark than on it.
bool half_a_beat_from(const std::vector<double>& frames, const std::vector<double>& period,
                      double mark) {
  if (frames.empty() || period.empty()) return false;
  const double nearest = frames[nearest_index(frames, mark)];
  const std::size_t at = std::size_t(std::clamp(std::lround(mark), 0L, long(period.size()) - 1));
  return std::abs(nearest - mark) > 0.25 * period[at];
}

std::vector<float> novelty_curve(const OnsetFunction& d, const std::vector<float>& low_power,
                                 double bass_gain) {
  std::vector<float> c(d.values.size());
  const std::vector<float> bass =
      bass_gain > 0.0 ? bass_rise(low_power, d.frame_rate) : std::vector<float>(c.size(), 0.0f);
  for (std::size_t t = 0; t < c.size(); ++t)
    c[t] = std::sqrt(std::max(0.0f, d.values[t])) + float(bass_gain) * bass[t];
  // Compressed (the square root above), minus its local mean over ±0.25 s, rectified, unit RMS.
  return detrended_novelty(c, std::lround(0.25 * d.frame_rate));
}

BeatTrack default_track(const SampleSource& audio, const OnsetFunction& d,
                        const std::vector<float>& low, const BeatTrackerParams& p) {
  BeatTrack track;
  // The tempo comes from the onsets alone; the bass only decides which of the pulses at that
  // tempo are the beats (a bass line's own rhythm would otherwise pull the tempo).
  const std::vector<float> onsets = novelty_curve(d, low, 0.0);
  std::vector<float> novelty = novelty_curve(d, low, p.bass_gain);
  LocalTempoSettings tempo;
  tempo.frame_rate = d.frame_rate;
  tempo.min_bpm = p.min_bpm;
  tempo.max_bpm = p.max_bpm;
  const bool prior = p.prior_bpm > 0.0;
  const bool pinned = prior && p.prior_beat_s >= 0.0;  // a beat the master marked
  if (prior) {
    tempo.prior_bpm = std::clamp(p.prior_bpm, p.min_bpm, p.max_bpm);
    tempo.prior_octaves = 0.07;  // about +-5 % at one standard deviation
    if (pinned) {
      // The marked beat: the strongest onset within 60 ms of it earns a bonus that draws the path
      // through it (the phase check below makes sure the grid ends up on it).
      const long c = std::lround((p.prior_beat_s - d.first_time_s) * d.frame_rate);
      const long r = std::max(1L, std::lround(0.06 * d.frame_rate));
      long arg = -1;
      for (long t = std::max(0L, c - r); t <= std::min(long(novelty.size()) - 1, c + r); ++t)
        if (arg < 0 || novelty[std::size_t(t)] > novelty[std::size_t(arg)]) arg = t;
      if (arg >= 0) novelty[std::size_t(arg)] += 20.0f;
    }
  }
  std::vector<double> period = local_period_frames(onsets, tempo);
  if (period.empty()) return track;
  std::vector<double> frames = dp_beat_frames(novelty, period, p.tightness);
  // Every other beat much weaker: those are off-beats, the tempo is half (no double
  // tempo). Judged on D itself, where the contrast is plainest (beat_tracker.h, AlternationRule).
  const int radius = std::max(1, int(std::lround(0.03 * d.frame_rate)));
  AlternationRule rule;
  rule.frame_rate = d.frame_rate;
  if (!prior && double_period_where_alternating(d.values, frames, radius, rule,
                                                60.0 * d.frame_rate / p.min_bpm, period))
    frames = dp_beat_frames(novelty, period, p.tightness);
  // Music in threes read two subdivisions at a time, and a grid on the off-beats
  // (audio/metrical_guard.h).
  const std::vector<float> bass = bass_rise(low, d.frame_rate);
  MetricalGuardSettings guard;
  guard.frame_rate = d.frame_rate;
  guard.min_bpm = p.min_bpm;
  guard.max_bpm = p.max_bpm;
  guard.radius = radius;
  if (!prior) {
    const double factor = triple_grouping_factor(novelty, frames, period, guard);
    if (factor != 1.0) {
      for (double& x : period) x *= factor;
      frames = dp_beat_frames(novelty, period, p.tightness);
    }
  }
  // A second pass over the period the beats themselves show (rubato; beat_period_refinement.h).
  period = period_from_beats(frames, period);
  frames = dp_beat_frames(novelty, period, p.tightness);
  // The phase from the lowest band (a bass line, the kick), below the melody's notes, whose
  // low harmonics fill the bass band of `bass` too (audio/low_band.h).
  // Where the bass does not tell, the bar does: the beats carry it, the off-beats do not (judged
  // on D, as the alternation above). A beat the master marked decides instead of both: the grid
  // goes where it is.
  bool half_off = false;
  if (pinned) {
    half_off = half_a_beat_from(frames, period, (p.prior_beat_s - d.first_time_s) * d.frame_rate);
  } else {
    const std::vector<float> sub = low_band_rise(audio, p.hop, d.values.size());
    const BassPhase bass_at = bass_phase(sub, frames, guard);
    half_off = bass_at == BassPhase::Between ||
               (bass_at == BassPhase::Unclear && bar_between_beats(d.values, frames, guard));
  }
  if (half_off) {
    frames = shifted_by_half(frames);
    while (!frames.empty() && frames.back() > double(novelty.size() - 1)) frames.pop_back();
  }
  // The tracker works on whole frames; the beat is where D peaks, to a fraction of a frame.
  const int snap = std::max(1, int(std::lround(0.012 * d.frame_rate)));
  snap_to_peaks(d.values, snap, frames);
  const std::vector<double> confidence = beat_confidence(d.values, snap + 1, frames);
  // Before the music starts (a drone or silence) a beat needs a third of a typical beat's onset;
  // from there on a tenth (a quiet bar, or a soft last beat, is still the music's).
  std::vector<bool> keep = supported_beats(confidence, 0.1, 3, 0.33);
  // A beat on the very first samples is the music's start, not an intro: its frame sees half a
  // window of the signal, so its onset reads weaker.
  if (!frames.empty() && !keep[0] && confidence[0] >= 0.1 &&
      d.first_time_s + frames[0] / d.frame_rate < 0.05)
    keep[0] = true;
  std::vector<double> kept_frames;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (!keep[k]) continue;
    kept_frames.push_back(frames[k]);
    track.times_s.push_back(d.first_time_s + frames[k] / d.frame_rate);
    track.confidence.push_back(confidence[k]);
    const std::size_t f =
        std::size_t(std::clamp(std::lround(frames[k]), 0L, long(period.size()) - 1));
    track.local_period_s.push_back(period[f] / d.frame_rate);
  }
  if (track.times_s.empty()) return track;
  // D's peak is within about a frame of the onset (onset_function.cpp): search 1.5 hops. Low
  // percussive sounds (a kick) make D peak again a period of their pitch later, 20-40 ms after
  // the attack, and the tracker may have taken such a peak: look back 40 ms.
  const double hop_s = double(p.hop) / audio.sample_rate();
  refine_to_attacks(audio, std::max(1.5 * hop_s, 0.04), 1.5 * hop_s, track.times_s);
  std::vector<double> intervals;
  for (std::size_t k = 1; k < track.times_s.size(); ++k)
    intervals.push_back(track.times_s[k] - track.times_s[k - 1]);
  // The beats follow a changing tempo more closely than the tempogram, whose 8-s windows
  // average it: where a beat's intervals agree with the tempogram (within 25 %: no break
  // between them), its local period is their mean.
  const std::vector<double> tempogram_period = track.local_period_s;
  for (std::size_t k = 0; k < track.times_s.size(); ++k) {
    const double guide = tempogram_period[k];
    double sum = 0.0;
    int n = 0;
    for (std::size_t i : {k, k + 1})
      if (i >= 1 && i - 1 < intervals.size() && std::abs(intervals[i - 1] - guide) < 0.25 * guide)
        sum += intervals[i - 1], ++n;
    if (n > 0) track.local_period_s[k] = sum / n;
  }
  track.period_s = intervals.size() >= 2 ? median(intervals) : median(track.local_period_s);
  track.bpm = 60.0 / track.period_s;
  // Bars: which beats carry the bass and the strongest onsets, every 2, 3 or 4 beats.
  const MeterEstimate meter = estimate_meter(beat_accents(kept_frames, d.values, bass, radius));
  track.meter = meter.meter;
  if (meter.meter > 0)
    for (std::size_t k = std::size_t(meter.first_downbeat); k < track.times_s.size();
         k += std::size_t(meter.meter))
      track.downbeats_s.push_back(track.times_s[k]);
  return track;
}

}  // namespace

BeatTrack track_beats_again(const SampleSource& audio, const AudioAnalysis& analysis,
                            const BeatTrackerParams& params) {
  check(params);
  if (analysis.onset.values.empty() || analysis.low_power.size() != analysis.onset.values.size())
    return {};
  return default_track(audio, analysis.onset, analysis.low_power, params);
}

AudioAnalysis analyze_audio(const AudioBuffer& audio, const BeatTrackerParams& params,
                            const ProgressCallback& progress, const std::atomic<bool>* cancel) {
  // Shares nothing: the buffer outlives the call.
  const std::shared_ptr<const AudioBuffer> borrowed(std::shared_ptr<const AudioBuffer>(), &audio);
  return analyze_audio(*buffer_samples(borrowed), params, progress, cancel);
}

AudioAnalysis analyze_audio(const SampleSource& audio, const BeatTrackerParams& params,
                            const ProgressCallback& progress, const std::atomic<bool>* cancel) {
  check(params);
  AudioAnalysis result;
  if (progress) progress(0.0);
  StftSettings stft;
  stft.window = params.window;
  stft.hop = params.hop;
  stft.stored_max_hz = params.spectrogram_max_hz;
  stft.power_sink = params.power_sink;
  stft.threads = params.threads;
  StftResult spectra = compute_stft_onsets(audio, stft, cancel);
  if (cancelled(cancel)) return {};
  if (progress) progress(0.8);
  result.spectrogram = std::move(spectra.spectrogram);
  result.onset = std::move(spectra.onset);
  result.low_power = std::move(spectra.low_power);
  if (!result.onset.values.empty())
    result.beats = params.mode == BeatTrackerParams::Mode::Paper
                       ? paper_track(result.onset, params)
                       : default_track(audio, result.onset, result.low_power, params);
  if (cancelled(cancel)) return {};
  if (progress) progress(1.0);
  return result;
}

}  // namespace kp
