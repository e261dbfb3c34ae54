// What a posture classifier says about one feature vector.
//
// Fixed-size so that the per-frame path (classifier node, 100+ Hz) never allocates: the
// probabilities live in the struct, indexed like the model's classNames().
#pragma once

#include <array>

namespace sign_hand::core {

// Upper bound on the classes of one model. The thesis' largest set (HRI) has 19; 32 leaves
// room for a larger alphabet while keeping the fast SVM's stack buffers small.
constexpr int kMaxPostureClasses = 32;

struct Prediction {
  int label = -1;           // index into classNames(): the most probable class, set even
                            // when rejected so callers can log what was nearly recognised;
                            // -1 only when there was nothing to classify (non-finite input)
  double confidence = 0.0;  // probability[label]
  bool rejected = true;     // confidence below the model's rejection threshold (thesis: 0.8)
  int class_count = 0;      // number of valid entries in probability
  std::array<double, kMaxPostureClasses> probability{};  // per class, sums to 1
};

}  // namespace sign_hand::core
