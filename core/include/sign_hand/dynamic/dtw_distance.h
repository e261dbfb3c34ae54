// N-dimensional DTW (thesis 5.4.2, eq. 16-17) and its LB_Keogh lower bound, on frames laid
// out for speed.
//
// Layout: frames are padded with zeros to a multiple of four doubles ("stride"), so the local
// cost is a fixed-shape loop over four-lane vectors with four running sums, vectorised
// without -ffast-math. The padding contributes exactly zero to every distance and bound. On
// x86-64 the kernels are also compiled for AVX2 and picked at load time; the summation order
// is fixed by the code (and neither target has FMA to contract with), so both compute
// bit-identical results. The DP runs two rows at a time, one column apart, to overlap the
// two rows' add-min chains; every cell is still evaluated with the same expression.
//
// Exactness contract (what lets the classifier prune without changing any result):
//  * The frame distance and the frame-to-box distance sum in the same order, and every box
//    coordinate gap is <= the corresponding |q - t| in floating point, so for any frame t
//    inside a box, boxDistance(q, box) <= frameDistance(q, t) holds bit-for-bit (rounded
//    subtraction, multiplication, addition and sqrt are all monotone), not just in exact
//    arithmetic.
//  * Rounded addition of non-negative numbers is monotone, so the DTW total (a left fold of
//    local costs along the path, rows in order) is >= the left fold of one bound per row:
//    lowerBoundKeogh() <= dtwDistance() exactly.
//  * Early abandoning compares a bound re-associated from row minima and suffix sums; those
//    comparisons use kBoundSafety (see provablyWorse()) to absorb the rounding.
#pragma once

#include <limits>
#include <vector>

#include "sign_hand/dynamic/dtw_band.h"

namespace sign_hand::core {

constexpr int kDtwLanes = 4;
inline int paddedStride(int dims) { return (dims + kDtwLanes - 1) / kDtwLanes * kDtwLanes; }

// Copies `length` frames of `dims` values into `stride`-padded rows (out resized).
void padFrames(const double* frames, int length, int dims, std::vector<double>* out);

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
};

// Sum of frame distances along the cheapest warping path inside the band (steps (1,0),
// (0,1), (1,1); starts at (0,0), ends at (M-1, N-1)). query: band.rows padded frames,
// tmpl: band.cols padded frames.
double dtwDistance(const double* query, const double* tmpl, int stride, const DtwBand& band, DtwRows* rows);

// As dtwDistance(), but gives up (returns +inf) as soon as a row proves the total exceeds
// `abandon_above * scale` in the sense of provablyWorse(): the row's minimum accumulated cost
// plus suffix_bound[i + 1], a lower bound of the cost still to come (suffix_bound has
// band.rows + 1 entries, suffix_bound[rows] = 0; pass nullptr to use the row minimum alone).
// When it does not give up, the result is bit-identical to dtwDistance().
double dtwDistanceAbandoning(const double* query, const double* tmpl, int stride, const DtwBand& band,
                             const double* suffix_bound, double abandon_above, double scale, DtwRows* rows,
                             double* bound_at_abandon = nullptr);

// The per-row envelope of a template under a band: for query row i, the per-dimension min
// and max of the template frames in columns [lo_i, hi_i]. Layout: row i at
// out[i * 2 * stride], lower corner then upper corner.
void templateEnvelope(const double* tmpl, int stride, const DtwBand& band, std::vector<double>* out);

// LB_Keogh for N-dimensional Euclidean DTW: every query row is matched at least once, to a
// template frame inside its window, hence inside its envelope box; the box distance is a
// lower bound of that local cost. Writes the per-row bounds to row_bound (band.rows values)
// and returns their left-fold sum; stops summing and returns the partial sum (still a lower
// bound) once provablyWorse(partial, best, scale).
double lowerBoundKeogh(const double* query, const double* envelope, int stride, int rows, double best, double scale,
                       double* row_bound);

// Sum over blocks of count[b] * boxDistance(means[b], box[b]): a coarse LB_Keogh on
// block-averaged query rows (valid in exact arithmetic by convexity of the distance to a
// box), for ordering a search only. boxes: per block, lower corner then upper corner.
double blockBoundKey(const double* means, const double* boxes, const int* count, int blocks, int stride);

}  // namespace sign_hand::core
