// Smooth random signals: white noise through two first-order low-pass stages, normalised to a
// unit standard deviation. Unlike a single stage (a random walk's jagged path) the result has
// a bounded derivative, which is what keeps a simulated held posture below a velocity gate.
#pragma once

#include "sign_hand/frame.h"
#include "sign_hand/sim/random.h"

namespace sign_hand::sim {

class SmoothNoise {
 public:
  // tau_s: correlation time; dt_s: the step. Starts from a draw of the stationary process.
  SmoothNoise(double tau_s, double dt_s, Rng& rng);
  double next(Rng& rng);
  double value() const { return out_ * norm_; }

 private:
  double a_ = 0.0;      // per-step decay
  double norm_ = 1.0;   // makes the output unit-variance
  double first_ = 0.0;  // first stage state (unit variance)
  double out_ = 0.0;    // second stage state
};

class SmoothNoise3 {
 public:
  SmoothNoise3(double tau_s, double dt_s, Rng& rng)
      : x_(tau_s, dt_s, rng), y_(tau_s, dt_s, rng), z_(tau_s, dt_s, rng) {}
  core::Vec3 next(Rng& rng) { return core::Vec3(x_.next(rng), y_.next(rng), z_.next(rng)); }

 private:
  SmoothNoise x_, y_, z_;
};

}  // namespace sign_hand::sim
