#pragma GCC diagnostic ignored "-Wpsabi"

#include "sign_hand/dynamic/dtw_distance.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <string>

// The kernels live here, not in the header, so that they are compiled once per instruction
// set below, with one summation order.
//
// Instruction sets. On x86-64 (GCC) every kernel is compiled three times: for the baseline
// (SSE2) and, under `#pragma GCC target`, for AVX2 and AVX-512F, picked once at run time. The
// kernels are written with vectors whose summation order is fixed by the code, and no target
// contracts a * b + c into an FMA, so all compute bit-identical results (test_dtw_distance
// checks every instruction set the machine has). The square roots of four or eight cells are
// one vector instruction (two xmm sqrts on SSE2): scalar sqrt was the most expensive step of
// a cell. AVX-512 computes the DP's local costs eight cells per vector.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SIGN_HAND_DTW_X86 1
#include <immintrin.h>
#endif

namespace sign_hand::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Four-lane double vectors (GCC/Clang vector extensions). They never cross a non-inlined
// call, so the psABI note about passing 32-byte vectors without AVX does not apply (it is
// silenced at the top of the file: GCC reports it without a location).
typedef double Lanes __attribute__((vector_size(32)));

inline Lanes load(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, const Lanes& v) { std::memcpy(p, &v, sizeof v); }

// Correctly rounded square root of every lane (IEEE sqrt: monotone, and identical on every
// instruction set).
struct BaseIsa {
  static constexpr bool kWide = false;
  typedef Lanes Wide;
  static inline void sqrtWide(Lanes* x) { sqrt4(x); }
  static inline void sqrt4(Lanes* v) {
    Lanes& x = *v;
#ifdef SIGN_HAND_DTW_X86
    __m128d lo, hi;
    std::memcpy(&lo, &x, sizeof lo);
    std::memcpy(&hi, reinterpret_cast<const char*>(&x) + sizeof lo, sizeof hi);
    lo = _mm_sqrt_pd(lo);
    hi = _mm_sqrt_pd(hi);
    std::memcpy(&x, &lo, sizeof lo);
    std::memcpy(reinterpret_cast<char*>(&x) + sizeof lo, &hi, sizeof hi);
#else
    for (int l = 0; l < kDtwLanes; ++l) x[l] = __builtin_sqrt(x[l]);
#endif
  }
};

// ---------------------------------------------------------------------------------------------
// Distances of one frame (row layout), for the row-layout API.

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

// The gap of one value to [lo, hi], per lane: max(x - hi, lo - x, 0). Never larger than
// |x - t| for a t in [lo, hi], also when rounded (rounded subtraction is monotone).
inline Lanes boxGap(const double* x, const double* lo, const double* hi) {
  const Lanes zero = {0.0, 0.0, 0.0, 0.0};
  const Lanes v = load(x);
  const Lanes above = v - load(hi), below = load(lo) - v;
  const Lanes g = above > below ? above : below;
  return g > zero ? g : zero;
}

// Same order as squaredFrameDistance(), so the result never exceeds squaredFrameDistance(q,
// t) for a t inside the box.
template <int kStride = 0>
inline double squaredBoxDistance(const double* q, const double* lo, const double* hi, int stride) {
  if (kStride > 0) stride = kStride;
  Lanes s = {0.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < stride; k += kDtwLanes) {
    const Lanes g = boxGap(q + k, lo + k, hi + k);
    s += g * g;
  }
  return (s[0] + s[1]) + (s[2] + s[3]);
}

inline double min3(double a, double b, double c) {
  const double m = a < b ? a : b;
  return m < c ? m : c;
}

// ---------------------------------------------------------------------------------------------
// The kernels, per instruction set.
//
// The summation order of every squared distance below is the one of squaredFrameDistance():
// value k goes to accumulator k % 4, in increasing k, and the result is (s0 + s1) + (s2 + s3).
// Four cells (or four rows) are computed side by side, one per lane, instead of four values
// of one cell; a padding value would only add +0 (exact), so skipping it changes nothing.
// Hence every local cost and every box distance is bit-identical to the row-layout functions
// (frameDistance(), boxDistance()), and the bound <= cost argument of dtw_distance.h holds
// unchanged.

// The squared distances of G groups of cells at once, one cell per lane of V (four or eight
// doubles): group g's value k is at(g, k), the other side's value k the broadcast other(k)
// (loaded once per k for all groups).
template <int kDims, int G, class V, class A, class B>
__attribute__((always_inline)) inline void squaredDistances(int dims, A&& at, B&& other, V* out) {
  if (kDims > 0) dims = kDims;
  V s[G][4];
  for (int g = 0; g < G; ++g) s[g][0] = s[g][1] = s[g][2] = s[g][3] = V{};
  // Every index into s is a compile-time constant once the fixed-count loops unroll, so the
  // accumulators live in registers.
  auto step = [&](int k, int r) {
    const double x = other(k + r);
    for (int g = 0; g < G; ++g) {
      const V d = x - at(g, k + r);
      s[g][r] += d * d;
    }
  };
  int k = 0;
  for (; k + 4 <= dims; k += 4)
    for (int r = 0; r < 4; ++r) step(k, r);
  for (int r = 0; r < 3; ++r)
    if (k + r < dims) step(k, r);
  for (int g = 0; g < G; ++g) out[g] = (s[g][0] + s[g][1]) + (s[g][2] + s[g][3]);
}

// Squared box distances of four points at once: value k of the four points at x[4 k], of
// their boxes' lower and upper corners at e[8 k] and e[8 k + 4] (the row-group layout).
template <int kDims>
__attribute__((always_inline)) inline Lanes squaredGap4(int dims, const double* x,
                                                        const double* e) {
  if (kDims > 0) dims = kDims;
  Lanes s[4];
  s[0] = s[1] = s[2] = s[3] = Lanes{0.0, 0.0, 0.0, 0.0};
  // Compile-time indices into s once the fixed-count loops unroll (see squaredDistances()).
  auto step = [&](int k, int r) {
    const double* b = e + (k + r) * 2 * kDtwLanes;
    const Lanes g = boxGap(x + (k + r) * kDtwLanes, b, b + kDtwLanes);
    s[r] += g * g;
  };
  int k = 0;
  for (; k + 4 <= dims; k += 4)
    for (int r = 0; r < 4; ++r) step(k, r);
  for (int r = 0; r < 3; ++r)
    if (k + r < dims) step(k, r);
  return (s[0] + s[1]) + (s[2] + s[3]);
}

template <class Isa, int kDims>
struct Kernels {
  // Local costs (eq. 16) of query frame q against template columns lo..hi, 2 x 8 or 2 x 4
  // columns at a time, then 8 or 4 (the last group may run up to seven columns past hi:
  // columnStride() leaves room).
  static __attribute__((always_inline)) inline void rowCosts(const double* q, const double* cols,
                                                             int ld, int dims, int lo, int hi,
                                                             double* out) {
    auto other = [&](int k) { return q[k]; };
    int j = lo;
    if constexpr (Isa::kWide) {
      typedef typename Isa::Wide W;
      constexpr int kW = sizeof(W) / sizeof(double);
      auto at = [&](int g, int k) {
        W v;
        std::memcpy(&v, cols + static_cast<std::size_t>(k) * ld + j + g * kW, sizeof v);
        return v;
      };
      for (; j + kW <= hi; j += 2 * kW) {
        W s[2];
        squaredDistances<kDims, 2>(dims, at, other, s);
        Isa::sqrtWide(&s[0]);
        Isa::sqrtWide(&s[1]);
        std::memcpy(out + j, &s[0], sizeof(W));
        std::memcpy(out + j + kW, &s[1], sizeof(W));
      }
      if (j + kDtwLanes <= hi) {
        W s[1];
        squaredDistances<kDims, 1>(dims, at, other, s);
        Isa::sqrtWide(&s[0]);
        std::memcpy(out + j, &s[0], sizeof(W));
        return;
      }
    } else {
      for (; j + kDtwLanes <= hi; j += 2 * kDtwLanes) {
        Lanes s[2];
        squaredDistances<kDims, 2>(
            dims,
            [&](int g, int k) {
              return load(cols + static_cast<std::size_t>(k) * ld + j + g * kDtwLanes);
            },
            other, s);
        Isa::sqrt4(&s[0]);
        Isa::sqrt4(&s[1]);
        store(out + j, s[0]);
        store(out + j + kDtwLanes, s[1]);
      }
    }
    if (j <= hi) {
      Lanes s[1];
      squaredDistances<kDims, 1>(
          dims, [&](int, int k) { return load(cols + static_cast<std::size_t>(k) * ld + j); },
          other, s);
      Isa::sqrt4(&s[0]);
      store(out + j, s[0]);
    }
  }

  // The banded DP, two rows at a time. Each cell waits for its left neighbour (an add and a
  // min), so one row is a serial chain; computing row i + 1 one column behind row i runs two
  // independent chains side by side. The local costs of both rows are computed first, four
  // cells per vector, off the chains. Every cell is evaluated with the same expression and
  // the same inputs as in a row-by-row DP, so the results are bit-identical to it.
  //
  // Row buffers are offset by one column so that column -1 (always +inf) needs no branch, and
  // every buffer keeps +inf left of the window of the row it holds: windows only move right,
  // so before a buffer takes a new row the stale cells left of the new window are reset, and
  // cells right of it were never written.
  template <bool kAbandon>
  static __attribute__((always_inline)) inline double dtw(const double* q, int stride,
                                                          const double* t, int ld, int dims,
                                                          const DtwBand& band, const double* suffix,
                                                          const double* cell_after,
                                                          double abandon_above, double scale,
                                                          DtwRows* rows, double* bound_at_abandon) {
    const int m = band.rows;
    const int n = band.cols;
    rows->a.assign(n + 1, kInf);
    rows->b.assign(n + 1, kInf);
    rows->c.assign(n + 1, kInf);
    rows->cost_a.resize(ld);
    rows->cost_b.resize(ld);
    double* buf[3] = {rows->a.data(), rows->b.data(), rows->c.data()};
    double* ca = rows->cost_a.data();
    double* cb = rows->cost_b.data();
    int stored_lo[3] = {0, 0, 0};
    auto take = [&](int k, int lo) {
      for (int j = stored_lo[k]; j < lo; ++j) buf[k][j + 1] = kInf;
      stored_lo[k] = lo;
    };
    // True (and the bound recorded) when row `row`'s minimum proves the template cannot win.
    // With cell_after (projectedDtwBounds()), the bound is the cheapest path through the row:
    // min over its cells of the accumulated cost plus the bound of what follows that cell.
    auto hopeless = [&](int row, double row_min, const double* acc) {
      if (!kAbandon) return false;
      double bound;
      if (cell_after) {
        const double* after = cell_after + static_cast<std::size_t>(row) * n;
        bound = kInf;
        for (int j = band.lo[row]; j <= band.hi[row]; ++j) {
          const double v = acc[j + 1] + after[j];
          bound = v < bound ? v : bound;
        }
      } else {
        bound = suffix ? row_min + suffix[row + 1] : row_min;
      }
      if (!provablyWorse(bound, abandon_above, scale)) return false;
      if (bound_at_abandon) *bound_at_abandon = bound;
      return true;
    };
    // One cell from the row above and the left neighbour. The left neighbour is carried in a
    // register (it starts as the +inf left of the window): reloading it from the row just
    // stored would add a store-to-load forwarding delay to every step of the chain.
    auto cell = [&](double cost, int j, const double* up_row, double left) {
      return cost + min3(up_row[j], up_row[j + 1], left);
    };

    // Row 0: only left steps from (0, 0).
    int p = 0;  // the buffer holding the last finished row
    {
      double* r = buf[0];
      rowCosts(q, t, ld, dims, 0, band.hi[0], ca);
      double acc = 0.0, row_min = kInf;
      for (int j = 0; j <= band.hi[0]; ++j) {
        const double c = ca[j];
        acc = j == 0 ? c : c + acc;
        r[j + 1] = acc;
        row_min = acc < row_min ? acc : row_min;
      }
      if (hopeless(0, row_min, r)) return kInf;
    }
    int i = 1;
    while (i < m) {
      const int ka = (p + 1) % 3, kb = (p + 2) % 3;
      const double* up = buf[p];
      double* ra = buf[ka];
      const int lo_a = band.lo[i], hi_a = band.hi[i];
      const double* qa = q + static_cast<std::size_t>(i) * stride;
      take(ka, lo_a);
      rowCosts(qa, t, ld, dims, lo_a, hi_a, ca);
      double min_a = kInf, left_a = kInf;
      if (i + 1 == m) {  // a last, unpaired row
        for (int j = lo_a; j <= hi_a; ++j) {
          const double d = cell(ca[j], j, up, left_a);
          ra[j + 1] = left_a = d;
          min_a = d < min_a ? d : min_a;
        }
        if (hopeless(i, min_a, ra)) return kInf;
        p = ka;
        break;
      }
      double* rb = buf[kb];
      const int lo_b = band.lo[i + 1], hi_b = band.hi[i + 1];
      take(kb, lo_b);
      rowCosts(qa + stride, t, ld, dims, lo_b, hi_b, cb);
      double min_b = kInf, left_b = kInf;
      for (int j = lo_a; j <= hi_b + 1; ++j) {
        if (j <= hi_a) {
          const double d = cell(ca[j], j, up, left_a);
          ra[j + 1] = left_a = d;
          min_a = d < min_a ? d : min_a;
        }
        const int jb = j - 1;  // row i + 1 needs row i up to column jb, done by now
        if (jb >= lo_b && jb <= hi_b) {
          const double d = cell(cb[jb], jb, ra, left_b);
          rb[jb + 1] = left_b = d;
          min_b = d < min_b ? d : min_b;
        }
      }
      if (hopeless(i, min_a, ra) || hopeless(i + 1, min_b, rb)) return kInf;
      p = kb;
      i += 2;
    }
    return buf[p][n];
  }

  // LB_Keogh on row groups: four query rows against their four envelope boxes per vector.
  // Rows are summed one by one, in order (a left fold, see dtw_distance.h); the sum is tested
  // after every group.
  static __attribute__((always_inline)) inline double keoghGroups(const double* qg,
                                                                  const double* eg, int dims,
                                                                  int rows, double best,
                                                                  double scale, double* row_bound) {
    if (kDims > 0) dims = kDims;
    double sum = 0.0;
    const int groups = (rows + kDtwGroupRows - 1) / kDtwGroupRows;
    for (int g = 0; g < groups; ++g) {
      const double* x = qg + static_cast<std::size_t>(g) * dims * kDtwLanes;
      const double* e = eg + static_cast<std::size_t>(g) * dims * 2 * kDtwLanes;
      Lanes b = squaredGap4<kDims>(dims, x, e);
      Isa::sqrt4(&b);
      const int first = g * kDtwGroupRows, last = std::min(rows, first + kDtwGroupRows);
      for (int r = first; r < last; ++r) {
        row_bound[r] = b[r - first];
        sum += b[r - first];
      }
      if (provablyWorse(sum, best, scale)) return sum;
    }
    return sum;
  }

  // projectedDtwBounds()'s projections: u.t_j of the template columns, u.q_i of the query rows
  // (row groups). Both read their data in memory order, value k of every column (row) before
  // value k + 1, up to kChunk vectors of columns at a time: the template is usually not in the
  // cache yet (this is the first look at it), and one sequential stream is what the hardware
  // prefetcher follows best. The summation order differs from the DP's, which a bound may (its
  // margin covers the rounding, dtw_distance.h).
  static __attribute__((always_inline)) inline void project(const double* cols, int ld, int n,
                                                            const double* qg, int m,
                                                            const double* u, int dims,
                                                            double* alpha, double* beta) {
    if (kDims > 0) dims = kDims;
    constexpr int kChunk = 8;  // vectors of accumulators
    for (int j0 = 0; j0 < n; j0 += kChunk * kDtwLanes) {
      const int vectors = std::min(kChunk, (n - j0 + kDtwLanes - 1) / kDtwLanes);
      Lanes s[kChunk] = {};
      for (int k = 0; k < dims; ++k) {
        const double w = u[k];
        const double* c = cols + static_cast<std::size_t>(k) * ld + j0;
        for (int v = 0; v < vectors; ++v) s[v] += w * load(c + v * kDtwLanes);
      }
      for (int v = 0; v < vectors; ++v) store(beta + j0 + v * kDtwLanes, s[v]);
    }
    const int groups = (m + kDtwGroupRows - 1) / kDtwGroupRows;
    for (int g0 = 0; g0 < groups; g0 += kChunk) {
      const int count = std::min(kChunk, groups - g0);
      Lanes s[kChunk] = {};
      const double* x = qg + static_cast<std::size_t>(g0) * dims * kDtwLanes;
      for (int k = 0; k < dims; ++k)
        for (int g = 0; g < count; ++g)
          s[g] += u[k] * load(x + (static_cast<std::size_t>(g) * dims + k) * kDtwLanes);
      for (int g = 0; g < count; ++g) store(alpha + (g0 + g) * kDtwLanes, s[g]);
    }
  }

  // blockBoundKey(), kDims standing for the stride.
  static __attribute__((always_inline)) inline double blockKey(const double* means,
                                                               const double* boxes,
                                                               const int* count, int blocks,
                                                               int stride) {
    double key = 0.0;
    for (int b = 0; b < blocks; ++b) {
      const double* lo = boxes + static_cast<std::size_t>(b) * 2 * stride;
      key += count[b] * __builtin_sqrt(squaredBoxDistance<kDims>(
                            means + static_cast<std::size_t>(b) * stride, lo, lo + stride, stride));
    }
    return key;
  }
};

// Runs `call` with the dimension as a compile-time constant for the common widths (the 21-D
// gesture feature; 24 = its padded stride, what the row-layout API passes; 66 = a 22-joint
// hand skeleton, the large case of bench_dtw), else with 0
// (dimension read at run time). A macro, not a lambda: a lambda would be compiled outside
// the instruction set of its caller.
#define SIGN_HAND_WITH_DIMS(dims, call) \
  switch (dims) {                       \
    case 21:                            \
      return call(21);                  \
    case 24:                            \
      return call(24);                  \
    case 66:                            \
      return call(66);                  \
    default:                            \
      return call(0);                   \
  }

// The entry points of one instruction set, inside namespace `ns` with `Isa`.
#define SIGN_HAND_DTW_ENTRY_POINTS                                                                 \
  double dtwColumns(const double* q, int stride, const double* t, int ld, int dims,                \
                    const DtwBand& band, DtwRows* rows) {                                          \
    SIGN_HAND_WITH_DIMS(dims, SIGN_HAND_DTW_CALL_PLAIN)                                            \
  }                                                                                                \
  double dtwColumnsAbandoning(const double* q, int stride, const double* t, int ld, int dims,      \
                              const DtwBand& band, const double* suffix, const double* cell_after, \
                              double abandon_above, double scale, DtwRows* rows,                   \
                              double* bound_at_abandon) {                                          \
    SIGN_HAND_WITH_DIMS(dims, SIGN_HAND_DTW_CALL_ABANDON)                                          \
  }                                                                                                \
  double keoghGroups(const double* qg, const double* eg, int dims, int rows, double best,          \
                     double scale, double* row_bound) {                                            \
    SIGN_HAND_WITH_DIMS(dims, SIGN_HAND_DTW_CALL_GROUPS)                                           \
  }                                                                                                \
  void project(const double* cols, int ld, int n, const double* qg, int m, const double* u,        \
               int dims, double* alpha, double* beta) {                                            \
    SIGN_HAND_WITH_DIMS(dims, SIGN_HAND_DTW_CALL_PROJECT)                                          \
  }                                                                                                \
  double blockKey(const double* means, const double* boxes, const int* count, int blocks,          \
                  int stride) {                                                                    \
    if (stride == 24) return Kernels<Isa, 24>::blockKey(means, boxes, count, blocks, stride);      \
    return Kernels<Isa, 0>::blockKey(means, boxes, count, blocks, stride);                         \
  }

#define SIGN_HAND_DTW_CALL_PLAIN(D)                                                            \
  Kernels<Isa, D>::dtw<false>(q, stride, t, ld, dims, band, nullptr, nullptr, kInf, 1.0, rows, \
                              nullptr)
#define SIGN_HAND_DTW_CALL_ABANDON(D)                                                   \
  Kernels<Isa, D>::template dtw<true>(q, stride, t, ld, dims, band, suffix, cell_after, \
                                      abandon_above, scale, rows, bound_at_abandon)
#define SIGN_HAND_DTW_CALL_PROJECT(D) \
  Kernels<Isa, D>::project(cols, ld, n, qg, m, u, dims, alpha, beta)
#define SIGN_HAND_DTW_CALL_GROUPS(D) \
  Kernels<Isa, D>::keoghGroups(qg, eg, dims, rows, best, scale, row_bound)

namespace base {
using Isa = BaseIsa;
SIGN_HAND_DTW_ENTRY_POINTS
}  // namespace base

#ifdef SIGN_HAND_DTW_X86
#pragma GCC push_options
#pragma GCC target("avx2")
struct Avx2Isa {
  static constexpr bool kWide = false;
  typedef Lanes Wide;
  static inline void sqrt4(Lanes* x) {
    *x = reinterpret_cast<Lanes>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(*x)));
  }
  static inline void sqrtWide(Lanes* x) { sqrt4(x); }
};
namespace avx2 {
using Isa = Avx2Isa;
SIGN_HAND_DTW_ENTRY_POINTS
}  // namespace avx2
#pragma GCC pop_options

// AVX-512: the DP's local costs eight cells per vector (the rest as AVX2).
// AVX-512F implies FMA in GCC, and GCC contracts a * b + c by default (-ffp-contract=fast):
// contraction is switched off so that every product is rounded before it is added, as on the
// other targets (GCC 12 needs both pragmas; test_dtw_distance compares every instruction set
// the machine has bit for bit). GCC 12's avx512fintrin.h then warns about its own masked
// sqrt's unused operand.
#pragma GCC push_options
#pragma GCC target("avx2,avx512f,no-fma")
#pragma GCC optimize("fp-contract=off")
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
typedef double Lanes8 __attribute__((vector_size(64)));
struct Avx512Isa {
  static constexpr bool kWide = true;
  typedef Lanes8 Wide;
  static inline void sqrt4(Lanes* x) {
    *x = reinterpret_cast<Lanes>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(*x)));
  }
  static inline void sqrtWide(Lanes8* x) {
    *x = reinterpret_cast<Lanes8>(_mm512_sqrt_pd(reinterpret_cast<__m512d>(*x)));
  }
};
namespace avx512 {
using Isa = Avx512Isa;
SIGN_HAND_DTW_ENTRY_POINTS
}  // namespace avx512
#pragma GCC diagnostic pop
#pragma GCC pop_options

enum class Target { kBase, kAvx2, kAvx512 };
Target best() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return Target::kAvx512;
  if (__builtin_cpu_supports("avx2")) return Target::kAvx2;
  return Target::kBase;
}
std::atomic<Target>& chosen() {
  static std::atomic<Target> t{best()};
  return t;
}
Target target() { return chosen().load(std::memory_order_relaxed); }
#define SIGN_HAND_DISPATCH(fn, ...)   \
  switch (target()) {                 \
    case Target::kAvx512:             \
      return avx512::fn(__VA_ARGS__); \
    case Target::kAvx2:               \
      return avx2::fn(__VA_ARGS__);   \
    default:                          \
      return base::fn(__VA_ARGS__);   \
  }
#define SIGN_HAND_DISPATCH_VOID(fn, ...) \
  switch (target()) {                    \
    case Target::kAvx512:                \
      avx512::fn(__VA_ARGS__);           \
      break;                             \
    case Target::kAvx2:                  \
      avx2::fn(__VA_ARGS__);             \
      break;                             \
    default:                             \
      base::fn(__VA_ARGS__);             \
  }
#else
#define SIGN_HAND_DISPATCH(fn, ...) return base::fn(__VA_ARGS__)
#define SIGN_HAND_DISPATCH_VOID(fn, ...) base::fn(__VA_ARGS__)
#endif

}  // namespace

// ---------------------------------------------------------------------------------------------
// Layouts

void padFrames(const double* frames, int length, int dims, std::vector<double>* out) {
  const int stride = paddedStride(dims);
  out->assign(static_cast<std::size_t>(length) * stride, 0.0);
  for (int t = 0; t < length; ++t)
    std::memcpy(out->data() + static_cast<std::size_t>(t) * stride,
                frames + static_cast<std::size_t>(t) * dims, sizeof(double) * dims);
}

void columnFrames(const double* frames, int length, int stride, int dims,
                  std::vector<double>* out) {
  const int ld = columnStride(length);
  out->assign(static_cast<std::size_t>(dims) * ld, 0.0);
  for (int j = 0; j < length; ++j)
    for (int k = 0; k < dims; ++k)
      (*out)[static_cast<std::size_t>(k) * ld + j] =
          frames[static_cast<std::size_t>(j) * stride + k];
}

void groupRows(const double* frames, int rows, int stride, int dims, std::vector<double>* out) {
  const int groups = (rows + kDtwGroupRows - 1) / kDtwGroupRows;
  out->assign(static_cast<std::size_t>(groups) * dims * kDtwGroupRows, 0.0);
  for (int i = 0; i < rows; ++i) {
    double* g = out->data() + static_cast<std::size_t>(i / kDtwGroupRows) * dims * kDtwGroupRows +
                i % kDtwGroupRows;
    for (int k = 0; k < dims; ++k)
      g[k * kDtwGroupRows] = frames[static_cast<std::size_t>(i) * stride + k];
  }
}

void groupEnvelope(const double* envelope, int rows, int stride, int dims,
                   std::vector<double>* out) {
  const int groups = (rows + kDtwGroupRows - 1) / kDtwGroupRows;
  out->assign(static_cast<std::size_t>(groups) * dims * 2 * kDtwGroupRows, 0.0);
  for (int i = 0; i < rows; ++i) {
    double* g = out->data() +
                static_cast<std::size_t>(i / kDtwGroupRows) * dims * 2 * kDtwGroupRows +
                i % kDtwGroupRows;
    const double* lo = envelope + static_cast<std::size_t>(i) * 2 * stride;
    for (int k = 0; k < dims; ++k) {
      g[k * 2 * kDtwGroupRows] = lo[k];
      g[k * 2 * kDtwGroupRows + kDtwGroupRows] = lo[stride + k];
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Distances and bounds

double frameDistance(const double* a, const double* b, int stride) {
  return __builtin_sqrt(squaredFrameDistance(a, b, stride));
}

double boxDistance(const double* q, const double* lo, const double* hi, int stride) {
  return __builtin_sqrt(squaredBoxDistance(q, lo, hi, stride));
}

double dtwDistanceColumns(const double* query, int stride, const double* columns, int ld, int dims,
                          const DtwBand& band, DtwRows* rows) {
  SIGN_HAND_DISPATCH(dtwColumns, query, stride, columns, ld, dims, band, rows);
}

double dtwDistanceColumnsAbandoning(const double* query, int stride, const double* columns, int ld,
                                    int dims, const DtwBand& band, const double* suffix_bound,
                                    double abandon_above, double scale, DtwRows* rows,
                                    double* bound_at_abandon) {
  SIGN_HAND_DISPATCH(dtwColumnsAbandoning, query, stride, columns, ld, dims, band, suffix_bound,
                     nullptr, abandon_above, scale, rows, bound_at_abandon);
}

double dtwDistanceColumnsAbandoningCells(const double* query, int stride, const double* columns,
                                         int ld, int dims, const DtwBand& band,
                                         const double* cell_after, double abandon_above,
                                         double scale, DtwRows* rows, double* bound_at_abandon) {
  SIGN_HAND_DISPATCH(dtwColumnsAbandoning, query, stride, columns, ld, dims, band, nullptr,
                     cell_after, abandon_above, scale, rows, bound_at_abandon);
}

// The row-layout forms transpose the template (the padding values only add +0, see above).
double dtwDistance(const double* query, const double* tmpl, int stride, const DtwBand& band,
                   DtwRows* rows) {
  columnFrames(tmpl, band.cols, stride, stride, &rows->columns);
  return dtwDistanceColumns(query, stride, rows->columns.data(), columnStride(band.cols), stride,
                            band, rows);
}

void dtwOpenEndTotals(const double* query, int rows, const double* tmpl, int cols, int stride,
                      std::vector<double>* scratch, std::vector<double>* totals) {
  // Two rows of D, with D(-1, -1) = 0 and +inf elsewhere outside the matrix; each cell as the
  // banded DP evaluates it: local cost + min3 of its three predecessors.
  scratch->assign(static_cast<std::size_t>(2 * (cols + 1)), kInf);
  double* prev = scratch->data();
  double* cur = prev + cols + 1;
  prev[0] = 0.0;
  for (int i = 0; i < rows; ++i) {
    const double* q = query + static_cast<std::size_t>(i) * stride;
    cur[0] = kInf;
    for (int j = 1; j <= cols; ++j)
      cur[j] = frameDistance(q, tmpl + static_cast<std::size_t>(j - 1) * stride, stride) +
               min3(prev[j - 1], prev[j], cur[j - 1]);
    std::swap(prev, cur);
  }
  totals->assign(prev + 1, prev + 1 + cols);
}

double dtwDistanceAbandoning(const double* query, const double* tmpl, int stride,
                             const DtwBand& band, const double* suffix_bound, double abandon_above,
                             double scale, DtwRows* rows, double* bound_at_abandon) {
  columnFrames(tmpl, band.cols, stride, stride, &rows->columns);
  return dtwDistanceColumnsAbandoning(query, stride, rows->columns.data(), columnStride(band.cols),
                                      stride, band, suffix_bound, abandon_above, scale, rows,
                                      bound_at_abandon);
}

void templateEnvelope(const double* tmpl, int stride, const DtwBand& band,
                      std::vector<double>* out) {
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

double lowerBoundKeogh(const double* query, const double* envelope, int stride, int rows,
                       double best, double scale, double* row_bound) {
  double sum = 0.0;
  for (int i = 0; i < rows; ++i) {
    const double* lo = envelope + static_cast<std::size_t>(i) * 2 * stride;
    const double b = __builtin_sqrt(
        squaredBoxDistance(query + static_cast<std::size_t>(i) * stride, lo, lo + stride, stride));
    row_bound[i] = b;
    sum += b;
    if (provablyWorse(sum, best, scale)) return sum;
  }
  return sum;
}

double lowerBoundKeoghGroups(const double* query_groups, const double* envelope_groups, int dims,
                             int rows, double best, double scale, double* row_bound) {
  SIGN_HAND_DISPATCH(keoghGroups, query_groups, envelope_groups, dims, rows, best, scale,
                     row_bound);
}

double projectedDtwBounds(const double* query_groups, const double* columns, int ld, int dims,
                          const DtwBand& band, const double* direction, double margin,
                          const double* row_bound, std::vector<double>* cell_after,
                          std::vector<double>* scratch) {
  const int m = band.rows, n = band.cols;
  // The projections of the query rows and template frames (rounded up to whole vectors) go
  // after the space projectedDtwBoundsFrom() takes of the same scratch.
  const int m4 = rowGroups(m) * kDtwGroupRows, n4 = (n + kDtwLanes - 1) / kDtwLanes * kDtwLanes;
  const std::size_t work = 5 * (static_cast<std::size_t>(n) + 1);
  scratch->resize(work + m4 + n4);
  double* alpha = scratch->data() + work;
  double* beta = alpha + m4;
  SIGN_HAND_DISPATCH_VOID(project, columns, ld, n, query_groups, m, direction, dims, alpha, beta);
  return projectedDtwBoundsFrom(alpha, beta, band, margin, row_bound, cell_after, scratch);
}

double projectedDtwBoundsFrom(const double* alpha, const double* beta, const DtwBand& band,
                              double margin, const double* row_bound,
                              std::vector<double>* cell_after, std::vector<double>* scratch) {
  const int m = band.rows, n = band.cols;
  // scratch: three rows of totals, two rows of cell costs (alpha and beta may follow them).
  const std::size_t width = static_cast<std::size_t>(n) + 1;
  if (scratch->size() < 5 * width) scratch->resize(5 * width);
  double* buf[3] = {scratch->data(), scratch->data() + width, scratch->data() + 2 * width};
  std::fill(buf[0], buf[0] + 3 * width, kInf);
  double* cost_a = buf[2] + width;
  double* cost_b = cost_a + width;
  cell_after->resize(static_cast<std::size_t>(m) * n);
  // Backwards from the last cell: a cell's total is its cost bound plus the cheapest total of
  // its successors (i, j + 1), (i + 1, j), (i + 1, j + 1); what follows it is that minimum.
  // A row buffer holds +inf outside the window of its row: columns left of row i's window
  // were never written (windows only move left, and a buffer only held later rows), and
  // column hi + 1 is reset, the only one right of it that row i - 1 reads.
  // Cell costs first (off the chain of adds and mins, vectorisable). Then the chain, two rows
  // at a time, row i - 1 one column behind row i (as the exact DP does forwards): the two
  // rows' chains of dependent adds and mins run side by side.
  auto costs = [&](int i, double* cost) {
    const double a = alpha[i];
    const double floor_i = row_bound ? row_bound[i] : 0.0;
    for (int j = band.lo[i]; j <= band.hi[i]; ++j)  // branch-free: vectorised
      cost[j] = std::max(std::fabs(a - beta[j]) - margin, floor_i);
  };
  auto step = [](const double* next, double cost, int j, double right, double* out) {
    double rest = next[j] < next[j + 1] ? next[j] : next[j + 1];
    rest = right < rest ? right : rest;
    *out = rest;
    return cost + rest;
  };
  // The last row: its end cell has nothing after it, the others only their right neighbour.
  int p = 0;  // the buffer holding the last finished row
  {
    const int i = m - 1, lo = band.lo[i], hi = band.hi[i];
    costs(i, cost_a);
    double* out = cell_after->data() + static_cast<std::size_t>(i) * n;
    double* row = buf[0];
    out[hi] = 0.0;
    double right = row[hi] = cost_a[hi];
    for (int j = hi - 1; j >= lo; --j) {
      out[j] = right;
      right = row[j] = cost_a[j] + right;
    }
    row[hi + 1] = kInf;
  }
  int i = m - 2;
  while (i >= 0) {
    const double* next = buf[p];
    const int ka = (p + 1) % 3, kb = (p + 2) % 3;
    double* ra = buf[ka];
    const int lo_a = band.lo[i], hi_a = band.hi[i];
    double* out_a = cell_after->data() + static_cast<std::size_t>(i) * n;
    costs(i, cost_a);
    double right_a = kInf;
    ra[hi_a + 1] = kInf;  // before row i - 1 reads it
    if (i == 0) {         // a first, unpaired row
      for (int j = hi_a; j >= lo_a; --j)
        right_a = ra[j] = step(next, cost_a[j], j, right_a, out_a + j);
      p = ka;
      break;
    }
    double* rb = buf[kb];
    const int lo_b = band.lo[i - 1], hi_b = band.hi[i - 1];
    double* out_b = cell_after->data() + static_cast<std::size_t>(i - 1) * n;
    costs(i - 1, cost_b);
    double right_b = kInf;
    rb[hi_b + 1] = kInf;
    for (int j = hi_a; j >= lo_b - 1; --j) {
      if (j >= lo_a) right_a = ra[j] = step(next, cost_a[j], j, right_a, out_a + j);
      const int jb = j + 1;  // row i - 1 needs row i at jb and jb + 1, done by now
      if (jb >= lo_b && jb <= hi_b)
        right_b = rb[jb] = step(ra, cost_b[jb], jb, right_b, out_b + jb);
    }
    p = kb;
    i -= 2;
  }
  return buf[p][0];
}

double blockBoundKey(const double* means, const double* boxes, const int* count, int blocks,
                     int stride) {
  SIGN_HAND_DISPATCH(blockKey, means, boxes, count, blocks, stride);
}

const char* dtwInstructionSet() {
#ifdef SIGN_HAND_DTW_X86
  switch (target()) {
    case Target::kAvx512:
      return "avx512";
    case Target::kAvx2:
      return "avx2";
    default:
      return "sse2";
  }
#else
  return "portable";
#endif
}

bool useDtwInstructionSet(const std::string& name) {
#ifdef SIGN_HAND_DTW_X86
  const Target have = best();
  Target want;
  if (name == "avx512")
    want = Target::kAvx512;
  else if (name == "avx2")
    want = Target::kAvx2;
  else if (name == "sse2")
    want = Target::kBase;
  else if (name == "best")
    want = have;
  else
    return false;
  if (static_cast<int>(want) > static_cast<int>(have)) return false;
  chosen().store(want);
  return true;
#else
  return name == "portable" || name == "best";
#endif
}

}  // namespace sign_hand::core
