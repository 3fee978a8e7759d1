#pragma once
// Beat tracking scores with mir_eval's definitions (mir_eval.beat, after Davies, Degara and
// Plumbley, "Evaluation methods for musical audio beat tracking algorithms", QMUL C4DM-TR-09-06,
// 2009), so that figures here can be compared with published ones. Times in seconds, ascending.
// Functions throw std::invalid_argument for non-finite, negative or unsorted times.
#include <utility>
#include <vector>

namespace kp {

// The beats at or after min_time_s (mir_eval.beat.trim_beats; evaluate_beats uses 5 s).
std::vector<double> trim_beats(const std::vector<double>& beats, double min_time_s = 5.0);

// F-measure of a one-to-one matching (maximum cardinality) of estimates to references within
// +-window_s.
double beat_f_measure(const std::vector<double>& reference, const std::vector<double>& estimate,
                      double window_s = 0.07);

// Cemgil's accuracy: Gaussian error (sigma) of the nearest estimate to each reference, over
// the mean count. First: against the references; second: the best over the metric variations
// (references, off-beat, double, half odd, half even).
std::pair<double, double> beat_cemgil(const std::vector<double>& reference,
                                      const std::vector<double>& estimate, double sigma_s = 0.04);

// Goto's binary score (1 when a long enough continuously correct stretch exists).
double beat_goto(const std::vector<double>& reference, const std::vector<double>& estimate,
                 double threshold = 0.35, double mu = 0.2, double sigma = 0.2);

// McKinney's P-score: cross-correlation of 100 Hz impulse trains within +-threshold of the
// median reference interval, over the larger count.
double beat_p_score(const std::vector<double>& reference, const std::vector<double>& estimate,
                    double threshold = 0.2);

struct BeatContinuity {
  double cmlc = 0.0;  // correct metric level, longest continuous stretch
  double cmlt = 0.0;  // correct metric level, total
  double amlc = 0.0;  // any metric level (the variations above), continuous
  double amlt = 0.0;  // any metric level, total
};
BeatContinuity beat_continuity(const std::vector<double>& reference,
                               const std::vector<double>& estimate, double phase_threshold = 0.175,
                               double period_threshold = 0.175);

// Information gain of the beat error histogram (bins) over a uniform one, in [0, 1].
double beat_information_gain(const std::vector<double>& reference,
                             const std::vector<double>& estimate, int bins = 41);

struct BeatScores {
  double f_measure = 0.0;
  double cemgil = 0.0;
  double cemgil_best = 0.0;
  double goto_score = 0.0;
  double p_score = 0.0;
  BeatContinuity continuity;
  double information_gain = 0.0;
};

// All of the above after trimming both sequences' first min_time_s (mir_eval.beat.evaluate).
BeatScores evaluate_beats(const std::vector<double>& reference, const std::vector<double>& estimate,
                          double min_time_s = 5.0);

namespace beat_metrics_detail {
// mir_eval's metric variations of a reference: itself, off-beat, double, half odd, half even.
std::vector<std::vector<double>> reference_variations(const std::vector<double>& reference);
void validate(const std::vector<double>& beats);
}  // namespace beat_metrics_detail

}  // namespace kp
