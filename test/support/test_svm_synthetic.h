// Synthetic feature datasets for the SVM tests: one Gaussian cluster per class in a
// 9-D space with the scale of the thesis' distances (metres), reproducible from a seed.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "sign_hand/data/posture_dataset.h"

namespace sign_hand::core::test {

// `spread` is the per-feature standard deviation relative to the distance between cluster
// centres: small -> separable, ~0.5 -> overlapping classes with uncertain probabilities.
inline PostureDataset syntheticDataset(int classes, int per_class, double spread, unsigned seed,
                                       int dimension = 9) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> centre(0.02,
                                                0.12);  // 2..12 cm, like palm-fingertip distances
  PostureDataset d;
  d.feature_name = "thesis_distances_9d";
  d.feature_units = "m";
  d.dimension = dimension;
  std::vector<std::vector<double>> centres(classes, std::vector<double>(dimension));
  for (int c = 0; c < classes; ++c) {
    d.class_names.push_back("c" + std::to_string(c));
    for (double& v : centres[c]) v = centre(rng);
  }
  std::normal_distribution<double> noise(0.0, spread * 0.03);
  std::vector<double> x(dimension);
  // Interleaved classes, as frames of different postures interleave in a recording.
  for (int i = 0; i < per_class; ++i)
    for (int c = 0; c < classes; ++c) {
      for (int k = 0; k < dimension; ++k) x[k] = centres[c][k] + noise(rng);
      d.add(x.data(), c, i % 2 ? "s01" : "s02");
    }
  return d;
}

// Random query points spanning the data's range and a little beyond (both confident and
// ambiguous regions of the model).
inline std::vector<std::vector<double>> randomQueries(const PostureDataset& d, int count,
                                                      unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<double> lo(d.dimension, 1e9), hi(d.dimension, -1e9);
  for (std::size_t i = 0; i < d.size(); ++i)
    for (int k = 0; k < d.dimension; ++k) {
      lo[k] = std::min(lo[k], d.row(i)[k]);
      hi[k] = std::max(hi[k], d.row(i)[k]);
    }
  std::vector<std::vector<double>> out(count, std::vector<double>(d.dimension));
  for (auto& q : out)
    for (int k = 0; k < d.dimension; ++k) {
      const double margin = 0.1 * (hi[k] - lo[k]);
      q[k] = std::uniform_real_distribution<double>(lo[k] - margin, hi[k] + margin)(rng);
    }
  // Half of them near training points: where the model is confident.
  std::normal_distribution<double> jitter(0.0, 0.002);
  for (int i = 0; i < count / 2; ++i) {
    const double* r = d.row(static_cast<std::size_t>(rng() % d.size()));
    for (int k = 0; k < d.dimension; ++k) out[i][k] = r[k] + jitter(rng);
  }
  return out;
}

}  // namespace sign_hand::core::test
