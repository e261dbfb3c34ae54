// The evaluation figures (eval/plots.h), checked on the PNG files cairo writes, decoded with
// cairo's own reader.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "sign_hand/eval/plots.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;

namespace {

class Png {
 public:
  explicit Png(const Figure& figure) {
    const std::string path = ::testing::TempDir() + "/sign_hand_test_plot.png";
    figure.writePng(path);
    s_ = cairo_image_surface_create_from_png(path.c_str());
    std::remove(path.c_str());
    EXPECT_EQ(cairo_surface_status(s_), CAIRO_STATUS_SUCCESS);
  }
  ~Png() { cairo_surface_destroy(s_); }
  int width() const { return cairo_image_surface_get_width(s_); }
  int height() const { return cairo_image_surface_get_height(s_); }
  Rgb at(int x, int y) const {
    const unsigned char* row =
        cairo_image_surface_get_data(s_) + y * cairo_image_surface_get_stride(s_);
    std::uint32_t v;
    std::memcpy(&v, row + 4 * x, 4);
    return {static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 8),
            static_cast<std::uint8_t>(v)};
  }
  int count(Rgb c, int x0, int y0, int x1, int y1) const {  // in [x0,x1) x [y0,y1)
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) n += at(x, y) == c;
    return n;
  }
  int bright(int x0, int y0, int x1, int y1) const {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) n += at(x, y).r > 128 && at(x, y).g > 128;
    return n;
  }
  int dark(int x0, int y0, int x1, int y1) const {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) n += at(x, y).r < 128 && at(x, y).g < 128;
    return n;
  }

 private:
  cairo_surface_t* s_;
};

}  // namespace

TEST(EvalPlots, HeatMapShadesCellsByTheirRowFraction) {
  ConfusionMatrix m({"a", "b"});
  for (int i = 0; i < 4; ++i) m.add(0, 0, false);
  m.add(1, 0, false);
  m.add(1, 1, false);
  const HeatMapLayout l = confusionHeatMapLayout(m, "test");
  EXPECT_EQ(l.rows, 2);
  EXPECT_EQ(l.cols, 2);  // no rejections: no "rej" column
  const Png png(plotConfusionHeatMap(m, "test"));
  ASSERT_EQ(png.width(), l.width);
  ASSERT_EQ(png.height(), l.height);
  // A corner of each cell (away from its centred label and the grid lines).
  auto at = [&](int col, int row) {
    return png.at(l.left + col * l.cell + 3, l.top + row * l.cell + 3);
  };
  EXPECT_EQ(at(0, 0), (Rgb{8, 48, 107}));     // 1.0: the darkest blue
  EXPECT_EQ(at(1, 0), (Rgb{255, 255, 255}));  // 0: white
  EXPECT_EQ(at(0, 1), heatColour(0.5));       // 0.5: half way
  EXPECT_NEAR(at(0, 1).r, (255 + 8) / 2, 1);
  EXPECT_EQ(at(1, 1), at(0, 1));
  // Labelled cells carry text (white on the dark cell), the empty cell none.
  const int c = l.cell;
  EXPECT_GT(png.bright(l.left + 6, l.top + 6, l.left + c - 6, l.top + c - 6), 5);
  EXPECT_EQ(png.dark(l.left + c + 2, l.top + 2, l.left + 2 * c - 2, l.top + c - 2), 0);
  EXPECT_GT(png.dark(l.left + 2, l.top + c + 2, l.left + c - 2, l.top + 2 * c - 2), 5);
  EXPECT_GT(png.dark(0, 0, png.width(), 28), 20) << "the title";

  m.add(1, 1, true);
  const HeatMapLayout r = confusionHeatMapLayout(m, "test");
  EXPECT_EQ(r.cols, 3);
  EXPECT_GE(r.width, r.left + 3 * r.cell + 20);  // the rej column fits
  const Png with_rej(plotConfusionHeatMap(m, "test"));
  // Row b: 1 of 3 rejected.
  EXPECT_EQ(with_rej.at(r.left + 2 * r.cell + 3, r.top + r.cell + 3), heatColour(1.0 / 3.0));
}

TEST(EvalPlots, AccuracyTimePlotDrawsEveryMarker) {
  const Png png(plotAccuracyTime({{"svm", 0.7, 99.5}, {"knn", 2600, 99.0, true, 1}}, "t"));
  EXPECT_EQ(png.width(), 640);
  EXPECT_EQ(png.height(), 420);
  // The filled 11 x 11 marker of series 0 and the two-pixel hollow outline of series 1; the
  // labels beside them are antialiased, so they add few exact-colour pixels.
  const int filled = png.count(seriesColour(0), 0, 0, 640, 420);
  EXPECT_GE(filled, 121);
  EXPECT_LT(filled, 121 + 60);
  const int hollow = png.count(seriesColour(1), 0, 0, 640, 420);
  EXPECT_GE(hollow, 40 + 32);
  EXPECT_LT(hollow, 40 + 32 + 60);
  EXPECT_THROW(plotAccuracyTime({}, "t"), std::invalid_argument);
  EXPECT_THROW(plotAccuracyTime({{"x", 0.0, 50}}, "t"), std::invalid_argument);
}
