#include "sign_hand/eval/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "sign_hand/eval/bitmap_font.h"

namespace sign_hand::eval {
namespace {

constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kGrid{225, 225, 225};
constexpr Rgb kAxis{90, 90, 90};

// Distinct, colour-blind-safe hues (Okabe-Ito).
constexpr Rgb kPalette[] = {{0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {204, 121, 167},
                            {230, 159, 0}, {86, 180, 233}, {0, 0, 0}};

Rgb seriesColour(int i) { return kPalette[static_cast<std::size_t>(std::abs(i)) % 7]; }

// White (0) to a dark blue (1).
Rgb heat(double f) {
  f = std::clamp(f, 0.0, 1.0);
  auto mix = [f](int a, int b) { return static_cast<std::uint8_t>(std::lround(a + (b - a) * f)); };
  return {mix(255, 8), mix(255, 48), mix(255, 107)};
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

void drawCentred(RgbImage* img, int cx, int y, const std::string& s, Rgb c, int scale = 1) {
  drawText(img, cx - textWidth(s, scale) / 2, y, s, c, scale);
}

}  // namespace

RgbImage plotConfusionHeatMap(const ConfusionMatrix& m, const std::string& title) {
  const std::vector<std::string>& names = m.classNames();
  const int n = static_cast<int>(names.size());
  const bool rej = m.rejected() > 0;
  const int cols = n + (rej ? 1 : 0);
  std::size_t longest = 3;
  for (const std::string& s : names) longest = std::max(longest, s.size());
  const int cell = std::max(34, static_cast<int>(longest) * kGlyphAdvance + 6);
  const int left = 30 + static_cast<int>(longest) * kGlyphAdvance + 8;
  const int top = 62;
  const int width = left + cols * cell + 20;
  const int height = top + n * cell + 40;
  RgbImage img(std::max(width, textWidth(title, 2) + 20), height);

  drawText(&img, 10, 8, title, kBlack, 2);
  drawCentred(&img, left + cols * cell / 2, 30, "predicted class", kAxis);
  drawTextUp(&img, 8, top + n * cell / 2 + textWidth("original class") / 2, "original class",
             kAxis);
  for (int c = 0; c < cols; ++c)
    drawCentred(&img, left + c * cell + cell / 2, top - 12, c < n ? names[c] : "rej", kBlack);
  for (int r = 0; r < n; ++r) {
    const std::size_t total = m.rowTotal(r);
    drawText(&img, left - 6 - textWidth(names[r]), top + r * cell + cell / 2 - 3, names[r],
             kBlack);
    for (int c = 0; c < cols; ++c) {
      const std::size_t k = c < n ? m.count(r, c) : m.rowRejected(r);
      const double f = total ? static_cast<double>(k) / total : 0.0;
      const int x0 = left + c * cell, y0 = top + r * cell;
      img.fillRect(x0, y0, x0 + cell - 1, y0 + cell - 1, heat(f));
      if (k > 0) {
        // ".95"; "1.00"; "<.01" for a few samples (never a misleading ".00").
        std::string v = fmt("%.2f", f);
        if (v == "0.00")
          v = "<.01";
        else if (v[0] == '0')
          v = v.substr(1);
        drawCentred(&img, x0 + cell / 2, y0 + cell / 2 - 3, v, f > 0.5 ? kWhite : kBlack);
      }
    }
  }
  for (int i = 0; i <= cols; ++i)
    img.drawLine(left + i * cell, top, left + i * cell, top + n * cell, kGrid);
  for (int i = 0; i <= n; ++i)
    img.drawLine(left, top + i * cell, left + cols * cell, top + i * cell, kGrid);
  img.drawRect(left, top, left + cols * cell, top + n * cell, kAxis);
  drawText(&img, left, top + n * cell + 12,
           "fraction of each row; " + std::to_string(m.total()) + " samples, accuracy " +
               fmt("%.2f", m.accuracyPercent()) + " %",
           kAxis);
  return img;
}

RgbImage plotAccuracyTime(const std::vector<ScatterPoint>& points, const std::string& title) {
  if (points.empty()) throw std::invalid_argument("accuracy-time plot: no points");
  double xmin = points.front().us_per_sample, xmax = xmin;
  double ymin = points.front().accuracy_percent;
  for (const ScatterPoint& p : points) {
    if (!(p.us_per_sample > 0) || !std::isfinite(p.us_per_sample))
      throw std::invalid_argument("accuracy-time plot: time of '" + p.label +
                                  "' must be positive");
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
  RgbImage img(width, height);
  drawText(&img, 10, 10, title, kBlack, 2);
  auto px = [&](double us) {
    return left + static_cast<int>(std::lround((std::log10(us) - d0) / (d1 - d0) *
                                               (right - left)));
  };
  auto py = [&](double acc) {
    return bottom - static_cast<int>(std::lround((acc - y0) / (y1 - y0) * (bottom - top)));
  };
  // Grid and ticks.
  for (int d = d0; d <= d1; ++d) {
    const int x = px(std::pow(10.0, d));
    img.drawLine(x, top, x, bottom, kGrid);
    for (int k = 2; k < 10 && d < d1; ++k) {
      const int xm = px(k * std::pow(10.0, d));
      img.drawLine(xm, bottom - 3, xm, bottom, kAxis);
    }
    drawCentred(&img, x, bottom + 6, fmt("%g", std::pow(10.0, d)), kBlack);
  }
  const double ystep = (y1 - y0) > 20 ? 10.0 : (y1 - y0) > 8 ? 2.0 : 1.0;
  for (double a = y0; a <= y1 + 1e-9; a += ystep) {
    const int y = py(a);
    img.drawLine(left, y, right, y, kGrid);
    const std::string s = fmt("%g", a);
    drawText(&img, left - 6 - textWidth(s), y - 3, s, kBlack);
  }
  img.drawRect(left, top, right, bottom, kAxis);
  drawCentred(&img, (left + right) / 2, bottom + 22, "prediction time per sample (us, log scale)",
              kAxis);
  drawTextUp(&img, 12, (top + bottom) / 2 + textWidth("accuracy (%)") / 2, "accuracy (%)",
             kAxis);

  // Markers: filled squares (this project), hollow squares (thesis); labels beside them.
  for (const ScatterPoint& p : points) {
    const int x = px(p.us_per_sample);
    const int y = py(std::max(p.accuracy_percent, y0));
    const Rgb c = seriesColour(p.series);
    if (p.hollow) {
      img.drawRect(x - 5, y - 5, x + 5, y + 5, c);
      img.drawRect(x - 4, y - 4, x + 4, y + 4, c);
    } else {
      img.fillRect(x - 5, y - 5, x + 5, y + 5, c);
    }
    drawText(&img, x + 9, y - 3, p.label, c);
  }
  // Legend for the marker styles.
  const int lx = right + 12;
  img.fillRect(lx, top + 4, lx + 8, top + 12, kAxis);
  drawText(&img, lx + 14, top + 5, "this project", kBlack);
  img.drawRect(lx, top + 20, lx + 8, top + 28, kAxis);
  drawText(&img, lx + 14, top + 21, "thesis", kBlack);
  return img;
}

}  // namespace sign_hand::eval
