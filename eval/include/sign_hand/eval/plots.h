// The evaluation figures, drawn into RgbImage (png_image.h) with the built-in font:
//  - a confusion heat map (rows original class, columns predicted, as thesis Tables 4.6-4.12
//    and 5.3-5.4; a "rej" column when anything was rejected), each cell shaded by the
//    fraction of its row and labelled with it;
//  - accuracy against prediction time, one marker per classifier, time on a log axis
//    (the thesis' trade-off of 4.6.3 and 5.6.2: k-NN most accurate but slowest).
#pragma once

#include <string>
#include <vector>

#include "sign_hand/eval/evaluation.h"
#include "sign_hand/eval/png_image.h"

namespace sign_hand::eval {

RgbImage plotConfusionHeatMap(const ConfusionMatrix& matrix, const std::string& title);

struct ScatterPoint {
  std::string label;      // drawn beside the marker
  double us_per_sample;   // x, > 0 (log axis)
  double accuracy_percent;  // y
  bool hollow = false;    // e.g. the thesis' figures beside the project's
  int series = 0;         // colour index (same classifier, same colour)
};

// Throws std::invalid_argument for no points or a non-positive time.
RgbImage plotAccuracyTime(const std::vector<ScatterPoint>& points, const std::string& title);

}  // namespace sign_hand::eval
