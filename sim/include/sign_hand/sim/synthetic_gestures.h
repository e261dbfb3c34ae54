// Synthetic gesture-like time series for tests and benchmarks of the dynamic classifiers.
//
// Each class has a prototype trajectory: every dimension a smooth sum of a few random
// sinusoids over the gesture (like a finger direction component bending and returning).
// A sample of the class is the prototype under a random monotone time warp, at a random
// length, plus white noise. Deterministic for a seed.
#pragma once

#include <cstdint>

#include "sign_hand/dynamic/gesture_dataset.h"

namespace sign_hand::sim {

struct SyntheticGestureOptions {
  int classes = 10;
  int samples_per_class = 10;
  int dims = 21;
  int min_length = 25;  // thesis 5.2: 25..30 frames after pre-processing
  int max_length = 30;
  double amplitude = 1.0;  // of the prototype sinusoids
  double warp = 0.15;      // strength of the time warp (0 = none; |warp| < 1 stays monotone)
  double noise = 0.05;     // standard deviation of the per-value noise
  std::uint32_t seed = 1;
};

// class_names "g0", "g1", ...; feature_name "synthetic".
core::GestureDataset makeSyntheticGestures(const SyntheticGestureOptions& options);

}  // namespace sign_hand::sim
