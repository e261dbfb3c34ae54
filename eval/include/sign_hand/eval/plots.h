// The evaluation figures, drawn with cairo (figure.h):
//  - a confusion heat map (rows original class, columns predicted, as thesis Tables 4.6-4.12
//    and 5.3-5.4; a "rej" column when anything was rejected), each cell shaded by the
//    fraction of its row and labelled with it;
//  - accuracy against prediction time, one marker per classifier, time on a log axis
//    (the thesis' trade-off of 4.6.3 and 5.6.2: k-NN most accurate but slowest).
#pragma once

#include <string>
#include <vector>

#include "sign_hand/eval/evaluation.h"
#include "sign_hand/eval/figure.h"

namespace sign_hand::eval {

// Where the heat map's grid lies: cell (row r, column c) covers the pixels
// [left + c * cell, left + (c + 1) * cell) x [top + r * cell, top + (r + 1) * cell).
struct HeatMapLayout {
  int left = 0, top = 0, cell = 0;
  int rows = 0, cols = 0;  // cols: one per class, and "rej" when anything was rejected
  int width = 0, height = 0;
};
HeatMapLayout confusionHeatMapLayout(const ConfusionMatrix& matrix, const std::string& title);

// White (fraction 0) to a dark blue (1): the heat map's cell colour.
Rgb heatColour(double fraction);

Figure plotConfusionHeatMap(const ConfusionMatrix& matrix, const std::string& title);

struct ScatterPoint {
  std::string label;        // drawn beside the marker
  double us_per_sample;     // x, > 0 (log axis)
  double accuracy_percent;  // y
  bool hollow = false;      // e.g. the thesis' figures beside the project's
  int series = 0;           // colour index (same classifier, same colour)
};

// The marker colour of a series (colour-blind-safe Okabe-Ito hues, repeating after 7).
Rgb seriesColour(int series);

// Throws std::invalid_argument for no points or a non-positive time.
Figure plotAccuracyTime(const std::vector<ScatterPoint>& points, const std::string& title);

}  // namespace sign_hand::eval
