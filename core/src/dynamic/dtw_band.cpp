#include "sign_hand/dynamic/dtw_band.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sign_hand::core {
namespace {

long long floorDiv(long long a, long long b) {  // b > 0
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}
long long ceilDiv(long long a, long long b) { return -floorDiv(-a, b); }

}  // namespace

long long sakoeChibaWidth(int rows, int cols, double radius) {
  const long long m1 = rows - 1, n1 = cols - 1;
  const double exact = 2.0 * radius * static_cast<double>(m1 * n1);
  return std::max({static_cast<long long>(std::ceil(exact * (1.0 - 1e-12))), m1, n1});
}

int DtwBand::cells() const {
  int n = 0;
  for (int i = 0; i < rows; ++i) n += hi[i] - lo[i] + 1;
  return n;
}

void makeSakoeChibaBand(int rows, int cols, double radius, DtwBand* band) {
  if (rows < 1 || cols < 1)
    throw std::invalid_argument("DTW band: series lengths must be >= 1 (" + std::to_string(rows) +
                                " x " + std::to_string(cols) + ")");
  if (!(radius >= 0.0 && radius <= 1.0))
    throw std::invalid_argument("DTW band: radius must be within [0, 1]");
  band->rows = rows;
  band->cols = cols;
  band->lo.resize(rows);
  band->hi.resize(rows);
  if (rows == 1 || cols == 1) {
    // One of the series is a single frame: the only path runs along the whole other series.
    for (int i = 0; i < rows; ++i) {
      band->lo[i] = 0;
      band->hi[i] = cols - 1;
    }
    return;
  }
  const long long m1 = rows - 1;
  const long long n1 = cols - 1;
  const long long w = sakoeChibaWidth(rows, cols, radius);
  for (int i = 0; i < rows; ++i) {
    // 2 |i n1 - j m1| <= w  <=>  (2 i n1 - w) / (2 m1) <= j <= (2 i n1 + w) / (2 m1)
    const long long lo = ceilDiv(2 * i * n1 - w, 2 * m1);
    const long long hi = floorDiv(2 * i * n1 + w, 2 * m1);
    band->lo[i] = static_cast<int>(std::max(0LL, lo));
    band->hi[i] = static_cast<int>(std::min(n1, hi));
  }
}

DtwBand sakoeChibaBand(int rows, int cols, double radius) {
  DtwBand band;
  makeSakoeChibaBand(rows, cols, radius, &band);
  return band;
}

}  // namespace sign_hand::core
