// N-dimensional DTW (thesis 5.4.2, eq. 16-17) and its LB_Keogh lower bounds, on frames laid
// out for speed.
//
// Layouts. The row layout pads every frame with zeros to a multiple of four doubles
// ("stride"); it is the API's exchange format. The kernels work several cells (or four rows)
// side by side, one per vector lane, so their inputs are transposed:
//  * columns (columnFrames()): a template's value k of frame j at [k * ld + j], ld =
//    columnStride(length), for the DP's local costs of four (AVX-512: eight) consecutive
//    columns at once;
//  * row groups (groupRows(), groupEnvelope()): query rows and their LB_Keogh boxes four rows
//    at a time, value k of row 4 g + r at [(g * dims + k) * 4 + r] (boxes: lower corners,
//    then upper corners, of the same four rows).
// On x86-64 the kernels are compiled for SSE2, AVX2 and AVX-512F and picked at run time
// (dtwInstructionSet()); the summation order is fixed by the code, and no target has FMA to
// contract with, so all compute bit-identical results. The DP runs two rows at a time, one
// column apart, to overlap the two rows' add-min chains; every cell is still evaluated with
// the same expression.
//
// Exactness contract (what lets the classifier prune without changing any result):
//  * Every squared distance, in every layout, sums the values in one order: value k into
//    accumulator k % 4, in increasing k, then (s0 + s1) + (s2 + s3). Padding values add +0,
//    which is exact. So a local cost is bit-identical in every layout (frameDistance() is
//    the DP's local cost), and the frame-to-box distance, whose every coordinate gap is <=
//    the corresponding |q - t| in floating point, satisfies boxDistance(q, box) <=
//    frameDistance(q, t) bit-for-bit for any t inside the box (rounded subtraction,
//    multiplication, addition and sqrt are all monotone), not just in exact arithmetic.
//  * The DP's total is a left fold of local costs along one warping path, in path order.
//    Rounded addition of non-negative numbers is monotone, so it is >= the left fold, in the
//    same order, of one lower bound per path step of any subsequence of the path. LB_Keogh
//    takes one cell per query row (every row is visited, inside its window, so inside its
//    envelope box): lowerBoundKeogh() <= dtwDistance() exactly.
//  * Early abandoning compares a bound re-associated from row minima and suffix sums; those
//    comparisons use kBoundSafety (see provablyWorse()) to absorb the rounding.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "sign_hand/dynamic/dtw_band.h"

namespace sign_hand::core {

constexpr int kDtwLanes = 4;
constexpr int kDtwGroupRows = 4;  // query rows per LB_Keogh row group
inline int paddedStride(int dims) { return (dims + kDtwLanes - 1) / kDtwLanes * kDtwLanes; }
// Leading dimension of the column layout: >= length + 7, so that a group of eight columns
// starting at any frame stays inside the (zero-padded) buffer.
inline int columnStride(int length) { return (length + 3 * kDtwLanes - 1) / kDtwLanes * kDtwLanes; }
inline int rowGroups(int rows) { return (rows + kDtwGroupRows - 1) / kDtwGroupRows; }

// Copies `length` frames of `dims` values into `stride`-padded rows (out resized).
void padFrames(const double* frames, int length, int dims, std::vector<double>* out);
// The first `dims` values of `length` row-layout frames (stride apart) in the column layout
// (out resized, zero padding).
void columnFrames(const double* frames, int length, int stride, int dims, std::vector<double>* out);
// The first `dims` values of `rows` row-layout frames in row groups (zero padding).
void groupRows(const double* frames, int rows, int stride, int dims, std::vector<double>* out);
// A templateEnvelope() (row layout, stride) in row groups; padding rows get the box [0, 0],
// which the zero padding rows of groupRows() lie in.
void groupEnvelope(const double* envelope, int rows, int stride, int dims,
                   std::vector<double>* out);

// "avx512", "avx2", "sse2" or "portable": the kernels in use (by default the best the
// machine has).
const char* dtwInstructionSet();
// Switches every thread to the kernels of `name` (one of the above, or "best"), for tests and
// benchmarks that compare them; false, and nothing changed, if the machine lacks them.
bool useDtwInstructionSet(const std::string& name);

// Euclidean distance of two padded frames (eq. 16), and from a frame to the axis-aligned box
// [lo, hi] (0 inside it).
double frameDistance(const double* a, const double* b, int stride);
double boxDistance(const double* q, const double* lo, const double* hi, int stride);

// Relative slack for bounds that were re-associated (row minimum + suffix of row bounds) or
// divided by a length. 1e-9 is far above the accumulated rounding of any series this code
// accepts (relative error < 2 (M + N) 2^-53 for M + N < 10^6 frames) and far below any
// distance difference that matters.
constexpr double kBoundSafety = 1.0 - 1e-9;

// True if a series whose raw (unscaled) DTW total is at least `bound` cannot reach a scaled
// distance <= best, where scaled = raw / scale. Strict: a tie is never pruned, so the
// tie-break (lowest template index) sees every tied candidate.
inline bool provablyWorse(double bound, double best, double scale) {
  return bound * kBoundSafety > best * scale;
}

// The DP's row buffers, reused between calls (no allocation once they have grown to a length).
struct DtwRows {
  std::vector<double> a, b, c;
  std::vector<double> cost_a, cost_b;  // local costs of the two rows in progress
  std::vector<double> columns;         // the template, transposed by the row-layout forms
};

// Sum of frame distances along the cheapest warping path inside the band (steps (1,0),
// (0,1), (1,1); starts at (0,0), ends at (M-1, N-1)). query: band.rows padded frames,
// tmpl: band.cols padded frames.
double dtwDistance(const double* query, const double* tmpl, int stride, const DtwBand& band,
                   DtwRows* rows);

// Open-end DTW on the template's side, over the whole matrix (no band): (*totals)[j - 1] is the
// cheapest path's sum of frame distances from (0, 0) to (M-1, j-1), the whole query against
// the template's first j frames, for j = 1..N (totals resized to N). The same steps and local
// costs as dtwDistance(), so (*totals)[N-1] equals dtwDistance() under a radius-1 band. query:
// `rows` padded frames, tmpl: `cols` padded frames; scratch: reused between calls.
void dtwOpenEndTotals(const double* query, int rows, const double* tmpl, int cols, int stride,
                      std::vector<double>* scratch, std::vector<double>* totals);

// As dtwDistance(), but gives up (returns +inf) as soon as a row proves the total exceeds
// `abandon_above * scale` in the sense of provablyWorse(): the row's minimum accumulated cost
// plus suffix_bound[i + 1], a lower bound of the cost still to come (suffix_bound has
// band.rows + 1 entries, suffix_bound[rows] = 0; pass nullptr to use the row minimum alone).
// When it does not give up, the result is bit-identical to dtwDistance().
double dtwDistanceAbandoning(const double* query, const double* tmpl, int stride,
                             const DtwBand& band, const double* suffix_bound, double abandon_above,
                             double scale, DtwRows* rows, double* bound_at_abandon = nullptr);

// The same on a template in the column layout (ld = columnStride(band.cols)), of which the
// first `dims` values are used (the query's padding beyond them is ignored): the classifier's
// form, without the transposition. Bit-identical to the row-layout forms.
double dtwDistanceColumns(const double* query, int stride, const double* columns, int ld, int dims,
                          const DtwBand& band, DtwRows* rows);
double dtwDistanceColumnsAbandoning(const double* query, int stride, const double* columns, int ld,
                                    int dims, const DtwBand& band, const double* suffix_bound,
                                    double abandon_above, double scale, DtwRows* rows,
                                    double* bound_at_abandon = nullptr);

// As dtwDistanceColumnsAbandoning(), but each row's test is the cheapest path through the row:
// min over its cells (i, j) of the accumulated cost plus cell_after[i * band.cols + j], a lower
// bound of the cost that follows the cell on any path to the end (projectedDtwBounds()).
double dtwDistanceColumnsAbandoningCells(const double* query, int stride, const double* columns,
                                         int ld, int dims, const DtwBand& band,
                                         const double* cell_after, double abandon_above,
                                         double scale, DtwRows* rows,
                                         double* bound_at_abandon = nullptr);

// The per-row envelope of a template under a band: for query row i, the per-dimension min
// and max of the template frames in columns [lo_i, hi_i]. Layout: row i at
// out[i * 2 * stride], lower corner then upper corner.
void templateEnvelope(const double* tmpl, int stride, const DtwBand& band,
                      std::vector<double>* out);

// LB_Keogh for N-dimensional Euclidean DTW: every query row is matched at least once, to a
// template frame inside its window, hence inside its envelope box; the box distance is a
// lower bound of that local cost. Writes the per-row bounds to row_bound (band.rows values)
// and returns their left-fold sum; stops summing and returns the partial sum (still a lower
// bound) once provablyWorse(partial, best, scale).
double lowerBoundKeogh(const double* query, const double* envelope, int stride, int rows,
                       double best, double scale, double* row_bound);

// lowerBoundKeogh() on row groups (groupRows() of the query, groupEnvelope() of the
// envelope): the same per-row bounds, bit-identical, written to row_bound; the partial sum is
// tested against `best` after every group of four rows instead of every row.
double lowerBoundKeoghGroups(const double* query_groups, const double* envelope_groups, int dims,
                             int rows, double best, double scale, double* row_bound);

// A lower bound of the DTW on one projection, and from it, per cell, a bound of the cost still
// to come (the UCR suite's cumulative bound, on a path rather than per row).
// For a unit vector u (|u| = 1), |u.q_i - u.t_j| <= |q_i - t_j| (Cauchy-Schwarz), so the DTW of
// the two projected 1-D series, cells max(|u.q_i - u.t_j| - margin, row_bound[i]), is a lower
// bound of the DTW: row_bound (LB_Keogh's per-row bounds, or nullptr) bounds every cell of its
// row too, so the result is never below LB_Keogh's sum either. It sees what LB_Keogh's
// envelopes hide: a shift between the series (the mean-difference direction, what the
// classifier passes, captures it whole), which a window of +-25 % of a moving signal swallows.
// margin >= 1e-12 (max_i |q_i| + max_j |t_j|) covers the rounding of the dot products and of u
// (relative < 2 (dims + 4) 2^-53 of those norms for dims <= 1024), so each cell's bound stays
// <= the rounded local cost; the sums are re-associated, hence compared with kBoundSafety.
// Writes cell_after (band.rows x band.cols, only cells inside the band) for
// dtwDistanceColumnsAbandoningCells() and returns the bound of the whole DTW (+inf if the band
// admits no path). query_groups: the query in row groups (groupRows()), columns: the template
// in the column layout (ld = columnStride(band.cols)), both of `dims` values per frame;
// direction: dims values.
double projectedDtwBounds(const double* query_groups, const double* columns, int ld, int dims,
                          const DtwBand& band, const double* direction, double margin,
                          const double* row_bound, std::vector<double>* cell_after,
                          std::vector<double>* scratch);

// The same from projections already made: alpha[i] = u.q_i (band.rows values), beta[j] =
// u.t_j (band.cols values), each within `margin` of the exact projection of the rounded local
// cost's inputs (margin then as above, plus the projections' own error). scratch must not hold
// alpha or beta.
double projectedDtwBoundsFrom(const double* alpha, const double* beta, const DtwBand& band,
                              double margin, const double* row_bound,
                              std::vector<double>* cell_after, std::vector<double>* scratch);

// Sum over blocks of count[b] * boxDistance(means[b], box[b]): a coarse LB_Keogh on
// block-averaged query rows (valid in exact arithmetic by convexity of the distance to a
// box), for ordering a search only. boxes: per block, lower corner then upper corner.
double blockBoundKey(const double* means, const double* boxes, const int* count, int blocks,
                     int stride);

}  // namespace sign_hand::core
