// The Sakoe-Chiba band of a DTW cost matrix (thesis 5.4.2, radius 0.25), for series of equal
// or unequal length.
//
// Rows are the query's M frames, columns the template's N frames. A cell (i, j) is inside the
// band when its distance from the diagonal, measured in fractions of each series' length, is
// at most the radius:  |i / (M-1) - j / (N-1)| <= radius. In integers (no rounding surprises):
//
//     2 |i (N-1) - j (M-1)| <= W,   W = max(ceil(2 radius (M-1)(N-1)), M-1, N-1).
//
// The two floors on W make the band always admit a warping path: W >= N-1 keeps consecutive
// rows' windows touching when the template is longer (the diagonal climbs more than one
// column per row), W >= M-1 keeps every row non-empty when it is shorter. With equal lengths
// radius 0 is exactly the diagonal (lock-step Euclidean matching) and radius 1 is the whole
// matrix (unconstrained DTW). The condition is symmetric: swapping the series transposes the
// band.
#pragma once

#include <vector>

namespace sign_hand::core {

struct DtwBand {
  int rows = 0;
  int cols = 0;
  std::vector<int> lo;  // per row, first column inside the band
  std::vector<int> hi;  // per row, last column inside the band (inclusive)

  int cells() const;
};

// W above. The product 2 radius (M-1)(N-1) is shrunk by a relative 1e-12 before rounding up,
// so that a radius like 0.05 whose product is an integer in exact arithmetic (21 for 15 x 16)
// does not gain a cell from a rounding error.
long long sakoeChibaWidth(int rows, int cols, double radius);

// Fills *band (reusing its capacity). Throws std::invalid_argument unless rows, cols >= 1 and
// 0 <= radius <= 1.
void makeSakoeChibaBand(int rows, int cols, double radius, DtwBand* band);
DtwBand sakoeChibaBand(int rows, int cols, double radius);

}  // namespace sign_hand::core
