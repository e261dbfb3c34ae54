// Labelled dynamic-gesture samples: what the dynamic classifiers (DTW, discrete HMM) train on.
#pragma once

#include <string>
#include <vector>

#include "sign_hand/dynamic/time_series.h"

namespace sign_hand::core {

// Upper bound on the classes of one dynamic model (the thesis has 10 gestures); the
// predictions carry per-class arrays of this size so that predicting never allocates.
constexpr int kMaxGestureClasses = 32;

struct GestureDataset {
  std::string feature_name;              // e.g. "gesture_directions_21d"
  int dimension = 0;                     // values per frame
  std::vector<std::string> class_names;  // label index -> name
  std::vector<TimeSeries> samples;       // pre-processed samples (gesture_preprocess.h)
  std::vector<int> labels;               // per sample, index into class_names

  std::size_t size() const { return samples.size(); }
  void add(TimeSeries sample, int label);
  std::vector<int> classCounts() const;
  // Sample indices of one class, in dataset order.
  std::vector<int> classSamples(int label) const;
};

// Throws std::invalid_argument naming `who` and the problem: no samples, 2..kMaxGestureClasses
// classes, labels in range, every sample `dimension` wide, non-empty and finite, and at least
// `min_per_class` samples in every class.
void checkGestureDataset(const GestureDataset& data, const std::string& who, int min_per_class);

}  // namespace sign_hand::core
