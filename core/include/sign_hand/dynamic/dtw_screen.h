// A cheap lower bound of the banded DTW, to rule templates out before the exact DP (issue 10:
// the all-templates search at 2000 templates x 66-D).
//
// The exact DP (dtw_distance.h) is double precision with the local cost sqrt(sum (q - t)^2)
// in a fixed summation order, so that every search and every instruction set gives the same
// bits. This screen is single precision, with the local cost as |q|^2 + |t|^2 - 2 q.t (the dot
// product a multiply-add chain, fused where the machine has FMA), on 16 columns per vector. A
// 66-D template in this form takes 8.4 KB instead of 21 KB (30 frames), and the screen costs a
// fraction of the exact DP. It is never an answer: a template it cannot rule out gets the exact
// DP, so the search's results stay bit-identical to the exhaustive search.
//
// Why it is a lower bound of the exact DP's (rounded) total, in floating point (u = 2^-24):
//  * Local cost. Rounding the inputs to float, the squared norms (computed in double, then
//    rounded), the dot product (n = dims terms, fused or not) and the final additions each
//    err by a multiple of u (|q|^2 + |t|^2): in all at most (2 n + 30) u (|q|^2 + |t|^2),
//    the final sqrt's rounding included. The screen subtracts c (|q|^2 + |t|^2) with
//    c = 4 (n + 16) u, and 1e-30 for underflow, before the sqrt: so its cost never exceeds the
//    exact DP's rounded local cost (whose own relative error, < (n + 2) 2^-53, is far inside
//    the same slack). Values beyond 1e15 in magnitude are not screened (float overflow).
//  * Path sums. The float DP's value at a cell is at most (1 + u)^P times the exact sum, along
//    any path of P cells, of the screen's cell costs; P <= M + N. Every total and every
//    partial total is multiplied by screenSafety(M, N) = 1 - 4 u (M + N + 4) before it is
//    compared, and the comparison is provablyWorse() (which absorbs the double rounding).
#pragma once

#include <vector>

#include "sign_hand/dynamic/dtw_band.h"

namespace sign_hand::core {

constexpr int kScreenLanes = 16;
// Leading dimension of a template's screen columns: a whole number of 16-float vectors (one
// cache line each); the vectors start at multiples of 16 columns.
inline int screenStride(int length) {
  return (length + kScreenLanes - 1) / kScreenLanes * kScreenLanes;
}
// Multiplier of every screened total before comparison (see above).
double screenSafety(int rows, int cols);
// Largest frame norm that may be screened; beyond it the search uses the exact DP alone.
constexpr double kScreenMaxNorm = 1e15;

// A template in the screen's form: out gets dims x screenStride(length) floats (value k of
// frame j at k * ld + j, zero padding), norms gets screenStride(length) squared frame norms
// (zero padding). frames: row layout (stride apart), the first `dims` values are used.
void screenColumns(const double* frames, int length, int stride, int dims, std::vector<float>* out,
                   std::vector<float>* norms);
// A query in the screen's form: rows x dims floats (row i at i * dims) and rows squared norms.
void screenRows(const double* frames, int rows, int stride, int dims, std::vector<float>* out,
                std::vector<float>* norms);

// The screen's row buffers, reused between calls.
struct ScreenBuffers {
  std::vector<float> a, b, cost;
};

// A lower bound of dtwDistance()'s raw total of the query (screenRows()) against the template
// (screenColumns(), ld = screenStride(band.cols)), already multiplied by screenSafety(); or +inf
// as soon as a row proves the total exceeds abandon_above * scale (provablyWorse()): with
// cell_after (projectedDtwBounds(), band.rows x band.cols), the row's cheapest accumulated cost
// plus the bound of what follows the cell; without, the row's minimum. *bound_at_abandon gets
// the (safe) bound that gave up.
double screenDtw(const float* query, const float* query_norms, const float* columns,
                 const float* column_norms, int ld, int dims, const DtwBand& band,
                 const double* cell_after, double abandon_above, double scale,
                 ScreenBuffers* buffers, double* bound_at_abandon);

// Lane blocks: up to kScreenLanes templates side by side, one per vector lane, so that one
// vector instruction advances the screen DPs of all of them (each lane with its own band,
// length and early abandoning). The per-template form above spends most of a row on
// alignment (a window of ~16 columns spans two vectors) and runs one add-min chain per
// template; here every lane of every multiply-add is a cell of some template's band, and one
// chain serves 16 templates. Same local cost, same rounding argument, same screenSafety().
// Layout: value k of frame j of lane l at [(j * dims + k) * kScreenLanes + l], squared norms
// at [j * kScreenLanes + l]; laneBlockFrames(longest) frames, zero padding (the cost kernel
// reads up to kLaneCells - 1 frames past a window).
constexpr int kLaneCells = 8;  // cells per step of the lane cost kernel (independent chains)
inline int laneBlockFrames(int longest) { return longest + kLaneCells; }
// frames[l]: lane l's template in row layout (stride apart, the first `dims` values used),
// lengths[l] frames; count <= kScreenLanes (the other lanes stay zero). out gets
// laneBlockFrames(max length) * dims * kScreenLanes floats, norms the squared norms.
void screenLaneBlock(const double* const* frames, const int* lengths, int count, int stride,
                     int dims, std::vector<float>* out, std::vector<float>* norms);

// The lane block's buffers, reused between calls.
struct LaneBuffers {
  std::vector<float> a, b, cost, lo, hi, query, query_norms, columns, zeros;
  std::vector<int> ulo, uhi;
};

// screenDtw() for every lane of a block at once: bands[l] is lane l's band (rows: the query's
// length, the same for all lanes; cols: the lane's length), nullptr for a lane to skip. Lane l
// gives up as soon as a row's minimum proves provablyWorse(bound, best, scale[l]); out[l] is
// then +inf and bound_at_abandon[l] the (safe) bound that gave up; else out[l] is a lower bound
// of dtwDistance()'s raw total, already multiplied by screenSafety() (skipped lanes: +inf,
// bound 0). Returns the number of lanes that did not give up. next, next_bytes: memory the
// caller reads next (the next block), asked for ahead while this block is screened (may be
// nullptr, 0). slack (nullptr: none): per lane, subtracted from every bound before it is
// compared and from out[l] and bound_at_abandon[l] (the embedding's rounding margin,
// dtw_embedding.h: the block then holds embedded frames, and the bounds are of the series they
// were embedded from).
// suffix (nullptr: none): per lane l and column j, at [j * kScreenLanes + l] for j <= cols, a
// float lower bound of what the columns from j on add to any path (0 from the lane's length
// on): the sums from j of screenKeoghLanes()'s terms. A row's bound is then the least, over
// its cells (i, j), of the DP's value plus suffix[j + 1], not the DP's row minimum alone:
// after its last cell (i, j) in row i, a warping path visits every column j' > j (at cells
// other than its first i + 1 rows'), and each visit costs at least column j''s term. Why the
// float sum is still a safe bound: the DP's value is at most (1 + u)^P times its exact path
// sum (P <= rows + cols cells), the float suffix sum at most (1 + u)^cols times its exact sum,
// their sum one more rounding: (1 + u)^(rows + 2 cols + 1) <= 1 / screenSafety() (its factor 4
// covers twice that), so bound x screenSafety() stays below the exact sum of the costs and
// terms, which the exact DTW of the (embedded) series exceeds (the terms and the screen's
// costs both bound the same cell distances from below).
int screenDtwLanes(const float* query, const float* query_norms, const float* values,
                   const float* norms, int dims, const DtwBand* const* bands, double best,
                   const double* scale, LaneBuffers* buffers, double* out, double* bound_at_abandon,
                   const void* next = nullptr, std::size_t next_bytes = 0,
                   const double* slack = nullptr, const float* suffix = nullptr);

// LB_Keogh of a lane block the other way round (the query's envelope, the templates' frames):
// on every warping path each template frame j meets some query row of its column's window,
// so the DTW total is at least the sum over the frames of their distances to the box of those
// rows. envelope: per column j < cols, the box of the query rows of column j's window (the
// union over the lanes' bands), dims lower then dims upper values; values: the block
// (screenLaneBlock()), every lane of length cols. margin[l]: what the float rounding of the
// inputs may add to lane l's per-frame distance (2^-23 (max |t_j| + 2 sqrt(dims) max |q_i|)
// covers it), subtracted per frame. out[l]: a lower bound of the DTW total of the series whose
// float roundings the inputs are, per lane (compare with provablyWorse()). Cheaper than the
// DTW by the band's width: what rules out a far template before its DP. terms (nullptr:
// not wanted): per column j < cols and lane l, at [j * kScreenLanes + l], the column's term
// (its rounded-down distance to the box, less the margin, at least 0; floats): each is a lower
// bound of every cost of column j in the lane's band (screenDtwLanes()'s suffix).
void screenKeoghLanes(const float* envelope, const float* values, int dims, int cols,
                      const float* margin, double* out, float* terms = nullptr);

// Moves lanes between arrays of `vectors` vectors of kScreenLanes floats (lane blocks and their
// per-frame values): for every lane l with from[l] >= 0, dst's lane l of each vector becomes
// src's lane from[l]; dst's other lanes are kept. Exact (a copy).
void screenMoveLanes(const float* src, float* dst, std::size_t vectors, const int* from);

// The projections of projectedDtwBounds() computed from the screen's forms (single precision):
// alpha[i] = u.q_i (rows values, the query in screenColumns() form), beta[j] = u.t_j (cols
// values). Their error is below (dims + 4) 2^-24 (max |q| + max |t|) for |u| = 1 (add it to
// the projection's margin).
void screenProject(const float* query_columns, int rows, const float* columns, int cols, int dims,
                   const double* direction, double* alpha, double* beta);

// A cheaper form of projectedDtwBoundsFrom()'s bounds: with the cell bounds c_ij =
// max(0, |alpha_i - beta_j| - margin), what follows cell (i, j) on any path is at least the
// sum over the later rows of their cheapest cell, and at least the same over the later
// columns (a path visits every row and every column). cell_after(i, j) is the larger of the
// two; the result, the larger of the two whole sums, bounds the whole DTW. Re-associated
// sums: compare with provablyWorse(). Linear work, vectorisable, where the DTW of the
// projections is a chain of dependent adds and mins over every cell; on data whose
// projections differ by a shift (what the direction is chosen for) the two agree.
double projectedSuffixBounds(const double* alpha, const double* beta, const DtwBand& band,
                             double margin, std::vector<double>* cell_after,
                             std::vector<double>* scratch);

}  // namespace sign_hand::core
