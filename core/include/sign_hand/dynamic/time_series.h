// A multivariate time series: one gesture sample, frames x dimensions, row-major and
// contiguous (frame t occupies data[t * dims .. t * dims + dims)).
//
// Also the series-level transforms the dynamic classifiers share: GRT's "smoothing"
// (block averaging, which shortens the series) and the per-sample normalisations of the DTW.
#pragma once

#include <string>
#include <vector>

namespace sign_hand::core {

struct TimeSeries {
  int dims = 0;
  std::vector<double> data;  // length() * dims values

  TimeSeries() = default;
  // `length` frames of `dims` zeros.
  TimeSeries(int length, int dims);

  int length() const {
    return dims > 0 ? static_cast<int>(data.size() / static_cast<std::size_t>(dims)) : 0;
  }
  bool empty() const { return data.empty(); }
  const double* frame(int t) const { return data.data() + static_cast<std::size_t>(t) * dims; }
  double* frame(int t) { return data.data() + static_cast<std::size_t>(t) * dims; }
  // Appends one frame of `dims` values.
  void append(const double* values);
  // True if every value is finite.
  bool finite() const;
};

// GRT DTW/HMM "smoothing" / "downsampling" by `factor` (thesis 5.6: 5): each output frame is
// the mean of `factor` consecutive input frames; a partial block at the end is averaged on its
// own and kept. factor 1, or a series shorter than factor, is returned unchanged (as GRT).
// Throws std::invalid_argument for factor < 1.
TimeSeries blockAverage(const TimeSeries& series, int factor);
// Allocation-free form: writes into *out (resized; reuses its capacity).
void blockAverage(const TimeSeries& series, int factor, TimeSeries* out);

// How each sample is normalised before DTW matching (training templates and queries alike).
enum class SeriesNormalisation {
  kNone = 0,
  kOffsetFirstFrame,  // subtract the first frame (GRT offsetUsingFirstSample): position-free
  kZNormalise,        // per dimension: subtract the mean, divide by the standard deviation
  // Subtract the sample's mean frame, then divide every value by the sample's spatial extent
  // (the largest max - min over time of any one dimension): free of where the movement
  // happens and how large it is, with its shape (the ratios between dimensions) kept. What
  // data from elsewhere needs (issue 10: other people, other devices, other units).
  kCentreExtent,
};
const char* seriesNormalisationName(SeriesNormalisation n);
// Throws std::invalid_argument for an unknown name.
SeriesNormalisation parseSeriesNormalisation(const std::string& name);

// Normalises in place. centre_extent leaves a sample whose extent is below `min_std`
// centred only (a motionless sample has no shape to scale). z-normalisation uses the sample
// standard deviation (n - 1, as GRT) and only centres a dimension whose deviation is below
// `min_std` (constant dimensions, e.g. a palm normal that does not rotate, would otherwise be
// divided by ~0 and turn into noise).
void normaliseSeries(SeriesNormalisation n, TimeSeries* series, double min_std = 1e-6);

// The series resampled to `length` frames by linear interpolation in time, first and last
// frames kept (frame i of the result is at position i (M-1)/(length-1) of the input). A
// one-frame input is repeated. Throws std::invalid_argument for length < 2 or an empty
// series. Allocation-free form: writes into *out (reuses its capacity; out != &series).
TimeSeries resampleSeries(const TimeSeries& series, int length);
void resampleSeries(const TimeSeries& series, int length, TimeSeries* out);

}  // namespace sign_hand::core
