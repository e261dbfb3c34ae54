#include "sign_hand/sim/smooth_noise.h"

#include <cmath>

namespace sign_hand::sim {

SmoothNoise::SmoothNoise(double tau_s, double dt_s, Rng& rng) {
  a_ = tau_s > 0.0 ? std::exp(-dt_s / tau_s) : 0.0;
  // Var of the second stage fed by a unit-variance AR(1) with the same pole:
  // (1 - a)^2 (1 + a^2) / (1 - a^2)^2 = (1 + a^2) / (1 + a)^2.
  norm_ = (1.0 + a_) / std::sqrt(1.0 + a_ * a_);
  first_ = rng.normal();
  out_ = first_ / norm_;
}

double SmoothNoise::next(Rng& rng) {
  first_ = a_ * first_ + std::sqrt(1.0 - a_ * a_) * rng.normal();
  out_ = a_ * out_ + (1.0 - a_) * first_;
  return value();
}

}  // namespace sign_hand::sim
