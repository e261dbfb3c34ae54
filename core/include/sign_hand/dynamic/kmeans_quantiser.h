// Vector quantisation for the discrete HMM (thesis 5.4.1, 5.6.2: "the quantization of the
// N-dimensional vector into a one-dimensional discrete value ... such as the K-means
// algorithm"): each frame becomes the index of its nearest of k centroids.
//
// Training is Lloyd's algorithm from a k-means++ start (seeded, so deterministic); a cluster
// that loses all its points is re-seeded at the point farthest from its centroid.
#pragma once

#include <cstdint>
#include <vector>

namespace sign_hand::core {

class KMeansQuantiser {
 public:
  KMeansQuantiser() = default;
  // From stored centroids (clusters x dims, row-major). Throws std::invalid_argument if the
  // sizes disagree or a value is not finite.
  KMeansQuantiser(int dims, std::vector<double> centroids);

  // points: count x dims, row-major. Throws std::invalid_argument unless 1 <= k <= count and
  // every value is finite.
  static KMeansQuantiser train(const double* points, int count, int dims, int k, std::uint32_t seed,
                               int max_iterations = 100);

  // Index of the nearest centroid (squared Euclidean; ties to the lower index).
  int quantise(const double* frame) const;

  int clusters() const { return dims_ > 0 ? static_cast<int>(centroids_.size() / dims_) : 0; }
  int dims() const { return dims_; }
  const double* centroid(int c) const {
    return centroids_.data() + static_cast<std::size_t>(c) * dims_;
  }
  const std::vector<double>& centroids() const { return centroids_; }
  // Iterations Lloyd's algorithm ran before the assignment stopped changing.
  int iterations() const { return iterations_; }

 private:
  int dims_ = 0;
  std::vector<double> centroids_;
  int iterations_ = 0;
};

}  // namespace sign_hand::core
