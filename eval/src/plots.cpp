#include "sign_hand/eval/plots.h"

#include "sign_hand/eval/text_cells.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace sign_hand::eval {
namespace {

constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kGrid{225, 225, 225};
constexpr Rgb kAxis{90, 90, 90};

constexpr double kTitleSize = 15.0;
constexpr double kLabelSize = 11.0;

constexpr Rgb kPalette[] = {{0, 114, 178}, {213, 94, 0},   {0, 158, 115}, {204, 121, 167},
                            {230, 159, 0}, {86, 180, 233}, {0, 0, 0}};

// ".95"; "1.00"; "<.01" for a few samples (never a misleading ".00").
std::string cellText(double f) {
  std::string v = fmt("%.2f", f);
  if (v == "0.00") return "<.01";
  if (v[0] == '0') return v.substr(1);
  return v;
}

int ceilInt(double x) { return static_cast<int>(std::ceil(x)); }

std::string heatMapFooter(const ConfusionMatrix& m) {
  return "fraction of each row; " + std::to_string(m.total()) + " samples, accuracy " +
         fmt("%.2f", m.accuracyPercent()) + " %";
}

}  // namespace

Rgb heatColour(double f) {
  f = std::clamp(f, 0.0, 1.0);
  auto mix = [f](int a, int b) { return static_cast<std::uint8_t>(std::lround(a + (b - a) * f)); };
  return {mix(255, 8), mix(255, 48), mix(255, 107)};
}

Rgb seriesColour(int i) { return kPalette[static_cast<std::size_t>(std::abs(i)) % 7]; }

HeatMapLayout confusionHeatMapLayout(const ConfusionMatrix& m, const std::string& title) {
  const Figure scratch(1, 1);  // text measurement only
  HeatMapLayout l;
  l.rows = static_cast<int>(m.classNames().size());
  l.cols = l.rows + (m.rejected() > 0 ? 1 : 0);
  double longest = scratch.textWidth("rej");
  for (const std::string& s : m.classNames()) longest = std::max(longest, scratch.textWidth(s));
  l.cell = std::max(34, ceilInt(longest) + 8);
  l.left = 30 + ceilInt(longest) + 10;
  l.top = 62;
  l.width =
      std::max({l.left + l.cols * l.cell + 20, ceilInt(scratch.textWidth(title, kTitleSize)) + 20,
                l.left + ceilInt(scratch.textWidth(heatMapFooter(m))) + 10});
  l.height = l.top + l.rows * l.cell + 40;
  return l;
}

Figure plotConfusionHeatMap(const ConfusionMatrix& m, const std::string& title) {
  const HeatMapLayout l = confusionHeatMapLayout(m, title);
  const std::vector<std::string>& names = m.classNames();
  const int grid_w = l.cols * l.cell, grid_h = l.rows * l.cell;
  Figure fig(l.width, l.height);

  fig.text(10, 8, title, kBlack, kTitleSize);
  fig.text(l.left + grid_w / 2.0, 30, "predicted class", kAxis, kLabelSize, TextAlign::kCentre);
  fig.textUp(14, l.top + grid_h / 2.0, "original class", kAxis);
  for (int c = 0; c < l.cols; ++c)
    fig.text(l.left + c * l.cell + l.cell / 2.0, l.top - 16, c < l.rows ? names[c] : "rej", kBlack,
             kLabelSize, TextAlign::kCentre);
  for (int r = 0; r < l.rows; ++r) {
    const std::size_t total = m.rowTotal(r);
    const int y0 = l.top + r * l.cell;
    fig.text(l.left - 6, y0 + l.cell / 2.0 - 7, names[r], kBlack, kLabelSize, TextAlign::kRight);
    for (int c = 0; c < l.cols; ++c) {
      const std::size_t k = c < l.rows ? m.count(r, c) : m.rowRejected(r);
      const double f = total ? static_cast<double>(k) / total : 0.0;
      const int x0 = l.left + c * l.cell;
      fig.fillRect(x0, y0, l.cell, l.cell, heatColour(f));
      if (k > 0)
        fig.text(x0 + l.cell / 2.0, y0 + l.cell / 2.0 - 7, cellText(f), f > 0.5 ? kWhite : kBlack,
                 kLabelSize, TextAlign::kCentre);
    }
  }
  for (int i = 1; i < l.cols; ++i)
    fig.line(l.left + i * l.cell, l.top, l.left + i * l.cell, l.top + grid_h - 1, kGrid);
  for (int i = 1; i < l.rows; ++i)
    fig.line(l.left, l.top + i * l.cell, l.left + grid_w - 1, l.top + i * l.cell, kGrid);
  // The frame lies just outside the cells, so that it hides none of them.
  fig.strokeRect(l.left - 1, l.top - 1, grid_w + 2, grid_h + 2, kAxis);
  fig.text(l.left, l.top + grid_h + 12, heatMapFooter(m), kAxis);
  return fig;
}

Figure plotAccuracyTime(const std::vector<ScatterPoint>& points, const std::string& title) {
  if (points.empty()) throw std::invalid_argument("accuracy-time plot: no points");
  double xmin = points.front().us_per_sample, xmax = xmin;
  double ymin = points.front().accuracy_percent;
  for (const ScatterPoint& p : points) {
    if (!(p.us_per_sample > 0) || !std::isfinite(p.us_per_sample))
      throw std::invalid_argument("accuracy-time plot: time of '" + p.label + "' must be positive");
    xmin = std::min(xmin, p.us_per_sample);
    xmax = std::max(xmax, p.us_per_sample);
    ymin = std::min(ymin, p.accuracy_percent);
  }
  // Whole decades on x; y from a round value below the lowest accuracy to 100.
  const int d0 = static_cast<int>(std::floor(std::log10(xmin)));
  int d1 = static_cast<int>(std::ceil(std::log10(xmax)));
  if (d1 == d0) ++d1;
  const double y0 = std::max(0.0, std::min(95.0, std::floor((ymin - 1.0) / 5.0) * 5.0));
  const double y1 = 100.0;

  const int width = 640, height = 420;
  const int left = 70, right = width - 150, top = 50, bottom = height - 60;
  Figure fig(width, height);
  fig.text(10, 10, title, kBlack, kTitleSize);
  auto px = [&](double us) {
    return left + static_cast<int>(std::lround((std::log10(us) - d0) / (d1 - d0) * (right - left)));
  };
  auto py = [&](double acc) {
    return bottom - static_cast<int>(std::lround((acc - y0) / (y1 - y0) * (bottom - top)));
  };
  // Grid and ticks.
  for (int d = d0; d <= d1; ++d) {
    const int x = px(std::pow(10.0, d));
    fig.line(x, top, x, bottom, kGrid);
    for (int k = 2; k < 10 && d < d1; ++k) {
      const int xm = px(k * std::pow(10.0, d));
      fig.line(xm, bottom - 3, xm, bottom, kAxis);
    }
    fig.text(x, bottom + 6, fmt("%g", std::pow(10.0, d)), kBlack, kLabelSize, TextAlign::kCentre);
  }
  const double ystep = (y1 - y0) > 20 ? 10.0 : (y1 - y0) > 8 ? 2.0 : 1.0;
  for (double a = y0; a <= y1 + 1e-9; a += ystep) {
    const int y = py(a);
    fig.line(left, y, right, y, kGrid);
    fig.text(left - 6, y - 7, fmt("%g", a), kBlack, kLabelSize, TextAlign::kRight);
  }
  fig.strokeRect(left, top, right - left + 1, bottom - top + 1, kAxis);
  fig.text((left + right) / 2.0, bottom + 24, "prediction time per sample (us, log scale)", kAxis,
           kLabelSize, TextAlign::kCentre);
  fig.textUp(16, (top + bottom) / 2.0, "accuracy (%)", kAxis);

  // Markers, 11 x 11 pixels centred on the point: filled (this project), hollow (thesis),
  // labels beside them.
  for (const ScatterPoint& p : points) {
    const int x = px(p.us_per_sample);
    const int y = py(std::max(p.accuracy_percent, y0));
    const Rgb c = seriesColour(p.series);
    if (p.hollow) {
      fig.strokeRect(x - 5, y - 5, 11, 11, c);
      fig.strokeRect(x - 4, y - 4, 9, 9, c);
    } else {
      fig.fillRect(x - 5, y - 5, 11, 11, c);
    }
    fig.text(x + 9, y - 7, p.label, c);
  }
  // Legend for the marker styles.
  const int lx = right + 12;
  fig.fillRect(lx, top + 4, 9, 9, kAxis);
  fig.text(lx + 14, top + 2, "this project", kBlack);
  fig.strokeRect(lx, top + 20, 9, 9, kAxis);
  fig.text(lx + 14, top + 18, "thesis", kBlack);
  return fig;
}

}  // namespace sign_hand::eval
