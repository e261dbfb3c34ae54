#include "sign_hand/eval/similar_sample_groups.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace sign_hand::eval {
namespace {

using Point = std::vector<double>;

// The sample's mean frame and each dimension's extent (max - min over time).
Point describe(const core::TimeSeries& s) {
  const int d = s.dims, n = s.length();
  Point p(2 * static_cast<std::size_t>(d), 0.0);
  for (int j = 0; j < d; ++j) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0.0;
    for (int t = 0; t < n; ++t) {
      const double v = s.frame(t)[j];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      sum += v;
    }
    p[j] = n > 0 ? sum / n : 0.0;
    p[d + j] = n > 0 ? hi - lo : 0.0;
  }
  return p;
}

double distance2(const Point& a, const Point& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return s;
}

// k-means (k-means++ start, fixed seed) of `points`; returns each point's cluster, the
// clusters numbered by their first member so the numbering does not depend on the start.
std::vector<int> kmeans(const std::vector<Point>& points, int k) {
  std::mt19937_64 rng(1);
  std::vector<Point> centres{points[0]};
  std::vector<double> d2(points.size());
  while (static_cast<int>(centres.size()) < k) {
    double total = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      d2[i] = std::numeric_limits<double>::infinity();
      for (const Point& c : centres) d2[i] = std::min(d2[i], distance2(points[i], c));
      total += d2[i];
    }
    if (!(total > 0.0)) break;  // fewer distinct points than clusters
    double r = std::uniform_real_distribution<double>(0.0, total)(rng);
    std::size_t pick = 0;
    while (pick + 1 < points.size() && (r -= d2[pick]) > 0.0) ++pick;
    centres.push_back(points[pick]);
  }
  std::vector<int> of(points.size(), 0);
  for (int iteration = 0; iteration < 50; ++iteration) {
    bool moved = false;
    for (std::size_t i = 0; i < points.size(); ++i) {
      int best = 0;
      for (std::size_t c = 1; c < centres.size(); ++c)
        if (distance2(points[i], centres[c]) < distance2(points[i], centres[best]))
          best = static_cast<int>(c);
      moved |= best != of[i];
      of[i] = best;
    }
    if (!moved && iteration > 0) break;
    for (std::size_t c = 0; c < centres.size(); ++c) {
      Point mean(points[0].size(), 0.0);
      int count = 0;
      for (std::size_t i = 0; i < points.size(); ++i)
        if (of[i] == static_cast<int>(c)) {
          for (std::size_t j = 0; j < mean.size(); ++j) mean[j] += points[i][j];
          ++count;
        }
      if (count == 0) continue;
      for (double& v : mean) v /= count;
      centres[c] = mean;
    }
  }
  std::vector<int> renumber(centres.size(), -1);
  int next = 0;
  for (int& c : of) {
    if (renumber[c] < 0) renumber[c] = next++;
    c = renumber[c];
  }
  return of;
}

}  // namespace

std::vector<std::string> similarSampleGroups(const core::GestureDataset& data, int groups) {
  if (groups < 2) throw std::invalid_argument("similar sample groups: groups must be >= 2");
  std::vector<std::string> out(data.size());
  if (static_cast<int>(data.size()) < 2 * groups) {
    for (std::size_t i = 0; i < data.size(); ++i)
      out[i] = "similar_" + std::to_string(static_cast<int>(i) % groups);
    return out;
  }
  std::vector<Point> points;
  for (const core::TimeSeries& s : data.samples) points.push_back(describe(s));
  // Standardised over the file: place and size in units of their spread.
  for (std::size_t j = 0; j < points[0].size(); ++j) {
    double mean = 0.0, var = 0.0;
    for (const Point& p : points) mean += p[j];
    mean /= points.size();
    for (const Point& p : points) var += (p[j] - mean) * (p[j] - mean);
    const double sd = std::sqrt(var / points.size());
    for (Point& p : points) p[j] = sd > 0.0 ? (p[j] - mean) / sd : 0.0;
  }
  const std::vector<int> group = kmeans(points, groups);
  for (std::size_t i = 0; i < data.size(); ++i) out[i] = "similar_" + std::to_string(group[i]);
  return out;
}

}  // namespace sign_hand::eval
