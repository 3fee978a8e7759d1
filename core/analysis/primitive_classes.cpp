#include "analysis/primitive_classes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "analysis/analysis_result.h"
#include "analysis/parameters.h"
#include "motion/body_model.h"
#include "motion/motion_processing.h"

namespace kp {
namespace {

using Eigen::Vector3f;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Channel groups of one sample, by first channel: three each for the hands (body frame), the feet
// and the waist (horizontal frame of the primitive's first sample), one for the CoM height.
constexpr int kLeftHand = 0, kRightHand = 3, kLeftFoot = 6, kRightFoot = 9, kWaist = 12, kCom = 15;
constexpr int kGroups = 6;

int nearest_frame(const ProcessedMotion& m, double t) {
  const double fps = m.clip.frame_rate > 0 ? m.clip.frame_rate : 1.0;
  return std::clamp(int(std::lround((t - m.speeds.start_time_s) * fps)), 0,
                    std::max(0, m.clip.frame_count - 1));
}

// A valid body frame at or near `frame` (searching forwards then backwards), or null.
const BodyFrame* frame_near(const ProcessedMotion& m, int frame) {
  const int n = int(m.body_frames.size());
  for (int d = 0; d < n; ++d) {
    if (frame + d < n && m.body_frames[std::size_t(frame + d)].valid())
      return &m.body_frames[std::size_t(frame + d)];
    if (frame - d >= 0 && m.body_frames[std::size_t(frame - d)].valid())
      return &m.body_frames[std::size_t(frame - d)];
    if (d > 60) break;
  }
  return nullptr;
}

// The fractional beat index of t on the grid (linear between beats, extrapolated at the ends).
double beat_position(const BeatTrack& beats, double t) {
  const std::vector<double>& b = beats.times_s;
  if (b.size() < 2) return beats.period_s > 0 ? t / beats.period_s : t;
  auto it = std::upper_bound(b.begin(), b.end(), t);
  const std::size_t i =
      std::size_t(std::clamp<long>(long(it - b.begin()) - 1, 0, long(b.size()) - 2));
  return double(i) + (t - b[i]) / (b[i + 1] - b[i]);
}

double median_com_height(const ProcessedMotion& m) {
  std::vector<float> z;
  for (std::size_t f = 0; f < m.com.size(); f += 7)
    if (!std::isnan(m.com[f].z())) z.push_back(m.com[f].z());
  if (z.empty()) return 0.0;
  std::nth_element(z.begin(), z.begin() + std::ptrdiff_t(z.size() / 2), z.end());
  return z[z.size() / 2];
}

PrimitiveFeatures sample(const ProcessedMotion& m, double start_s, double end_s,
                         const BeatTrack* beats, double com_reference) {
  PrimitiveFeatures f;
  f.values.assign(std::size_t(kStructureSamples * kStructureChannels),
                  std::numeric_limits<float>::quiet_NaN());
  f.beats = beats && beats->period_s > 0
                ? beat_position(*beats, end_s) - beat_position(*beats, start_s)
                : end_s - start_s;
  if (m.clip.frame_count == 0 || m.body_frames.empty()) return f;
  const BodyFrame* first = frame_near(m, nearest_frame(m, start_s));
  if (!first) return f;
  // The horizontal frame of the first sample: the body's left and forward, levelled.
  Vector3f left = first->axes.col(0), forward = first->axes.col(1);
  left.z() = 0;
  forward.z() = 0;
  if (left.norm() < 1e-3 || forward.norm() < 1e-3) return f;
  left.normalize();
  forward.normalize();
  const Vector3f origin = first->origin;
  const auto level = [&](const Vector3f& p, float* out) {
    const Vector3f d = p - origin;
    out[0] = d.dot(left);
    out[1] = d.dot(forward);
    out[2] = d.z();
  };
  for (int k = 0; k < kStructureSamples; ++k) {
    const double t = start_s + (end_s - start_s) * k / double(kStructureSamples - 1);
    const int frame = nearest_frame(m, t);
    float* out = &f.values[std::size_t(k * kStructureChannels)];
    const BodyFrame& bf = m.body_frames[std::size_t(frame)];
    if (bf.valid()) {
      for (const auto& [landmark, channel] :
           {std::pair{Landmark::LeftHand, kLeftHand}, std::pair{Landmark::RightHand, kRightHand}}) {
        const Vector3f p = m.limb(landmark, frame);
        if (std::isnan(p.x())) continue;
        const Vector3f local = bf.axes.transpose() * (p - bf.origin);
        for (int a = 0; a < 3; ++a) out[channel + a] = local[a];
      }
      level(bf.origin, out + kWaist);
    }
    for (const auto& [landmark, channel] :
         {std::pair{Landmark::LeftFoot, kLeftFoot}, std::pair{Landmark::RightFoot, kRightFoot}}) {
      const Vector3f p = m.limb(landmark, frame);
      if (!std::isnan(p.x())) level(p, out + channel);
    }
    if (std::size_t(frame) < m.com.size() && !std::isnan(m.com[std::size_t(frame)].z()))
      out[kCom] = float(m.com[std::size_t(frame)].z() - com_reference);
  }
  return f;
}

// A symmetric n x n table with no diagonal, stored as its upper triangle (n (n - 1) / 2 values:
// a 60-minute dance's 2,000 primitives make 16 MB of distances, not the 32 MB of the square).
template <typename T>
class PairTable {
public:
  explicit PairTable(int n) : n_(std::size_t(std::max(n, 0))), d_(n_ * (n_ ? n_ - 1 : 0) / 2) {}
  T& at(int i, int j) {  // i != j
    const std::size_t a = std::size_t(std::min(i, j)), b = std::size_t(std::max(i, j));
    return d_[a * n_ - a * (a + 1) / 2 + (b - a - 1)];
  }

private:
  std::size_t n_;
  std::vector<T> d_;
};

// Average-linkage agglomerative clustering: merges the closest two clusters while their mean
// pairwise distance is at most `threshold`. Returns a cluster index per item. Each cluster keeps
// its nearest neighbour, so a merge rescans only the rows that pointed at the merged pair
// (about n^2 work in all instead of n^3).
std::vector<int> cluster(PairTable<double> d, int n, double threshold) {
  // d: cluster to cluster (a merged cluster's distances are overwritten)
  std::vector<int> size(std::size_t(n), 1);
  std::vector<int> owner(static_cast<std::size_t>(n));
  std::vector<bool> active(std::size_t(n), true);
  std::vector<int> nearest(std::size_t(n), -1);
  std::vector<double> nearest_distance(std::size_t(n), kInfinity);
  for (int i = 0; i < n; ++i) owner[std::size_t(i)] = i;
  const auto at = [&](int i, int j) -> double& { return d.at(i, j); };
  const auto rescan = [&](int i) {
    nearest[std::size_t(i)] = -1;
    nearest_distance[std::size_t(i)] = kInfinity;
    for (int j = 0; j < n; ++j)
      if (j != i && active[std::size_t(j)] && at(i, j) < nearest_distance[std::size_t(i)])
        nearest_distance[std::size_t(i)] = at(i, j), nearest[std::size_t(i)] = j;
  };
  for (int i = 0; i < n; ++i) rescan(i);
  for (;;) {
    int bi = -1;
    for (int i = 0; i < n; ++i)
      if (active[std::size_t(i)] && nearest[std::size_t(i)] >= 0 &&
          (bi < 0 || nearest_distance[std::size_t(i)] < nearest_distance[std::size_t(bi)]))
        bi = i;
    if (bi < 0 || nearest_distance[std::size_t(bi)] > threshold) break;
    const int bj = nearest[std::size_t(bi)];
    const double si = size[std::size_t(bi)], sj = size[std::size_t(bj)];
    for (int k = 0; k < n; ++k) {
      if (!active[std::size_t(k)] || k == bi || k == bj) continue;
      const double merged = (si * at(bi, k) + sj * at(bj, k)) / (si + sj);
      at(bi, k) = merged;
    }
    active[std::size_t(bj)] = false;
    size[std::size_t(bi)] += size[std::size_t(bj)];
    for (int& o : owner)
      if (o == bj) o = bi;
    for (int k = 0; k < n; ++k) {
      if (!active[std::size_t(k)] || k == bi) continue;
      if (nearest[std::size_t(k)] == bi || nearest[std::size_t(k)] == bj)
        rescan(k);
      else if (at(k, bi) < nearest_distance[std::size_t(k)])
        nearest_distance[std::size_t(k)] = at(k, bi), nearest[std::size_t(k)] = bi;
    }
    rescan(bi);
  }
  return owner;
}

}  // namespace

std::string structure_label(int class_index) {
  std::string label;
  for (int i = class_index;; i = i / 26 - 1) {
    label.insert(label.begin(), char('A' + i % 26));
    if (i < 26) break;
  }
  return label;
}

PrimitiveFeatures primitive_features(const ProcessedMotion& motion, double start_s, double end_s,
                                     const BeatTrack* beats) {
  return sample(motion, start_s, end_s, beats, median_com_height(motion));
}

PrimitiveFeatures mirrored_features(const PrimitiveFeatures& f) {
  PrimitiveFeatures m = f;
  if (f.values.size() != std::size_t(kStructureSamples * kStructureChannels)) return m;
  for (int k = 0; k < kStructureSamples; ++k) {
    const float* in = &f.values[std::size_t(k * kStructureChannels)];
    float* out = &m.values[std::size_t(k * kStructureChannels)];
    for (const auto& [a, b] : {std::pair{kLeftHand, kRightHand}, std::pair{kLeftFoot, kRightFoot}})
      for (int c = 0; c < 3; ++c) {
        const float sign = c == 0 ? -1.0f : 1.0f;  // x is the body's left
        out[a + c] = sign * in[b + c];
        out[b + c] = sign * in[a + c];
      }
    out[kWaist] = -in[kWaist];
  }
  return m;
}

double primitive_distance(const PrimitiveFeatures& a, const PrimitiveFeatures& b,
                          double duration_ratio) {
  const double shorter = std::min(a.beats, b.beats), longer = std::max(a.beats, b.beats);
  if (!(shorter > 0) || longer > duration_ratio * shorter) return kInfinity;
  if (a.values.size() != b.values.size() || a.values.empty()) return kInfinity;
  // Every pair of a performance's primitives is compared (twice with mirrors), so this is written
  // for speed: the squares of a sample in one loop the compiler vectorises, then the five
  // three-channel groups and the CoM summed without branches, a group with an unknown value
  // (NaN) left out.
  static_assert(kLeftHand == 0 && kRightHand == 3 && kLeftFoot == 6 && kRightFoot == 9 &&
                kWaist == 12 && kCom == 15 && kStructureChannels == 16 && kGroups == 6);
  double sum = 0.0;
  int count = 0;
  for (int k = 0; k < kStructureSamples; ++k) {
    const float* x = &a.values[std::size_t(k * kStructureChannels)];
    const float* y = &b.values[std::size_t(k * kStructureChannels)];
    double square[kStructureChannels];
    for (int c = 0; c < kStructureChannels; ++c) {
      const double diff = double(x[c]) - double(y[c]);
      square[c] = diff * diff;
    }
    const double group[kGroups] = {
        square[0] + square[1] + square[2],    square[3] + square[4] + square[5],
        square[6] + square[7] + square[8],    square[9] + square[10] + square[11],
        square[12] + square[13] + square[14], square[15]};
    for (const double s : group) {
      const bool known = !std::isnan(s);
      sum += known ? s : 0.0;
      count += known;
    }
  }
  return count > 0 ? std::sqrt(sum / count) : kInfinity;
}

DanceStructure classify_features(const std::vector<PrimitiveFeatures>& features,
                                 const std::vector<Segment>& segments,
                                 const Parameters& parameters) {
  DanceStructure out;
  const int n = int(std::min(features.size(), segments.size()));
  if (n == 0) return out;
  const double threshold = parameters.get("structure.class_distance");
  const double duration_ratio = parameters.get("structure.duration_ratio");
  const double mirror_ratio = parameters.get("structure.mirror_ratio");
  const bool mirrors = parameters.get("structure.mirrors") > 0.5;
  std::vector<PrimitiveFeatures> mirror;
  if (mirrors)
    for (int i = 0; i < n; ++i) mirror.push_back(mirrored_features(features[std::size_t(i)]));
  // The nearer of j as danced and j with left and right swapped, and whether the swapped one is
  // nearer by mirror_ratio.
  const auto compare = [&](int i, int j) {
    const double plain =
        primitive_distance(features[std::size_t(i)], features[std::size_t(j)], duration_ratio);
    const double flipped = mirrors ? primitive_distance(features[std::size_t(i)],
                                                        mirror[std::size_t(j)], duration_ratio)
                                   : kInfinity;
    return std::pair{std::min(plain, flipped), flipped < mirror_ratio * plain};
  };
  // Each pair is compared once: the clustering overwrites a copy of the distances as it merges,
  // and the pairs inside each class are looked up below.
  PairTable<double> distance(n);
  PairTable<std::uint8_t> mirrored_pair(n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const auto [d, is_mirror] = compare(i, j);
      distance.at(i, j) = d;
      mirrored_pair.at(i, j) = is_mirror;
    }
  const std::vector<int> owner = cluster(distance, n, threshold);
  // Classes in order of their first occurrence; the typical example is the medoid.
  std::vector<int> class_of_owner(std::size_t(n), -1);
  out.occurrences.resize(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    int& c = class_of_owner[std::size_t(owner[std::size_t(i)])];
    if (c < 0) {
      c = int(out.classes.size());
      out.classes.push_back({structure_label(c), {}, -1, 0.0, 0, {}});
    }
    out.classes[std::size_t(c)].occurrences.push_back(i);
    PrimitiveOccurrence& o = out.occurrences[std::size_t(i)];
    o.start_s = segments[std::size_t(i)].start_s;
    o.end_s = segments[std::size_t(i)].end_s;
    o.class_index = c;
    o.features = features[std::size_t(i)];
  }
  for (PrimitiveClass& c : out.classes) {
    const std::vector<int>& members = c.occurrences;
    const std::size_t m = members.size();
    // Distances and mirror bits inside the class (m x m).
    std::vector<double> d(m * m, 0.0);
    std::vector<bool> mirrored(m * m, false);
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b) {
        d[a * m + b] = d[b * m + a] = distance.at(members[a], members[b]);
        mirrored[a * m + b] = mirrored[b * m + a] = mirrored_pair.at(members[a], members[b]) != 0;
      }
    double lowest = kInfinity;
    std::size_t typical = 0;
    for (std::size_t a = 0; a < m; ++a) {
      double sum = 0.0;
      for (std::size_t b = 0; b < m; ++b) sum += d[a * m + b];
      if (sum < lowest || a == 0) lowest = sum, typical = a;
    }
    c.typical = members[typical];
    // Mirrored against the typical example, then turned so that the first occurrence is not.
    const bool flip = mirrored[typical];  // the first occurrence (a = 0) against the typical
    double spread = 0.0;
    for (std::size_t a = 0; a < m; ++a) {
      PrimitiveOccurrence& o = out.occurrences[std::size_t(members[a])];
      o.mirrored = mirrored[a * m + typical] != flip;
      o.distance_m = a == typical ? 0.0 : d[a * m + typical];
      if (a != typical && std::isfinite(o.distance_m)) spread += o.distance_m;
    }
    c.spread_m = m > 1 ? spread / double(m - 1) : 0.0;
  }
  for (const PrimitiveOccurrence& o : out.occurrences) {
    if (!out.text.empty()) out.text += ' ';
    out.text += out.classes[std::size_t(o.class_index)].label;
    if (o.mirrored) out.text += '\'';
  }
  return out;
}

DanceStructure classify_primitives(const ProcessedMotion& motion,
                                   const std::vector<Segment>& segments, const BeatTrack* beats,
                                   const Parameters& parameters) {
  const double com_reference = median_com_height(motion);
  std::vector<PrimitiveFeatures> features;
  features.reserve(segments.size());
  for (const Segment& s : segments)
    features.push_back(sample(motion, s.start_s, s.end_s, beats, com_reference));
  return classify_features(features, segments, parameters);
}

}  // namespace kp
