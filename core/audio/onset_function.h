#pragma once
// The onset function of the paper (section 3.2, eq. 1-2), one spectrogram frame at a time, so
// that the analysis never has to keep the full-resolution spectrogram of a long piece.
#include "audio/audio_analysis.h"

namespace kp {

// D(t) = sum_f d(t, f) with, for every bin f,
//   p' = max(p(t-1, f), p(t-1, f-1), p(t-1, f+1))            (eq. 2; edge bins use the neighbour
//                                                             that exists)
//   d  = max(p(t, f), p(t+1, f)) - p'   if min(p(t, f), p(t+1, f)) >= p'
//   d  = 0                              otherwise             (eq. 1)
// prev, cur and next are the power rows of frames t-1, t, t+1 (each `bins` long).
float onset_sum(const float* prev, const float* cur, const float* next, int bins);

// Where an onset really is relative to the frame whose D(t) peaks, in samples (add it to the
// frame's centre time). See onset_function.cpp for the derivation and the measurement.
double onset_latency_samples(int hop);

// D(t) for every frame of a stored spectrogram (frames x bins), for code that already holds one
// (tests, the UI re-running on an edited spectrogram). Frame -1 and frame `frames` are silence.
OnsetFunction onset_function(const Spectrogram& spectrogram, int hop, double sample_rate);

}  // namespace kp
