#include "sign_hand/dynamic/dtw_distance.h"

#include <algorithm>
#include <cstring>

// The kernels live here, not in the header, so that they are compiled once, inside the
// target clones below, with one summation order.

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

// kStride > 0: the stride known at compile time (the loop unrolls); 0: use `stride`.
template <int kStride = 0>
inline double squaredFrameDistance(const double* a, const double* b, int stride) {
  if (kStride > 0) stride = kStride;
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
template <int kStride = 0>
inline double squaredBoxDistance(const double* q, const double* lo, const double* hi, int stride) {
  if (kStride > 0) stride = kStride;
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

// Local cost of query frame q against template frame j (eq. 16).
template <int kStride>
inline double localCost(const double* q, const double* t, int stride, int j) {
  return __builtin_sqrt(squaredFrameDistance<kStride>(q, t + static_cast<std::size_t>(j) * stride, stride));
}

inline double min3(double a, double b, double c) {
  const double m = a < b ? a : b;
  return m < c ? m : c;
}

// The banded DP, two rows at a time. Each cell waits for its left neighbour (an add and a
// min, ~8 cycles), so one row is a serial chain; computing row i + 1 one column behind row i
// runs two independent chains side by side. Every cell is still evaluated with the same
// expression and the same inputs, so the results are bit-identical to a row-by-row DP.
//
// Row buffers are offset by one column so that column -1 (always +inf) needs no branch, and
// every buffer keeps +inf left of the window of the row it holds: windows only move right,
// so before a buffer takes a new row the stale cells left of the new window are reset, and
// cells right of it were never written.
template <bool kAbandon, int kStride>
__attribute__((always_inline)) inline double bandedDtw(const double* q, const double* t, int stride,
                                                       const DtwBand& band, const double* suffix, double abandon_above,
                                                       double scale, DtwRows* rows, double* bound_at_abandon) {
  const int m = band.rows;
  const int n = band.cols;
  rows->a.assign(n + 1, kInf);
  rows->b.assign(n + 1, kInf);
  rows->c.assign(n + 1, kInf);
  double* buf[3] = {rows->a.data(), rows->b.data(), rows->c.data()};
  int stored_lo[3] = {0, 0, 0};
  auto take = [&](int k, int lo) {
    for (int j = stored_lo[k]; j < lo; ++j) buf[k][j + 1] = kInf;
    stored_lo[k] = lo;
  };
  // True (and the bound recorded) when row `row`'s minimum proves the template cannot win.
  auto hopeless = [&](int row, double row_min) {
    if (!kAbandon) return false;
    const double bound = suffix ? row_min + suffix[row + 1] : row_min;
    if (!provablyWorse(bound, abandon_above, scale)) return false;
    if (bound_at_abandon) *bound_at_abandon = bound;
    return true;
  };
  // One cell from the row above and the left neighbour. The left neighbour is carried in a
  // register (it starts as the +inf left of the window): reloading it from the row just
  // stored would add a store-to-load forwarding delay to every step of the chain.
  auto cell = [&](const double* qi, int j, const double* up_row, double left) {
    return localCost<kStride>(qi, t, stride, j) + min3(up_row[j], up_row[j + 1], left);
  };

  // Row 0: only left steps from (0, 0).
  int p = 0;  // the buffer holding the last finished row
  {
    double* r = buf[0];
    double acc = 0.0, row_min = kInf;
    for (int j = 0; j <= band.hi[0]; ++j) {
      const double c = localCost<kStride>(q, t, stride, j);
      acc = j == 0 ? c : c + acc;
      r[j + 1] = acc;
      row_min = acc < row_min ? acc : row_min;
    }
    if (hopeless(0, row_min)) return kInf;
  }
  int i = 1;
  while (i < m) {
    const int ka = (p + 1) % 3, kb = (p + 2) % 3;
    const double* up = buf[p];
    double* ra = buf[ka];
    const int lo_a = band.lo[i], hi_a = band.hi[i];
    const double* qa = q + static_cast<std::size_t>(i) * stride;
    take(ka, lo_a);
    double min_a = kInf, left_a = kInf;
    if (i + 1 == m) {  // a last, unpaired row
      for (int j = lo_a; j <= hi_a; ++j) {
        const double d = cell(qa, j, up, left_a);
        ra[j + 1] = left_a = d;
        min_a = d < min_a ? d : min_a;
      }
      if (hopeless(i, min_a)) return kInf;
      p = ka;
      break;
    }
    double* rb = buf[kb];
    const int lo_b = band.lo[i + 1], hi_b = band.hi[i + 1];
    const double* qb = qa + stride;
    take(kb, lo_b);
    double min_b = kInf, left_b = kInf;
    for (int j = lo_a; j <= hi_b + 1; ++j) {
      if (j <= hi_a) {
        const double d = cell(qa, j, up, left_a);
        ra[j + 1] = left_a = d;
        min_a = d < min_a ? d : min_a;
      }
      const int jb = j - 1;  // row i + 1 needs row i up to column jb, done by now
      if (jb >= lo_b && jb <= hi_b) {
        const double d = cell(qb, jb, ra, left_b);
        rb[jb + 1] = left_b = d;
        min_b = d < min_b ? d : min_b;
      }
    }
    if (hopeless(i, min_a) || hopeless(i + 1, min_b)) return kInf;
    p = kb;
    i += 2;
  }
  return buf[p][n];
}

// Instantiates `call` with the stride as a compile-time constant for the common feature
// widths (the 21-D gesture feature pads to 24) so that the dimension loop unrolls, else with
// 0 (stride read at run time). A macro, not a lambda: a lambda would be compiled outside the
// AVX2 clone of its caller.
#define SIGN_HAND_WITH_STRIDE(stride, call) \
  switch (stride) {                         \
    case 4: return call(4);                 \
    case 8: return call(8);                 \
    case 12: return call(12);               \
    case 16: return call(16);               \
    case 24: return call(24);               \
    default: return call(0);                \
  }

template <int kStride>
__attribute__((always_inline)) inline double boundRows(const double* query, const double* envelope, int stride,
                                                       int rows, double best, double scale, double* row_bound) {
  double sum = 0.0;
  for (int i = 0; i < rows; ++i) {
    const double* lo = envelope + static_cast<std::size_t>(i) * 2 * stride;
    const double b = __builtin_sqrt(
        squaredBoxDistance<kStride>(query + static_cast<std::size_t>(i) * stride, lo, lo + stride, stride));
    row_bound[i] = b;
    sum += b;
    if (provablyWorse(sum, best, scale)) return sum;
  }
  return sum;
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
#define SIGN_HAND_CALL(S) bandedDtw<false, S>(query, tmpl, stride, band, nullptr, kInf, 1.0, rows, nullptr)
  SIGN_HAND_WITH_STRIDE(stride, SIGN_HAND_CALL)
#undef SIGN_HAND_CALL
}

SIGN_HAND_DTW_CLONES
double dtwDistanceAbandoning(const double* query, const double* tmpl, int stride, const DtwBand& band,
                             const double* suffix_bound, double abandon_above, double scale, DtwRows* rows,
                             double* bound_at_abandon) {
#define SIGN_HAND_CALL(S) \
  bandedDtw<true, S>(query, tmpl, stride, band, suffix_bound, abandon_above, scale, rows, bound_at_abandon)
  SIGN_HAND_WITH_STRIDE(stride, SIGN_HAND_CALL)
#undef SIGN_HAND_CALL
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
#define SIGN_HAND_CALL(S) boundRows<S>(query, envelope, stride, rows, best, scale, row_bound)
  SIGN_HAND_WITH_STRIDE(stride, SIGN_HAND_CALL)
#undef SIGN_HAND_CALL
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
