#pragma once
// Synthesized music with known beats, for the beat tracker's tests and bench/bench_audio.cpp:
// clicks, plucked strings (Karplus-Strong), a kick, a snare and a hi-hat, at any sample rate,
// with constant or changing tempo, an intro of silence and optional strong off-beat notes.
// Header-only so that the benchmark can use the same pieces.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "audio/audio_buffer.h"

namespace kp::testing {

struct PieceSpec {
  double rate = 44100.0;
  double bpm_start = 100.0;
  double bpm_end = 100.0;  // tempo changes linearly in time from bpm_start to bpm_end
  double duration_s = 30.0;
  double intro_s = 0.0;       // silence before the first beat
  bool drums = true;          // kick on every beat, snare on 2 and 4, hi-hat on eighths
  bool clicks_only = false;   // only a click on every beat (no notes, no drums)
  bool melody = true;         // plucked bass on every beat, melody on some beats
  double offbeat_gain = 0.0;  // plucked chord notes half-way between beats (0: none)
  std::uint32_t seed = 1;
};

inline PieceSpec piece_spec(double rate, double bpm_start, double bpm_end, bool drums,
                            double offbeat_gain, double intro_s, std::uint32_t seed,
                            double duration_s) {
  PieceSpec s;
  s.rate = rate;
  s.bpm_start = bpm_start;
  s.bpm_end = bpm_end;
  s.drums = drums;
  s.offbeat_gain = offbeat_gain;
  s.intro_s = intro_s;
  s.seed = seed;
  s.duration_s = duration_s;
  return s;
}

struct Piece {
  AudioBuffer audio;
  std::vector<double> beats;  // true beat times (s): the first sample of each beat's sounds
};

// Beat times: the tempo is a linear function of time, each interval 60 / bpm at its start.
inline std::vector<double> beat_times(const PieceSpec& s) {
  std::vector<double> beats;
  const double end = s.duration_s - 0.5;
  for (double t = s.intro_s; t < end;) {
    beats.push_back(t);
    const double a = std::clamp((t - s.intro_s) / std::max(1e-9, end - s.intro_s), 0.0, 1.0);
    t += 60.0 / (s.bpm_start + (s.bpm_end - s.bpm_start) * a);
  }
  return beats;
}

inline std::size_t sample_at(double t, double rate) {
  return std::size_t(std::llround(t * rate));
}

inline void add_click(std::vector<float>& x, double rate, double t, float gain) {
  const std::size_t s = sample_at(t, rate);
  for (std::size_t i = 0; i < 8 && s + i < x.size(); ++i)
    x[s + i] += gain * (i % 2 == 0 ? 1.0f : -1.0f);
}

// Karplus-Strong plucked string: a noise burst circulating in a delay line of one period,
// low-pass averaged each round, so it decays like a real string. A plectrum (a shamisen's
// bachi, brightness 0) excites all harmonics; a finger pluck (brightness b > 0) low-passes the
// burst at b times the fundamental, so that a bass note has most of its energy in its first
// harmonics, as a real one does.
inline void add_pluck(std::vector<float>& x, double rate, double t, double hz, float gain,
                      std::mt19937& rng, double brightness = 0.0, double length_s = 1.5) {
  const std::size_t start = sample_at(t, rate);
  const int period = std::max(2, int(std::lround(rate / hz)));
  std::uniform_real_distribution<float> noise(-1.0f, 1.0f);
  std::vector<float> line(static_cast<std::size_t>(period));
  const float a =
      brightness > 0.0
          ? float(1.0 - std::exp(-2.0 * M_PI * std::min(0.45 * rate, brightness * hz) / rate))
          : 1.0f;
  float state = 0.0f, peak = 1e-9f;
  for (int pass = 0; pass < 2; ++pass)  // twice round the loop, so the filter has settled
    for (float& v : line) {
      state += a * ((pass == 0 ? noise(rng) : v) - state);
      v = state;
    }
  float mean = 0.0f;
  for (float v : line) mean += v / float(period);
  for (float& v : line) v -= mean, peak = std::max(peak, std::abs(v));
  for (float& v : line) v /= peak;
  // The last 0.2 s (at most a third of the note) faded out: an abrupt end would click, and a
  // click is an onset.
  const std::size_t length = std::size_t(length_s * rate),
                    fade = std::max<std::size_t>(1, std::min(length / 3, std::size_t(0.2 * rate)));
  for (std::size_t i = 0; i < length && start + i < x.size(); ++i) {
    const std::size_t k = i % std::size_t(period);
    const float out = line[k];
    line[k] = 0.498f * (out + line[(k + 1) % std::size_t(period)]);
    const float g = i + fade > length ? float(length - i) / float(fade) : 1.0f;
    x[start + i] += gain * g * out;
  }
}

inline void add_kick(std::vector<float>& x, double rate, double t, float gain) {
  const std::size_t start = sample_at(t, rate);
  double phase = 0.0;
  for (std::size_t i = 0; i < std::size_t(0.6 * rate) && start + i < x.size(); ++i) {
    const double u = double(i) / rate;  // decays to -43 dB by 0.6 s
    phase += 2.0 * M_PI * (50.0 + 100.0 * std::exp(-u / 0.03)) / rate;
    x[start + i] += gain * float(std::sin(phase) * std::exp(-u / 0.12));
  }
}

inline void add_noise_hit(std::vector<float>& x, double rate, double t, float gain, double decay_s,
                          std::mt19937& rng) {
  const std::size_t start = sample_at(t, rate);
  std::uniform_real_distribution<float> noise(-1.0f, 1.0f);
  float prev = 0.0f;
  for (std::size_t i = 0; i < std::size_t(6 * decay_s * rate) && start + i < x.size(); ++i) {
    const float n = noise(rng);
    x[start + i] += gain * float(std::exp(-double(i) / rate / decay_s)) * (n - prev);  // bright
    prev = n;
  }
}

inline Piece make_piece(const PieceSpec& s) {
  Piece piece;
  piece.beats = beat_times(s);
  piece.audio.sample_rate = s.rate;
  piece.audio.source_channels = 1;
  std::vector<float>& x = piece.audio.samples;
  x.assign(std::size_t(s.duration_s * s.rate), 0.0f);
  std::mt19937 rng(s.seed);
  // A pentatonic scale on A: the bass walks it, the melody picks from two octaves above.
  const double scale[] = {1.0, 9.0 / 8, 5.0 / 4, 3.0 / 2, 5.0 / 3};
  std::uniform_int_distribution<int> degree(0, 4);
  std::uniform_real_distribution<double> chance(0.0, 1.0);
  for (std::size_t k = 0; k < piece.beats.size(); ++k) {
    const double t = piece.beats[k];
    if (s.clicks_only) {
      add_click(x, s.rate, t, 0.8f);
      continue;
    }
    const double next = k + 1 < piece.beats.size() ? piece.beats[k + 1] : t + 60.0 / s.bpm_end;
    if (s.melody) {
      // The bass is played one note at a time: each note is damped as the next one starts.
      add_pluck(x, s.rate, t, 110.0 * scale[degree(rng)], 0.4f, rng, 4.0, next - t);
      if (chance(rng) < 0.7)
        add_pluck(x, s.rate, t, 220.0 * (chance(rng) < 0.5 ? 1 : 2) * scale[degree(rng)], 0.25f,
                  rng);
    }
    if (s.offbeat_gain > 0.0) {
      const double mid = 0.5 * (t + next);
      for (int n = 0; n < 2; ++n)
        add_pluck(x, s.rate, mid, 330.0 * scale[degree(rng)], float(0.25 * s.offbeat_gain), rng);
    }
    if (s.drums) {
      add_kick(x, s.rate, t, 0.5f);
      if (k % 2 == 1) add_noise_hit(x, s.rate, t, 0.2f, 0.05, rng);
      add_noise_hit(x, s.rate, t, 0.05f, 0.01, rng);
      add_noise_hit(x, s.rate, 0.5 * (t + next), 0.04f, 0.01, rng);
    }
  }
  float peak = 0.0f;
  for (float v : x) peak = std::max(peak, std::abs(v));
  if (peak > 0.95f)
    for (float& v : x) v *= 0.95f / peak;
  return piece;
}

}  // namespace kp::testing
