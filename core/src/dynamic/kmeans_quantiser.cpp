#include "sign_hand/dynamic/kmeans_quantiser.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace sign_hand::core {
namespace {

double squaredDistance(const double* a, const double* b, int dims) {
  double s = 0.0;
  for (int k = 0; k < dims; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

}  // namespace

KMeansQuantiser::KMeansQuantiser(int dims, std::vector<double> centroids)
    : dims_(dims), centroids_(std::move(centroids)) {
  if (dims_ < 1 || centroids_.empty() || centroids_.size() % static_cast<std::size_t>(dims_) != 0)
    throw std::invalid_argument(
        "k-means quantiser: centroids do not form whole rows of the dimension");
  for (double v : centroids_)
    if (!std::isfinite(v))
      throw std::invalid_argument("k-means quantiser: non-finite centroid value");
}

int KMeansQuantiser::quantise(const double* frame) const {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (int c = 0; c < clusters(); ++c) {
    const double d = squaredDistance(frame, centroid(c), dims_);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

KMeansQuantiser KMeansQuantiser::train(const double* points, int count, int dims, int k,
                                       std::uint32_t seed, int max_iterations) {
  if (dims < 1) throw std::invalid_argument("k-means: dimension must be positive");
  if (k < 1 || k > count)
    throw std::invalid_argument("k-means: " + std::to_string(k) +
                                " clusters need at least as many points, have " +
                                std::to_string(count));
  for (std::size_t i = 0; i < static_cast<std::size_t>(count) * dims; ++i)
    if (!std::isfinite(points[i])) throw std::invalid_argument("k-means: non-finite point value");
  auto point = [&](int i) { return points + static_cast<std::size_t>(i) * dims; };

  // k-means++: the first centroid uniformly, each next one with probability proportional to
  // the squared distance to the nearest centroid chosen so far.
  std::mt19937 rng(seed);
  std::vector<double> centroids;
  centroids.reserve(static_cast<std::size_t>(k) * dims);
  std::vector<double> nearest(count, std::numeric_limits<double>::infinity());
  int first = std::uniform_int_distribution<int>(0, count - 1)(rng);
  centroids.insert(centroids.end(), point(first), point(first) + dims);
  for (int c = 1; c < k; ++c) {
    const double* last = centroids.data() + static_cast<std::size_t>(c - 1) * dims;
    double total = 0.0;
    for (int i = 0; i < count; ++i) {
      nearest[i] = std::min(nearest[i], squaredDistance(point(i), last, dims));
      total += nearest[i];
    }
    int chosen = 0;
    if (total > 0.0) {
      double r = std::uniform_real_distribution<double>(0.0, total)(rng);
      for (chosen = 0; chosen < count - 1; ++chosen) {
        r -= nearest[chosen];
        if (r < 0.0) break;
      }
    } else {
      chosen = std::uniform_int_distribution<int>(0, count - 1)(rng);  // all points coincide
    }
    centroids.insert(centroids.end(), point(chosen), point(chosen) + dims);
  }

  KMeansQuantiser q;
  q.dims_ = dims;
  q.centroids_ = std::move(centroids);
  std::vector<int> assignment(count, -1);
  std::vector<double> sums(static_cast<std::size_t>(k) * dims);
  std::vector<int> sizes(k);
  for (int iter = 1; iter <= max_iterations; ++iter) {
    bool changed = false;
    for (int i = 0; i < count; ++i) {
      const int c = q.quantise(point(i));
      changed = changed || c != assignment[i];
      assignment[i] = c;
    }
    q.iterations_ = iter;
    if (!changed) break;
    std::fill(sums.begin(), sums.end(), 0.0);
    std::fill(sizes.begin(), sizes.end(), 0);
    for (int i = 0; i < count; ++i) {
      ++sizes[assignment[i]];
      for (int d = 0; d < dims; ++d)
        sums[static_cast<std::size_t>(assignment[i]) * dims + d] += point(i)[d];
    }
    for (int c = 0; c < k; ++c) {
      double* centre = q.centroids_.data() + static_cast<std::size_t>(c) * dims;
      if (sizes[c] > 0) {
        for (int d = 0; d < dims; ++d)
          centre[d] = sums[static_cast<std::size_t>(c) * dims + d] / sizes[c];
        continue;
      }
      // Empty cluster: move it to the point worst served by its current centroid.
      int worst = 0;
      double worst_d = -1.0;
      for (int i = 0; i < count; ++i) {
        const double d = squaredDistance(point(i), q.centroid(assignment[i]), dims);
        if (d > worst_d) {
          worst_d = d;
          worst = i;
        }
      }
      std::copy(point(worst), point(worst) + dims, centre);
      assignment[worst] = c;
    }
  }
  return q;
}

}  // namespace sign_hand::core
