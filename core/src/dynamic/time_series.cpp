#include "sign_hand/dynamic/time_series.h"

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
  }
  return "unknown";
}

SeriesNormalisation parseSeriesNormalisation(const std::string& name) {
  for (SeriesNormalisation n : {SeriesNormalisation::kNone, SeriesNormalisation::kOffsetFirstFrame,
                                SeriesNormalisation::kZNormalise})
    if (name == seriesNormalisationName(n)) return n;
  throw std::invalid_argument("unknown series normalisation '" + name +
                              "' (known: none, offset_first_frame, z_normalise)");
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
  }
}

}  // namespace sign_hand::core
