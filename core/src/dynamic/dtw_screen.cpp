#pragma GCC diagnostic ignored "-Wpsabi"

#include "sign_hand/dynamic/dtw_screen.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <string_view>

#include "sign_hand/dynamic/dtw_distance.h"

// The kernels are compiled for AVX-512, AVX2 + FMA and the baseline, picked at run time (the
// first use). Their results differ in the last bits between those (fused or not), which a
// bound may: only the exact DP must agree bit for bit, and it does not run here.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SIGN_HAND_SCREEN_X86 1
#include <immintrin.h>
#endif

namespace sign_hand::core {
namespace {

constexpr double kU = 1.0 / (1 << 24);  // float's unit roundoff
constexpr float kInfF = std::numeric_limits<float>::infinity();
constexpr double kInf = std::numeric_limits<double>::infinity();

typedef float Floats __attribute__((vector_size(kScreenLanes * sizeof(float))));

inline Floats loadF(const float* p) {
  Floats v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

double squaredNorm(const double* f, int dims) {
  double s = 0.0;
  for (int k = 0; k < dims; ++k) s += f[k] * f[k];
  return s;
}

}  // namespace

double screenSafety(int rows, int cols) {
  return 1.0 - 4.0 * kU * (static_cast<double>(rows) + cols + 4);
}

void screenColumns(const double* frames, int length, int stride, int dims, std::vector<float>* out,
                   std::vector<float>* norms) {
  const int ld = screenStride(length);
  out->assign(static_cast<std::size_t>(dims) * ld, 0.0f);
  norms->assign(ld, 0.0f);
  for (int j = 0; j < length; ++j) {
    const double* f = frames + static_cast<std::size_t>(j) * stride;
    for (int k = 0; k < dims; ++k)
      (*out)[static_cast<std::size_t>(k) * ld + j] = static_cast<float>(f[k]);
    (*norms)[j] = static_cast<float>(squaredNorm(f, dims));
  }
}

void screenRows(const double* frames, int rows, int stride, int dims, std::vector<float>* out,
                std::vector<float>* norms) {
  out->resize(static_cast<std::size_t>(rows) * dims);
  norms->resize(rows);
  for (int i = 0; i < rows; ++i) {
    const double* f = frames + static_cast<std::size_t>(i) * stride;
    for (int k = 0; k < dims; ++k)
      (*out)[static_cast<std::size_t>(i) * dims + k] = static_cast<float>(f[k]);
    (*norms)[i] = static_cast<float>(squaredNorm(f, dims));
  }
}

namespace {

// The local-cost bounds of query row q (norm qn) against the template columns j0..j1, 16 at a
// time (j0 a multiple of 16).
template <class Isa>
__attribute__((always_inline)) inline void costsKernel(const float* q, float qn, const float* cols,
                                                       const float* tn, int ld, int dims, int j0,
                                                       int j1, float c, float* out) {
  for (; j0 <= j1; j0 += kScreenLanes) {
    // Eight accumulators: eight independent chains of multiply-adds (a row's window is about
    // one vector wide, so the chains of one vector are all there is to overlap).
    Floats acc[8] = {};
    const float* t = cols + j0;
    int k = 0;
    for (; k + 8 <= dims; k += 8)
      for (int r = 0; r < 8; ++r)
        acc[r] += q[k + r] * loadF(t + static_cast<std::size_t>(k + r) * ld);
    for (; k < dims; ++k) acc[0] += q[k] * loadF(t + static_cast<std::size_t>(k) * ld);
    const Floats dot =
        ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]));
    const Floats zero = {};
    Floats lower = (qn + loadF(tn + j0)) * (1.0f - c) - 2.0f * dot - 1e-30f;
    lower = Isa::max(lower, zero);
    Isa::sqrt(&lower);
    std::memcpy(out + j0, &lower, sizeof lower);
  }
}

// u.x_j of the frames of two series in the column form (template and query), four vectors of
// 16 frames at a time, each with two accumulators (eight independent chains).
template <class Isa>
__attribute__((always_inline)) inline void projectKernel(const float* query, int qld, int rows,
                                                         const float* columns, int ld, int cols,
                                                         int dims, const double* direction,
                                                         double* alpha, double* beta) {
  float u[1024];
  const int d = std::min(dims, 1024);
  for (int k = 0; k < d; ++k) u[k] = static_cast<float>(direction[k]);
  struct Group {
    const float* x;
    int ld, count;
    double* out;
  };
  Group groups[64];
  int g = 0;
  for (int j0 = 0; j0 < cols && g < 64; j0 += kScreenLanes)
    groups[g++] = {columns + j0, ld, std::min(kScreenLanes, cols - j0), beta + j0};
  for (int i0 = 0; i0 < rows && g < 64; i0 += kScreenLanes)
    groups[g++] = {query + i0, qld, std::min(kScreenLanes, rows - i0), alpha + i0};
  constexpr int kAtOnce = 4;
  for (int first = 0; first < g; first += kAtOnce) {
    const int count = std::min(kAtOnce, g - first);
    Floats s[kAtOnce][2] = {};
    int k = 0;
    for (; k + 2 <= d; k += 2)
      for (int a = 0; a < count; ++a) {
        const Group& G = groups[first + a];
        s[a][0] += u[k] * loadF(G.x + static_cast<std::size_t>(k) * G.ld);
        s[a][1] += u[k + 1] * loadF(G.x + static_cast<std::size_t>(k + 1) * G.ld);
      }
    for (; k < d; ++k)
      for (int a = 0; a < count; ++a) {
        const Group& G = groups[first + a];
        s[a][0] += u[k] * loadF(G.x + static_cast<std::size_t>(k) * G.ld);
      }
    for (int a = 0; a < count; ++a) {
      const Floats v = s[a][0] + s[a][1];
      for (int l = 0; l < groups[first + a].count; ++l) groups[first + a].out[l] = v[l];
    }
  }
}

// The local-cost bounds of kLaneRows consecutive query rows q (row r at q + r * dims, norm
// qn[r]) against the lane block's frames j0..j1 (each a vector: one cell of every lane),
// kLaneStep frames at a time: every template vector loaded feeds kLaneRows multiply-adds (the
// block's frames do not fit the first-level cache, and one load per multiply-add left the
// kernel waiting for the second level). Each cell's dot product is one chain of multiply-adds
// (kLaneRows x kLaneStep independent chains). Cells outside a lane's window [lo, hi] of the
// row (its band; the frames past its length) get +inf. Row r's costs go to out + r * out_ld.
constexpr int kLaneRows = 4;
constexpr int kLaneStep = 4;
static_assert(kLaneStep <= kLaneCells, "laneBlockFrames() pads kLaneCells frames");
template <class Isa>
__attribute__((always_inline)) inline void laneCostsKernel(const float* q, const float* qn,
                                                           const float* values, const float* norms,
                                                           int dims, int j0, int j1, float c,
                                                           const float* lo, const float* hi,
                                                           const float* columns, float* out,
                                                           std::size_t out_ld) {
  const Floats zero = {}, inf = zero + kInfF;
  for (int j = j0; j <= j1; j += kLaneStep) {
    Floats acc[kLaneRows][kLaneStep] = {};
    const float* t = values + static_cast<std::size_t>(j) * dims * kScreenLanes;
    for (int k = 0; k < dims; ++k) {
      Floats tv[kLaneStep];
      for (int s = 0; s < kLaneStep; ++s)
        tv[s] = loadF(t + (static_cast<std::size_t>(s) * dims + k) * kScreenLanes);
      for (int r = 0; r < kLaneRows; ++r) {
        const float x = q[r * dims + k];
        for (int s = 0; s < kLaneStep; ++s) acc[r][s] += x * tv[s];
      }
    }
    for (int r = 0; r < kLaneRows; ++r) {
      const Floats lo_v = loadF(lo + r * kScreenLanes), hi_v = loadF(hi + r * kScreenLanes);
      for (int s = 0; s < kLaneStep; ++s) {
        Floats lower =
            (qn[r] + loadF(norms + static_cast<std::size_t>(j + s) * kScreenLanes)) * (1.0f - c) -
            2.0f * acc[r][s] - 1e-30f;
        lower = Isa::max(lower, zero);
        Isa::sqrt(&lower);
        // The window test per instruction set: written with vector extensions, GCC 12
        // compares lane by lane (16 scalar compares per select), which cost more than the
        // rest of the cell.
        const Floats jf = loadF(columns + static_cast<std::size_t>(j + s) * kScreenLanes);
        Isa::window(jf, lo_v, hi_v, inf, &lower);
        std::memcpy(out + r * out_ld + static_cast<std::size_t>(j + s) * kScreenLanes, &lower,
                    sizeof lower);
      }
    }
  }
}

// screenKeoghLanes(), per instruction set: per column one box distance of 16 lanes, then the
// column's share of the bound, rounded down (dtw_screen.h).
template <class Isa>
__attribute__((always_inline)) inline void keoghLanesKernel(const float* envelope,
                                                            const float* values, int dims, int cols,
                                                            const float* margin, float* out,
                                                            float* terms) {
  const Floats zero = {}, slack = loadF(margin);
  const float keep = static_cast<float>(1.0 - 2.0 * (dims + 8) * kU);
  Floats total = {};
  for (int j = 0; j < cols; ++j) {
    const float* t = values + static_cast<std::size_t>(j) * dims * kScreenLanes;
    const float* lo = envelope + static_cast<std::size_t>(j) * 2 * dims;
    const float* hi = lo + dims;
    Floats acc[2] = {};
    for (int k = 0; k < dims; ++k) {
      const Floats v = loadF(t + static_cast<std::size_t>(k) * kScreenLanes);
      // max() per instruction set: GCC 12 turns the vector selects into scalar code on AVX2.
      const Floats gap = Isa::max(Isa::max(lo[k] - v, v - hi[k]), zero);
      acc[k & 1] += gap * gap;
    }
    Floats d = acc[0] + acc[1];
    Isa::sqrt(&d);
    d = Isa::max(d * keep - slack, zero);
    total += d;
    if (terms) std::memcpy(terms + static_cast<std::size_t>(j) * kScreenLanes, &d, sizeof d);
  }
  std::memcpy(out, &total, sizeof total);
}

// screenMoveLanes(), per instruction set (Isa::move: written with vector extensions, GCC 12
// moves the lanes one by one).
template <class Isa>
__attribute__((always_inline)) inline void moveLanesKernel(const float* src, float* dst,
                                                           std::size_t vectors, const int* from) {
  Isa::move(src, dst, vectors, from);
}

// screenDtwLanes(), per instruction set: the DP's mins and adds are 16-lane vectors too.
template <class Isa>
__attribute__((always_inline)) inline int lanesKernel(
    const float* query, const float* query_norms, const float* values, const float* norms, int dims,
    const DtwBand* const* bands, double best, const double* scale, LaneBuffers* buffers,
    double* out, double* bound_at_abandon, const void* next, std::size_t next_bytes,
    const double* slack, const float* suffix) {
  constexpr int L = kScreenLanes;
  int m = 0, cols = 0;
  bool live[L];
  double safety[L];
  for (int l = 0; l < L; ++l) {
    out[l] = kInf;
    bound_at_abandon[l] = 0.0;
    live[l] = bands[l] != nullptr;
    if (!live[l]) continue;
    m = bands[l]->rows;
    cols = std::max(cols, bands[l]->cols);
    safety[l] = screenSafety(bands[l]->rows, bands[l]->cols);
  }
  if (cols == 0) return 0;
  // Per row, each lane's window (as floats, for the kernel's compare) and their union; the
  // rows past the last (up to kLaneRows - 1, computed and not used) repeat the last row.
  const int padded_rows = (m + kLaneRows - 1) / kLaneRows * kLaneRows;
  buffers->lo.resize(static_cast<std::size_t>(padded_rows) * L);
  buffers->hi.resize(static_cast<std::size_t>(padded_rows) * L);
  buffers->ulo.resize(padded_rows);
  buffers->uhi.resize(padded_rows);
  // Lanes of one length have one band (makeSakoeChibaBand() of the same sizes): then each
  // row's window is one value broadcast (the usual case: resampled, or a pack of one length).
  const DtwBand* shared = nullptr;
  bool one_band = true;
  for (int l = 0; l < L; ++l) {
    if (!live[l]) continue;
    if (!shared) shared = bands[l];
    one_band = one_band && bands[l]->cols == shared->cols && bands[l]->rows == shared->rows;
  }
  for (int i = 0; i < padded_rows && one_band; ++i) {
    const int row = std::min(i, m - 1);
    const float a = static_cast<float>(shared->lo[row]), b = static_cast<float>(shared->hi[row]);
    float* lo = buffers->lo.data() + static_cast<std::size_t>(i) * L;
    float* hi = buffers->hi.data() + static_cast<std::size_t>(i) * L;
    for (int l = 0; l < L; ++l) {
      lo[l] = live[l] ? a : 1.0f;
      hi[l] = live[l] ? b : 0.0f;  // empty
    }
    buffers->ulo[i] = shared->lo[row];
    buffers->uhi[i] = shared->hi[row];
  }
  for (int i = 0; i < padded_rows && !one_band; ++i) {
    const int row = std::min(i, m - 1);
    int ulo = cols, uhi = -1;  // in registers: through memory, a chain of store-load waits
    float* lo = buffers->lo.data() + static_cast<std::size_t>(i) * L;
    float* hi = buffers->hi.data() + static_cast<std::size_t>(i) * L;
    for (int l = 0; l < L; ++l) {
      if (!live[l]) {
        lo[l] = 1.0f;
        hi[l] = 0.0f;  // empty
        continue;
      }
      const int a = bands[l]->lo[row], b = bands[l]->hi[row];
      lo[l] = static_cast<float>(a);
      hi[l] = static_cast<float>(b);
      ulo = std::min(ulo, a);
      uhi = std::max(uhi, b);
    }
    buffers->ulo[i] = ulo;
    buffers->uhi[i] = uhi;
  }
  // Column indices as vectors, for the cost kernel's window test.
  const int frames = laneBlockFrames(cols);
  if (buffers->columns.size() < static_cast<std::size_t>(frames) * L) {
    buffers->columns.resize(static_cast<std::size_t>(frames) * L);
    for (int j = 0; j < frames; ++j)
      for (int l = 0; l < L; ++l)
        buffers->columns[static_cast<std::size_t>(j) * L + l] = static_cast<float>(j);
  }
  buffers->query.resize(static_cast<std::size_t>(padded_rows) * dims);
  buffers->query_norms.resize(padded_rows);
  for (int i = 0; i < padded_rows; ++i) {
    const int row = std::min(i, m - 1);
    std::memcpy(buffers->query.data() + static_cast<std::size_t>(i) * dims,
                query + static_cast<std::size_t>(row) * dims, sizeof(float) * dims);
    buffers->query_norms[i] = query_norms[row];
  }
  int alive = 0;
  for (int l = 0; l < L; ++l) alive += live[l] ? 1 : 0;
  // Per lane, a float a row minimum must exceed before the exact test below can give up on
  // the lane (rounded up, so it never passes over a row that test would stop at... and where
  // it does, the lane only stops later): the exact test then runs on few rows, not on 16
  // lanes of every row.
  Floats threshold;
  for (int l = 0; l < L; ++l) {
    const double t = live[l] ? (best * scale[l] / kBoundSafety + (slack ? slack[l] : 0.0)) /
                                   safety[l] * (1.0 + 1e-6)
                             : kInf;
    threshold[l] = !live[l]   ? std::numeric_limits<float>::quiet_NaN()  // never compared true
                   : t < 3e38 ? static_cast<float>(t)
                              : kInfF;
  }
  const float c = static_cast<float>(4.0 * (dims + 16) * kU);
  const std::size_t width = static_cast<std::size_t>(cols + 1) * L;
  if (!suffix) {
    buffers->zeros.assign(width, 0.0f);
    suffix = buffers->zeros.data();
  }
  buffers->a.assign(width, kInfF);
  buffers->b.assign(width, kInfF);
  const std::size_t cost_ld = static_cast<std::size_t>(laneBlockFrames(cols)) * L;
  buffers->cost.resize(cost_ld * kLaneRows);
  float* prev = buffers->a.data();  // column j at [(j + 1) * L]; [0] is column -1
  float* cur = buffers->b.data();
  const Floats inf = Floats{} + kInfF;
  const Floats zero = {};
  std::memcpy(prev, &zero, sizeof zero);  // row 0 starts from a virtual (-1, -1) of cost 0
  // The next block's share to ask the memory system for during each group of rows.
  const std::size_t slice = (next_bytes / ((m + kLaneRows - 1) / kLaneRows) + 63) / 64 * 64;
  const char* ahead = static_cast<const char*>(next);
  const char* ahead_end = ahead + next_bytes;
  for (int i0 = 0; i0 < m; i0 += kLaneRows) {
    for (std::size_t b = 0; b < slice && ahead < ahead_end; b += 64, ahead += 64)
      __builtin_prefetch(ahead, 0, 3);
    // The costs of rows i0 .. i0 + kLaneRows - 1, on the union of their windows.
    laneCostsKernel<Isa>(buffers->query.data() + static_cast<std::size_t>(i0) * dims,
                         buffers->query_norms.data() + i0, values, norms, dims, buffers->ulo[i0],
                         buffers->uhi[i0 + kLaneRows - 1], c,
                         buffers->lo.data() + static_cast<std::size_t>(i0) * L,
                         buffers->hi.data() + static_cast<std::size_t>(i0) * L,
                         buffers->columns.data(), buffers->cost.data(), cost_ld);
    for (int i = i0; i < std::min(m, i0 + kLaneRows); ++i) {
      const int lo = buffers->ulo[i], hi = buffers->uhi[i];
      const float* cost = buffers->cost.data() + (i - i0) * cost_ld;
      // Column lo - 1 of this buffer may hold a stale value of row i - 2 (windows move right).
      std::memcpy(cur + static_cast<std::size_t>(lo) * L, &inf, sizeof inf);
      Floats left = inf, row_min = inf;
      for (int j = lo; j <= hi; ++j) {
        const Floats up = loadF(prev + static_cast<std::size_t>(j + 1) * L);
        const Floats diag = loadF(prev + static_cast<std::size_t>(j) * L);
        const Floats b = Isa::min(left, Isa::min(up, diag));
        const Floats v = loadF(cost + static_cast<std::size_t>(j) * L) + b;
        std::memcpy(cur + static_cast<std::size_t>(j + 1) * L, &v, sizeof v);
        left = v;
        // What follows the cell: at least the terms of the columns after it (dtw_screen.h).
        const Floats after = v + loadF(suffix + static_cast<std::size_t>(j + 1) * L);
        row_min = Isa::min(after, row_min);
      }
      if (i == 0) std::memcpy(prev, &inf, sizeof inf);
      const bool any = Isa::anyAtLeast(row_min, threshold);
      for (int l = 0; l < L && any; ++l) {
        if (!live[l] || !(row_min[l] >= threshold[l])) continue;
        const double bound = static_cast<double>(row_min[l]) * safety[l] - (slack ? slack[l] : 0.0);
        if (provablyWorse(bound, best, scale[l])) {
          live[l] = false;
          // No compare is true against NaN: a lane that gave up is not looked at again.
          threshold[l] = std::numeric_limits<float>::quiet_NaN();
          bound_at_abandon[l] = bound;
          --alive;
        }
      }
      if (alive == 0) return 0;
      std::swap(prev, cur);
    }
  }
  for (int l = 0; l < L; ++l)
    if (live[l])
      out[l] =
          static_cast<double>(prev[static_cast<std::size_t>(bands[l]->cols) * L + l]) * safety[l] -
          (slack ? slack[l] : 0.0);
  return alive;
}

#define SIGN_HAND_SCREEN_ENTRY_POINTS(I)                                                           \
  void costs(const float* q, float qn, const float* cols, const float* tn, int ld, int dims,       \
             int j0, int j1, float c, float* out) {                                                \
    costsKernel<I>(q, qn, cols, tn, ld, dims, j0, j1, c, out);                                     \
  }                                                                                                \
  void project(const float* query, int qld, int rows, const float* columns, int ld, int cols,      \
               int dims, const double* direction, double* alpha, double* beta) {                   \
    projectKernel<I>(query, qld, rows, columns, ld, cols, dims, direction, alpha, beta);           \
  }                                                                                                \
  void move(const float* src, float* dst, std::size_t vectors, const int* from) {                  \
    moveLanesKernel<I>(src, dst, vectors, from);                                                   \
  }                                                                                                \
  void keogh(const float* envelope, const float* values, int dims, int cols, const float* margin,  \
             float* out, float* terms) {                                                           \
    keoghLanesKernel<I>(envelope, values, dims, cols, margin, out, terms);                         \
  }                                                                                                \
  int lanes(const float* query, const float* query_norms, const float* values, const float* norms, \
            int dims, const DtwBand* const* bands, double best, const double* scale,               \
            LaneBuffers* buffers, double* out, double* bound_at_abandon, const void* next,         \
            std::size_t next_bytes, const double* slack, const float* suffix) {                    \
    return lanesKernel<I>(query, query_norms, values, norms, dims, bands, best, scale, buffers,    \
                          out, bound_at_abandon, next, next_bytes, slack, suffix);                 \
  }

// Correctly rounded square roots of the 16 lanes, one instruction per register width.
namespace base {
struct Isa {
  // *v where lo <= j <= hi, else inf (per lane).
  static void window(const Floats& j, const Floats& lo, const Floats& hi, const Floats& inf,
                     Floats* v) {
#ifdef SIGN_HAND_SCREEN_X86
    __m128 h[4], jj[4], a[4], b[4], f[4];
    std::memcpy(h, v, sizeof h);
    std::memcpy(jj, &j, sizeof jj);
    std::memcpy(a, &lo, sizeof a);
    std::memcpy(b, &hi, sizeof b);
    std::memcpy(f, &inf, sizeof f);
    for (int k = 0; k < 4; ++k) {
      const __m128 in = _mm_and_ps(_mm_cmpge_ps(jj[k], a[k]), _mm_cmple_ps(jj[k], b[k]));
      h[k] = _mm_or_ps(_mm_and_ps(in, h[k]), _mm_andnot_ps(in, f[k]));
    }
    std::memcpy(v, h, sizeof h);
#else
    for (int l = 0; l < kScreenLanes; ++l)
      if (!(j[l] >= lo[l] && j[l] <= hi[l])) (*v)[l] = inf[l];
#endif
  }
  static void move(const float* src, float* dst, std::size_t vectors, const int* from) {
    for (std::size_t v = 0; v < vectors; ++v)
      for (int l = 0; l < kScreenLanes; ++l)
        if (from[l] >= 0) dst[v * kScreenLanes + l] = src[v * kScreenLanes + from[l]];
  }
  // a > b ? a : b and a < b ? a : b per lane (the selects they replace).
  static Floats max(const Floats& a, const Floats& b) {
    Floats r;
    for (int l = 0; l < kScreenLanes; ++l) r[l] = a[l] > b[l] ? a[l] : b[l];
    return r;
  }
  static Floats min(const Floats& a, const Floats& b) {
    Floats r;
    for (int l = 0; l < kScreenLanes; ++l) r[l] = a[l] < b[l] ? a[l] : b[l];
    return r;
  }
  // Whether a[l] >= b[l] for some lane.
  static bool anyAtLeast(const Floats& a, const Floats& b) {
    bool any = false;
    for (int l = 0; l < kScreenLanes; ++l) any = any || a[l] >= b[l];
    return any;
  }
  static void sqrt(Floats* v) {
#ifdef SIGN_HAND_SCREEN_X86
    __m128 h[4];
    std::memcpy(h, v, sizeof h);
    for (__m128& x : h) x = _mm_sqrt_ps(x);
    std::memcpy(v, h, sizeof h);
#else
    for (int l = 0; l < kScreenLanes; ++l) (*v)[l] = __builtin_sqrtf((*v)[l]);
#endif
  }
};
SIGN_HAND_SCREEN_ENTRY_POINTS(Isa)
}  // namespace base
#ifdef SIGN_HAND_SCREEN_X86
#pragma GCC push_options
#pragma GCC target("avx2,fma")
namespace avx2 {
struct Isa {
  static void window(const Floats& j, const Floats& lo, const Floats& hi, const Floats& inf,
                     Floats* v) {
    __m256 h[2], jj[2], a[2], b[2], f[2];
    std::memcpy(h, v, sizeof h);
    std::memcpy(jj, &j, sizeof jj);
    std::memcpy(a, &lo, sizeof a);
    std::memcpy(b, &hi, sizeof b);
    std::memcpy(f, &inf, sizeof f);
    for (int k = 0; k < 2; ++k) {
      const __m256 in = _mm256_and_ps(_mm256_cmp_ps(jj[k], a[k], _CMP_GE_OQ),
                                      _mm256_cmp_ps(jj[k], b[k], _CMP_LE_OQ));
      h[k] = _mm256_blendv_ps(f[k], h[k], in);
    }
    std::memcpy(v, h, sizeof h);
  }
  // Per half of the output: each half of the source permuted, the right one picked per lane
  // (index >= 8: the upper), then blended into the kept lanes.
  static void move(const float* src, float* dst, std::size_t vectors, const int* from) {
    alignas(32) int index[kScreenLanes], upper[kScreenLanes], moved[kScreenLanes];
    for (int l = 0; l < kScreenLanes; ++l) {
      index[l] = from[l] < 0 ? 0 : from[l] & 7;
      upper[l] = from[l] >= 8 ? -1 : 0;
      moved[l] = from[l] >= 0 ? -1 : 0;
    }
    __m256i idx[2], up[2], mv[2];
    for (int h = 0; h < 2; ++h) {
      idx[h] = _mm256_load_si256(reinterpret_cast<const __m256i*>(index + 8 * h));
      up[h] = _mm256_load_si256(reinterpret_cast<const __m256i*>(upper + 8 * h));
      mv[h] = _mm256_load_si256(reinterpret_cast<const __m256i*>(moved + 8 * h));
    }
    for (std::size_t v = 0; v < vectors; ++v) {
      const float* s = src + v * kScreenLanes;
      float* d = dst + v * kScreenLanes;
      const __m256 lo = _mm256_loadu_ps(s), hi = _mm256_loadu_ps(s + 8);
      for (int h = 0; h < 2; ++h) {
        const __m256 pick =
            _mm256_blendv_ps(_mm256_permutevar8x32_ps(lo, idx[h]),
                             _mm256_permutevar8x32_ps(hi, idx[h]), _mm256_castsi256_ps(up[h]));
        _mm256_storeu_ps(d + 8 * h, _mm256_blendv_ps(_mm256_loadu_ps(d + 8 * h), pick,
                                                     _mm256_castsi256_ps(mv[h])));
      }
    }
  }
  static Floats max(const Floats& a, const Floats& b) {
    __m256 x[2], y[2];
    std::memcpy(x, &a, sizeof x);
    std::memcpy(y, &b, sizeof y);
    x[0] = _mm256_max_ps(x[0], y[0]);
    x[1] = _mm256_max_ps(x[1], y[1]);
    Floats r;
    std::memcpy(&r, x, sizeof r);
    return r;
  }
  static Floats min(const Floats& a, const Floats& b) {
    __m256 x[2], y[2];
    std::memcpy(x, &a, sizeof x);
    std::memcpy(y, &b, sizeof y);
    x[0] = _mm256_min_ps(x[0], y[0]);
    x[1] = _mm256_min_ps(x[1], y[1]);
    Floats r;
    std::memcpy(&r, x, sizeof r);
    return r;
  }
  static bool anyAtLeast(const Floats& a, const Floats& b) {
    __m256 x[2], y[2];
    std::memcpy(x, &a, sizeof x);
    std::memcpy(y, &b, sizeof y);
    return _mm256_movemask_ps(_mm256_or_ps(_mm256_cmp_ps(x[0], y[0], _CMP_GE_OQ),
                                           _mm256_cmp_ps(x[1], y[1], _CMP_GE_OQ))) != 0;
  }
  static void sqrt(Floats* v) {
    __m256 h[2];
    std::memcpy(h, v, sizeof h);
    h[0] = _mm256_sqrt_ps(h[0]);
    h[1] = _mm256_sqrt_ps(h[1]);
    std::memcpy(v, h, sizeof h);
  }
};
SIGN_HAND_SCREEN_ENTRY_POINTS(Isa)
}  // namespace avx2
#pragma GCC pop_options
#pragma GCC push_options
#pragma GCC target("avx2,fma,avx512f")
// GCC 12's avx512fintrin.h warns about its own masked sqrt's unused operand.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
namespace avx512 {
struct Isa {
  static void window(const Floats& j, const Floats& lo, const Floats& hi, const Floats& inf,
                     Floats* v) {
    const __m512 jj = reinterpret_cast<__m512>(j);
    const __mmask16 in = _mm512_cmp_ps_mask(jj, reinterpret_cast<__m512>(lo), _CMP_GE_OQ) &
                         _mm512_cmp_ps_mask(jj, reinterpret_cast<__m512>(hi), _CMP_LE_OQ);
    *v = reinterpret_cast<Floats>(
        _mm512_mask_blend_ps(in, reinterpret_cast<__m512>(inf), reinterpret_cast<__m512>(*v)));
  }
  static void move(const float* src, float* dst, std::size_t vectors, const int* from) {
    alignas(64) int index[kScreenLanes];
    __mmask16 moved = 0;
    for (int l = 0; l < kScreenLanes; ++l) {
      index[l] = from[l] < 0 ? 0 : from[l];
      if (from[l] >= 0) moved = static_cast<__mmask16>(moved | (1u << l));
    }
    const __m512i idx = _mm512_load_si512(index);
    for (std::size_t v = 0; v < vectors; ++v) {
      float* d = dst + v * kScreenLanes;
      _mm512_storeu_ps(d, _mm512_mask_permutexvar_ps(_mm512_loadu_ps(d), moved, idx,
                                                     _mm512_loadu_ps(src + v * kScreenLanes)));
    }
  }
  static Floats max(const Floats& a, const Floats& b) {
    return reinterpret_cast<Floats>(
        _mm512_max_ps(reinterpret_cast<__m512>(a), reinterpret_cast<__m512>(b)));
  }
  static Floats min(const Floats& a, const Floats& b) {
    return reinterpret_cast<Floats>(
        _mm512_min_ps(reinterpret_cast<__m512>(a), reinterpret_cast<__m512>(b)));
  }
  static bool anyAtLeast(const Floats& a, const Floats& b) {
    return _mm512_cmp_ps_mask(reinterpret_cast<__m512>(a), reinterpret_cast<__m512>(b),
                              _CMP_GE_OQ) != 0;
  }
  static void sqrt(Floats* v) {
    *v = reinterpret_cast<Floats>(_mm512_sqrt_ps(reinterpret_cast<__m512>(*v)));
  }
};
SIGN_HAND_SCREEN_ENTRY_POINTS(Isa)
}  // namespace avx512
#pragma GCC diagnostic pop
#pragma GCC pop_options
#endif

typedef void (*CostsFn)(const float*, float, const float*, const float*, int, int, int, int, float,
                        float*);
typedef void (*ProjectFn)(const float*, int, int, const float*, int, int, int, const double*,
                          double*, double*);
typedef int (*LanesFn)(const float*, const float*, const float*, const float*, int,
                       const DtwBand* const*, double, const double*, LaneBuffers*, double*, double*,
                       const void*, std::size_t, const double*, const float*);
typedef void (*KeoghFn)(const float*, const float*, int, int, const float*, float*, float*);
typedef void (*MoveFn)(const float*, float*, std::size_t, const int*);
struct Kernels {
  LanesFn lanes = base::lanes;
  CostsFn costs = base::costs;
  ProjectFn project = base::project;
  KeoghFn keogh = base::keogh;
  MoveFn move = base::move;
};
// The kernels follow the DTW's instruction set (dtw_distance.h: the best the machine has, or
// what useDtwInstructionSet() chose, so that tests and benchmarks can compare them); AVX2
// kernels also need FMA here.
const Kernels& kernels() {
#ifdef SIGN_HAND_SCREEN_X86
  static const Kernels k512{avx512::lanes, avx512::costs, avx512::project, avx512::keogh,
                            avx512::move};
  static const Kernels k2{avx2::lanes, avx2::costs, avx2::project, avx2::keogh, avx2::move};
  static const bool fma = (__builtin_cpu_init(), __builtin_cpu_supports("fma"));
  const std::string_view isa = dtwInstructionSet();
  if (isa == "avx512") return k512;
  if (isa == "avx2" && fma) return k2;
#endif
  static const Kernels base_kernels;
  return base_kernels;
}

}  // namespace

double screenDtw(const float* query, const float* query_norms, const float* columns,
                 const float* column_norms, int ld, int dims, const DtwBand& band,
                 const double* cell_after, double abandon_above, double scale,
                 ScreenBuffers* buffers, double* bound_at_abandon) {
  const int m = band.rows, n = band.cols;
  const double safety = screenSafety(m, n);
  const float c = static_cast<float>(4.0 * (dims + 16) * kU);
  const CostsFn costs = kernels().costs;
  buffers->a.assign(n + 1, kInfF);
  buffers->b.assign(n + 1, kInfF);
  buffers->cost.resize(ld);
  float* prev = buffers->a.data();  // column j at [j + 1]; [0] is column -1
  float* cur = buffers->b.data();
  float* cost = buffers->cost.data();
  prev[0] = 0.0f;  // row 0 starts from a virtual (-1, -1) of cost 0
  for (int i = 0; i < m; ++i) {
    const int lo = band.lo[i], hi = band.hi[i];
    costs(query + static_cast<std::size_t>(i) * dims, query_norms[i], columns, column_norms, ld,
          dims, lo / kScreenLanes * kScreenLanes, hi, c, cost);
    // Column lo - 1 of this buffer may hold a stale value of row i - 2 (windows move right).
    cur[lo] = kInfF;
    float left = kInfF, row_min = kInfF;
    for (int j = lo; j <= hi; ++j) {
      const float up = prev[j + 1], diag = prev[j];
      float best = up < diag ? up : diag;
      best = left < best ? left : best;
      const float v = cost[j] + best;
      cur[j + 1] = left = v;
      row_min = v < row_min ? v : row_min;
    }
    if (i == 0) prev[0] = kInfF;
    double bound;
    if (cell_after) {
      const double* after = cell_after + static_cast<std::size_t>(i) * n;
      bound = kInf;
      for (int j = lo; j <= hi; ++j) {
        const double v = static_cast<double>(cur[j + 1]) + after[j];
        bound = v < bound ? v : bound;
      }
    } else {
      bound = row_min;
    }
    bound *= safety;
    if (provablyWorse(bound, abandon_above, scale)) {
      if (bound_at_abandon) *bound_at_abandon = bound;
      return kInf;
    }
    std::swap(prev, cur);
  }
  return static_cast<double>(prev[n]) * safety;
}

void screenLaneBlock(const double* const* frames, const int* lengths, int count, int stride,
                     int dims, std::vector<float>* out, std::vector<float>* norms) {
  int longest = 0;
  for (int l = 0; l < count; ++l) longest = std::max(longest, lengths[l]);
  const int n = laneBlockFrames(longest);
  out->assign(static_cast<std::size_t>(n) * dims * kScreenLanes, 0.0f);
  norms->assign(static_cast<std::size_t>(n) * kScreenLanes, 0.0f);
  for (int l = 0; l < count; ++l)
    for (int j = 0; j < lengths[l]; ++j) {
      const double* f = frames[l] + static_cast<std::size_t>(j) * stride;
      for (int k = 0; k < dims; ++k)
        (*out)[(static_cast<std::size_t>(j) * dims + k) * kScreenLanes + l] =
            static_cast<float>(f[k]);
      (*norms)[static_cast<std::size_t>(j) * kScreenLanes + l] =
          static_cast<float>(squaredNorm(f, dims));
    }
}

int screenDtwLanes(const float* query, const float* query_norms, const float* values,
                   const float* norms, int dims, const DtwBand* const* bands, double best,
                   const double* scale, LaneBuffers* buffers, double* out, double* bound_at_abandon,
                   const void* next, std::size_t next_bytes, const double* slack,
                   const float* suffix) {
  return kernels().lanes(query, query_norms, values, norms, dims, bands, best, scale, buffers, out,
                         bound_at_abandon, next, next_bytes, slack, suffix);
}

void screenKeoghLanes(const float* envelope, const float* values, int dims, int cols,
                      const float* margin, double* out, float* terms) {
  float sums[kScreenLanes];
  kernels().keogh(envelope, values, dims, cols, margin, sums, terms);
  const double keep = 1.0 - 2.0 * (cols + 2) * kU;
  for (int l = 0; l < kScreenLanes; ++l) out[l] = static_cast<double>(sums[l]) * keep;
}

void screenMoveLanes(const float* src, float* dst, std::size_t vectors, const int* from) {
  kernels().move(src, dst, vectors, from);
}

void screenProject(const float* query_columns, int rows, const float* columns, int cols, int dims,
                   const double* direction, double* alpha, double* beta) {
  kernels().project(query_columns, screenStride(rows), rows, columns, screenStride(cols), cols,
                    dims, direction, alpha, beta);
}

double projectedSuffixBounds(const double* alpha, const double* beta, const DtwBand& band,
                             double margin, std::vector<double>* cell_after,
                             std::vector<double>* scratch) {
  const int m = band.rows, n = band.cols;
  scratch->assign(2 * (static_cast<std::size_t>(m) + n + 2), kInf);
  double* row_min = scratch->data();  // m + 1 values, then their suffix sums in place
  double* col_min = row_min + m + 1;  // n + 1 values, likewise
  cell_after->resize(static_cast<std::size_t>(m) * n);
  for (int i = 0; i < m; ++i) {
    const double a = alpha[i];
    double r = kInf;
    for (int j = band.lo[i]; j <= band.hi[i]; ++j) {
      const double d = (a > beta[j] ? a - beta[j] : beta[j] - a) - margin;
      const double c = d > 0.0 ? d : 0.0;
      r = c < r ? c : r;
      col_min[j] = c < col_min[j] ? c : col_min[j];
    }
    row_min[i] = r;
  }
  row_min[m] = 0.0;
  col_min[n] = 0.0;
  for (int i = m - 1; i >= 0; --i) row_min[i] += row_min[i + 1];
  for (int j = n - 1; j >= 0; --j) col_min[j] += col_min[j + 1];
  for (int i = 0; i < m; ++i) {
    double* out = cell_after->data() + static_cast<std::size_t>(i) * n;
    const double r = row_min[i + 1];
    for (int j = band.lo[i]; j <= band.hi[i]; ++j) {
      const double c = col_min[j + 1];
      out[j] = r > c ? r : c;
    }
  }
  return row_min[0] > col_min[0] ? row_min[0] : col_min[0];
}

}  // namespace sign_hand::core
