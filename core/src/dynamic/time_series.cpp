#include "sign_hand/dynamic/time_series.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sign_hand::core {

TimeSeries::TimeSeries(int length, int dims_in) : dims(dims_in) {
  if (length < 0 || dims_in < 0)
    throw std::invalid_argument("TimeSeries: negative length or dimension");
  data.assign(static_cast<std::size_t>(length) * static_cast<std::size_t>(dims_in), 0.0);
}

void TimeSeries::append(const double* values) { data.insert(data.end(), values, values + dims); }

bool TimeSeries::finite() const {
  // Branch-free so that it vectorises: |v| <= max fails exactly for NaN and infinities.
  bool ok = true;
  for (double v : data) ok &= std::fabs(v) <= std::numeric_limits<double>::max();
  return ok;
}

void blockAverage(const TimeSeries& series, int factor, TimeSeries* out) {
  if (factor < 1)
    throw std::invalid_argument("block average factor must be >= 1, is " + std::to_string(factor));
  const int m = series.length();
  const int d = series.dims;
  out->dims = d;
  if (factor == 1 || m < factor) {
    out->data.assign(series.data.begin(), series.data.end());
    return;
  }
  const int blocks = (m + factor - 1) / factor;
  out->data.assign(static_cast<std::size_t>(blocks) * d, 0.0);
  for (int b = 0; b < blocks; ++b) {
    const int first = b * factor;
    const int last = first + factor < m ? first + factor : m;
    double* o = out->frame(b);
    for (int t = first; t < last; ++t) {
      const double* f = series.frame(t);
      for (int k = 0; k < d; ++k) o[k] += f[k];
    }
    const double n = last - first;
    for (int k = 0; k < d; ++k) o[k] /= n;
  }
}

TimeSeries blockAverage(const TimeSeries& series, int factor) {
  TimeSeries out;
  blockAverage(series, factor, &out);
  return out;
}

const char* seriesNormalisationName(SeriesNormalisation n) {
  switch (n) {
    case SeriesNormalisation::kNone:
      return "none";
    case SeriesNormalisation::kOffsetFirstFrame:
      return "offset_first_frame";
    case SeriesNormalisation::kZNormalise:
      return "z_normalise";
    case SeriesNormalisation::kCentreExtent:
      return "centre_extent";
  }
  return "unknown";
}

SeriesNormalisation parseSeriesNormalisation(const std::string& name) {
  for (SeriesNormalisation n :
       {SeriesNormalisation::kNone, SeriesNormalisation::kOffsetFirstFrame,
        SeriesNormalisation::kZNormalise, SeriesNormalisation::kCentreExtent})
    if (name == seriesNormalisationName(n)) return n;
  throw std::invalid_argument("unknown series normalisation '" + name +
                              "' (known: none, offset_first_frame, z_normalise, centre_extent)");
}

void normaliseSeries(SeriesNormalisation n, TimeSeries* s, double min_std) {
  const int m = s->length();
  const int d = s->dims;
  if (m == 0) return;
  switch (n) {
    case SeriesNormalisation::kNone:
      return;
    case SeriesNormalisation::kOffsetFirstFrame: {
      // Frame 0 is subtracted last so that every frame sees the original first frame.
      for (int t = m - 1; t >= 0; --t) {
        double* f = s->frame(t);
        const double* first = s->frame(0);
        for (int k = 0; k < d; ++k) f[k] -= first[k];
      }
      return;
    }
    case SeriesNormalisation::kZNormalise: {
      for (int k = 0; k < d; ++k) {
        double mean = 0.0;
        for (int t = 0; t < m; ++t) mean += s->frame(t)[k];
        mean /= m;
        double var = 0.0;
        for (int t = 0; t < m; ++t) var += (s->frame(t)[k] - mean) * (s->frame(t)[k] - mean);
        const double sd = m > 1 ? std::sqrt(var / (m - 1)) : 0.0;
        const double scale = sd >= min_std ? 1.0 / sd : 1.0;
        for (int t = 0; t < m; ++t) s->frame(t)[k] = (s->frame(t)[k] - mean) * scale;
      }
      return;
    }
    case SeriesNormalisation::kCentreExtent: {
      double extent = 0.0;
      for (int k = 0; k < d; ++k) {
        double mean = 0.0, lo = s->frame(0)[k], hi = lo;
        for (int t = 0; t < m; ++t) {
          const double v = s->frame(t)[k];
          mean += v;
          lo = v < lo ? v : lo;
          hi = v > hi ? v : hi;
        }
        mean /= m;
        for (int t = 0; t < m; ++t) s->frame(t)[k] -= mean;
        extent = std::max(extent, hi - lo);
      }
      if (extent < min_std) return;
      const double scale = 1.0 / extent;
      for (double& v : s->data) v *= scale;
      return;
    }
  }
}

void resampleSeries(const TimeSeries& series, int length, TimeSeries* out) {
  if (length < 2)
    throw std::invalid_argument("resample length must be >= 2, is " + std::to_string(length));
  const int m = series.length();
  const int d = series.dims;
  if (m == 0) throw std::invalid_argument("resample: empty series");
  out->dims = d;
  out->data.resize(static_cast<std::size_t>(length) * d);
  for (int i = 0; i < length; ++i) {
    double* o = out->frame(i);
    if (m == 1) {
      std::copy_n(series.frame(0), d, o);
      continue;
    }
    // Position in the input, in exact integer steps: i (m - 1) / (length - 1).
    const long long num = static_cast<long long>(i) * (m - 1);
    const int j = static_cast<int>(num / (length - 1));
    const double w = static_cast<double>(num % (length - 1)) / (length - 1);
    const double* a = series.frame(j);
    if (w == 0.0) {
      std::copy_n(a, d, o);
      continue;
    }
    const double* b = series.frame(j + 1);
    for (int k = 0; k < d; ++k) o[k] = a[k] + w * (b[k] - a[k]);
  }
}

TimeSeries resampleSeries(const TimeSeries& series, int length) {
  TimeSeries out;
  resampleSeries(series, length, &out);
  return out;
}

}  // namespace sign_hand::core
