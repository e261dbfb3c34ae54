#include "sign_hand/sim/synthetic_gestures.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace sign_hand::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kHarmonics = 3;

struct Prototype {
  // Per dimension and harmonic: amplitude, frequency (cycles per gesture), phase.
  std::vector<double> a, f, phase, offset;
  int dims = 0;
  double at(int d, double u) const {  // u in [0, 1]
    double v = offset[d];
    for (int h = 0; h < kHarmonics; ++h) {
      const std::size_t i = static_cast<std::size_t>(d) * kHarmonics + h;
      v += a[i] * std::sin(2.0 * kPi * f[i] * u + phase[i]);
    }
    return v;
  }
};

}  // namespace

core::GestureDataset makeSyntheticGestures(const SyntheticGestureOptions& o) {
  if (o.classes < 1 || o.samples_per_class < 1 || o.dims < 1 || o.min_length < 1 ||
      o.max_length < o.min_length)
    throw std::invalid_argument("synthetic gestures: invalid options");
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_int_distribution<int> length(o.min_length, o.max_length);

  core::GestureDataset data;
  data.feature_name = "synthetic";
  data.dimension = o.dims;
  for (int c = 0; c < o.classes; ++c) data.class_names.push_back("g" + std::to_string(c));

  std::vector<Prototype> prototypes(o.classes);
  for (Prototype& p : prototypes) {
    p.dims = o.dims;
    for (int d = 0; d < o.dims; ++d) {
      p.offset.push_back(o.amplitude * (2.0 * unit(rng) - 1.0));
      for (int h = 0; h < kHarmonics; ++h) {
        p.a.push_back(o.amplitude * unit(rng) / (h + 1));
        p.f.push_back(0.5 + h + unit(rng));
        p.phase.push_back(2.0 * kPi * unit(rng));
      }
    }
  }
  for (int c = 0; c < o.classes; ++c) {
    for (int s = 0; s < o.samples_per_class; ++s) {
      const int n = length(rng);
      // Monotone warp u -> u + w sin(pi u) sin(...) keeps the ends fixed.
      const double w = o.warp * (2.0 * unit(rng) - 1.0);
      core::TimeSeries ts(n, o.dims);
      for (int t = 0; t < n; ++t) {
        const double u = n > 1 ? static_cast<double>(t) / (n - 1) : 0.0;
        const double warped = u + w * std::sin(kPi * u) / kPi;
        for (int d = 0; d < o.dims; ++d)
          ts.frame(t)[d] = prototypes[c].at(d, warped) + o.noise * gauss(rng);
      }
      data.add(std::move(ts), c);
    }
  }
  return data;
}

}  // namespace sign_hand::sim
