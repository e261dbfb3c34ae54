// This whole file is compiled without errno for sqrt: the arguments are sums of squares,
// never negative, and without errno the sqrt loops vectorise. The pragma precedes the
// includes so that every inline function used here carries the same flags (GCC does not
// inline across differing optimisation attributes). The kernels live in this file, not the
// header, for the same reason.
#pragma GCC optimize("no-math-errno")

#include "sign_hand/dynamic/dtw_distance.h"

#include <algorithm>
#include <cstring>

// The DP and bound entry points are cloned for AVX2 on x86-64 (ifunc dispatch at load time).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SIGN_HAND_DTW_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SIGN_HAND_DTW_CLONES
#endif

namespace sign_hand::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Four-lane double vectors (GCC/Clang vector extensions): the summation order is fixed by
// this code on every target. They never cross a non-inlined call, so the psABI note about
// passing 32-byte vectors without AVX does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"
typedef double Lanes __attribute__((vector_size(32)));

inline Lanes load(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline double squaredFrameDistance(const double* a, const double* b, int stride) {
  Lanes s = {0.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < stride; k += kDtwLanes) {
    const Lanes d = load(a + k) - load(b + k);
    s += d * d;
  }
  return (s[0] + s[1]) + (s[2] + s[3]);
}

// Same order as squaredFrameDistance(). Per lane the gap is max(q - hi, lo - q, 0): never
// larger than |q - t| for a t in [lo, hi], also when rounded (rounded subtraction is
// monotone), so the result never exceeds squaredFrameDistance(q, t).
inline double squaredBoxDistance(const double* q, const double* lo, const double* hi, int stride) {
  Lanes s = {0.0, 0.0, 0.0, 0.0};
  const Lanes zero = {0.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < stride; k += kDtwLanes) {
    const Lanes x = load(q + k);
    const Lanes above = x - load(hi + k), below = load(lo + k) - x;
    Lanes g = above > below ? above : below;
    g = g > zero ? g : zero;
    s += g * g;
  }
  return (s[0] + s[1]) + (s[2] + s[3]);
}

// Local costs of query frame q against template columns [lo, hi], into cost[lo..hi].
__attribute__((always_inline)) inline void rowCosts(const double* q, const double* t, int stride, int lo, int hi,
                                                    double* cost) {
  for (int j = lo; j <= hi; ++j) cost[j] = squaredFrameDistance(q, t + static_cast<std::size_t>(j) * stride, stride);
  for (int j = lo; j <= hi; ++j) cost[j] = __builtin_sqrt(cost[j]);
}

inline double min3(double a, double b, double c) {
  const double m = a < b ? a : b;
  return m < c ? m : c;
}

// The banded DP. Row buffers are offset by one column so that column -1 (always +inf) needs
// no branch. Cells of a buffer outside the row's window must read +inf: windows only move
// right, so when a buffer is reused two rows later, the stale cells left of the new window
// are reset and the ones right of it were never written.
template <bool kAbandon>
__attribute__((always_inline)) inline double bandedDtw(const double* q, const double* t, int stride,
                                                       const DtwBand& band, const double* suffix, double abandon_above,
                                                       double scale, DtwRows* rows, double* bound_at_abandon) {
  const int m = band.rows;
  const int n = band.cols;
  rows->a.assign(n + 1, kInf);
  rows->b.assign(n + 1, kInf);
  rows->cost.resize(n);
  double* cost = rows->cost.data();
  double* prev = rows->a.data();
  double* cur = rows->b.data();

  // Row 0: only left steps from (0, 0).
  {
    const int hi = band.hi[0];
    rowCosts(q, t, stride, 0, hi, cost);
    double acc = cost[0];
    cur[1] = acc;
    for (int j = 1; j <= hi; ++j) {
      acc = cost[j] + acc;
      cur[j + 1] = acc;
    }
    if (kAbandon) {
      double row_min = cur[1];
      for (int j = 1; j <= hi; ++j) row_min = std::min(row_min, cur[j + 1]);
      const double bound = suffix ? row_min + suffix[1] : row_min;
      if (provablyWorse(bound, abandon_above, scale)) {
        if (bound_at_abandon) *bound_at_abandon = bound;
        return kInf;
      }
    }
  }
  int lo_two_back = 0;
  for (int i = 1; i < m; ++i) {
    std::swap(prev, cur);
    const int lo = band.lo[i];
    const int hi = band.hi[i];
    for (int j = lo_two_back; j < lo; ++j) cur[j + 1] = kInf;
    rowCosts(q + static_cast<std::size_t>(i) * stride, t, stride, lo, hi, cost);
    double row_min = kInf;
    for (int j = lo; j <= hi; ++j) {
      const double d = cost[j] + min3(prev[j], prev[j + 1], cur[j]);
      cur[j + 1] = d;
      if (kAbandon) row_min = d < row_min ? d : row_min;
    }
    if (kAbandon) {
      const double bound = suffix ? row_min + suffix[i + 1] : row_min;
      if (provablyWorse(bound, abandon_above, scale)) {
        if (bound_at_abandon) *bound_at_abandon = bound;
        return kInf;
      }
    }
    lo_two_back = band.lo[i - 1];
  }
  return cur[n];
}

}  // namespace

void padFrames(const double* frames, int length, int dims, std::vector<double>* out) {
  const int stride = paddedStride(dims);
  out->assign(static_cast<std::size_t>(length) * stride, 0.0);
  for (int t = 0; t < length; ++t)
    std::memcpy(out->data() + static_cast<std::size_t>(t) * stride, frames + static_cast<std::size_t>(t) * dims,
                sizeof(double) * dims);
}

double frameDistance(const double* a, const double* b, int stride) {
  return __builtin_sqrt(squaredFrameDistance(a, b, stride));
}

double boxDistance(const double* q, const double* lo, const double* hi, int stride) {
  return __builtin_sqrt(squaredBoxDistance(q, lo, hi, stride));
}

SIGN_HAND_DTW_CLONES
double dtwDistance(const double* query, const double* tmpl, int stride, const DtwBand& band, DtwRows* rows) {
  return bandedDtw<false>(query, tmpl, stride, band, nullptr, kInf, 1.0, rows, nullptr);
}

SIGN_HAND_DTW_CLONES
double dtwDistanceAbandoning(const double* query, const double* tmpl, int stride, const DtwBand& band,
                             const double* suffix_bound, double abandon_above, double scale, DtwRows* rows,
                             double* bound_at_abandon) {
  return bandedDtw<true>(query, tmpl, stride, band, suffix_bound, abandon_above, scale, rows, bound_at_abandon);
}

void templateEnvelope(const double* tmpl, int stride, const DtwBand& band, std::vector<double>* out) {
  out->resize(static_cast<std::size_t>(band.rows) * 2 * stride);
  for (int i = 0; i < band.rows; ++i) {
    double* lo = out->data() + static_cast<std::size_t>(i) * 2 * stride;
    double* hi = lo + stride;
    const double* first = tmpl + static_cast<std::size_t>(band.lo[i]) * stride;
    std::memcpy(lo, first, sizeof(double) * stride);
    std::memcpy(hi, first, sizeof(double) * stride);
    for (int j = band.lo[i] + 1; j <= band.hi[i]; ++j) {
      const double* f = tmpl + static_cast<std::size_t>(j) * stride;
      for (int k = 0; k < stride; ++k) {
        lo[k] = f[k] < lo[k] ? f[k] : lo[k];
        hi[k] = f[k] > hi[k] ? f[k] : hi[k];
      }
    }
  }
}

SIGN_HAND_DTW_CLONES
double lowerBoundKeogh(const double* query, const double* envelope, int stride, int rows, double best, double scale,
                       double* row_bound) {
  double sum = 0.0;
  for (int i = 0; i < rows; ++i) {
    const double* lo = envelope + static_cast<std::size_t>(i) * 2 * stride;
    const double b = __builtin_sqrt(squaredBoxDistance(query + static_cast<std::size_t>(i) * stride, lo, lo + stride, stride));
    row_bound[i] = b;
    sum += b;
    if (provablyWorse(sum, best, scale)) return sum;
  }
  return sum;
}

SIGN_HAND_DTW_CLONES
double blockBoundKey(const double* means, const double* boxes, const int* count, int blocks, int stride) {
  double key = 0.0;
  for (int b = 0; b < blocks; ++b) {
    const double* lo = boxes + static_cast<std::size_t>(b) * 2 * stride;
    key += count[b] * __builtin_sqrt(squaredBoxDistance(means + static_cast<std::size_t>(b) * stride, lo, lo + stride, stride));
  }
  return key;
}

}  // namespace sign_hand::core
