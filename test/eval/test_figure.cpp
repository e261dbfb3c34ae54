// The cairo figure (eval/figure.h): shapes land on the pixels they name, text is drawn where
// it is placed, and the PNG file cairo writes decodes (with cairo's own reader) to the same
// size and pixels.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "sign_hand/eval/figure.h"

using namespace sign_hand::eval;

namespace {

// The PNG file decoded by cairo's reader; null (and a test failure) if it does not decode.
struct Png {
  explicit Png(const std::string& path) : s(cairo_image_surface_create_from_png(path.c_str())) {
    EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS) << path;
  }
  ~Png() { cairo_surface_destroy(s); }
  int width() const { return cairo_image_surface_get_width(s); }
  int height() const { return cairo_image_surface_get_height(s); }
  Rgb at(int x, int y) const {
    const unsigned char* row =
        cairo_image_surface_get_data(s) + y * cairo_image_surface_get_stride(s);
    std::uint32_t v;
    std::memcpy(&v, row + 4 * x, 4);
    return {static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 8),
            static_cast<std::uint8_t>(v)};
  }
  cairo_surface_t* s;
};

// The bounding box of the pixels that are not `background`; empty (x1 < x0) when none.
struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};
Box inkBox(const Figure& f, Rgb background = {255, 255, 255}) {
  Box b;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x)
      if (!(f.pixel(x, y) == background)) {
        b.x0 = std::min(b.x0, x);
        b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x);
        b.y1 = std::max(b.y1, y);
      }
  return b;
}

}  // namespace

TEST(Figure, RectanglesAndLinesCoverTheirPixels) {
  Figure f(20, 10, {10, 20, 30});
  EXPECT_EQ(f.pixel(0, 0), (Rgb{10, 20, 30}));
  f.fillRect(2, 3, 4, 5, {200, 0, 0});  // pixels x 2..5, y 3..7
  EXPECT_EQ(f.pixel(2, 3), (Rgb{200, 0, 0}));
  EXPECT_EQ(f.pixel(5, 7), (Rgb{200, 0, 0}));
  EXPECT_EQ(f.pixel(6, 7), (Rgb{10, 20, 30}));
  EXPECT_EQ(f.pixel(5, 8), (Rgb{10, 20, 30}));
  f.line(0, 9, 19, 9, {0, 255, 0});  // clipped at the edges, no crash
  for (int x = 0; x < 20; ++x) EXPECT_EQ(f.pixel(x, 9), (Rgb{0, 255, 0})) << x;
  EXPECT_EQ(f.pixel(3, 8), (Rgb{10, 20, 30}));
  f.strokeRect(10, 0, 5, 4, {0, 0, 255});  // the outline of pixels 10..14 x 0..3
  EXPECT_EQ(f.pixel(10, 0), (Rgb{0, 0, 255}));
  EXPECT_EQ(f.pixel(14, 3), (Rgb{0, 0, 255}));
  EXPECT_EQ(f.pixel(12, 2), (Rgb{10, 20, 30}));  // inside: untouched
  EXPECT_EQ(f.pixel(-1, 0), (Rgb{0, 0, 0}));
  EXPECT_THROW(Figure(0, 5), std::invalid_argument);
  EXPECT_THROW(Figure(5, 20000), std::invalid_argument);
}

TEST(Figure, TextIsDrawnInItsBoxAndAligned) {
  Figure f(200, 60);
  const double w = f.textWidth("Heat map");
  EXPECT_GT(w, 30.0);  // eight glyphs of an 11 px font
  EXPECT_LT(w, 80.0);
  EXPECT_GT(f.textWidth("Heat map", 22.0), 1.8 * w);
  f.text(20, 10, "Heat map", {0, 0, 0});
  const Box b = inkBox(f);
  ASSERT_GE(b.x1, b.x0) << "no text drawn (is a font installed? fontconfig: fc-list)";
  EXPECT_GE(b.x0, 19);
  EXPECT_LE(b.x1, 20 + w + 1);
  EXPECT_GE(b.y0, 10);
  EXPECT_LE(b.y1, 10 + 16);
  // Right-aligned at x = 180: the ink ends there.
  Figure g(200, 60);
  g.text(180, 10, "Heat map", {0, 0, 0}, 11.0, TextAlign::kRight);
  const Box r = inkBox(g);
  EXPECT_LE(r.x1, 181);
  EXPECT_GE(r.x0, 180 - w - 1);
  // Turned up: taller than wide, centred on the point.
  Figure u(60, 200);
  u.textUp(30, 100, "Heat map", {0, 0, 0});
  const Box v = inkBox(u);
  EXPECT_GT(v.y1 - v.y0, 2 * (v.x1 - v.x0));
  EXPECT_NEAR((v.y0 + v.y1) / 2.0, 100.0, 4.0);
}

TEST(Figure, WritesAPngThatDecodesToTheSamePixels) {
  const std::string path = ::testing::TempDir() + "/sign_hand_test_figure.png";
  Figure f(33, 17);
  f.fillRect(4, 5, 6, 7, {1, 2, 3});
  f.line(0, 16, 32, 16, {250, 128, 7});
  f.text(12, 0, "x", {0, 0, 0});
  f.writePng(path);
  {
    const Png png(path);
    ASSERT_EQ(png.width(), 33);
    ASSERT_EQ(png.height(), 17);
    for (int y = 0; y < 17; ++y)
      for (int x = 0; x < 33; ++x) ASSERT_EQ(png.at(x, y), f.pixel(x, y)) << x << "," << y;
    EXPECT_EQ(png.at(4, 5), (Rgb{1, 2, 3}));
    EXPECT_EQ(png.at(20, 16), (Rgb{250, 128, 7}));
  }
  std::remove(path.c_str());
  EXPECT_EQ(f.pngBytes().substr(1, 3), "PNG");
  try {
    f.writePng("/nonexistent-dir/x.png");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.png"), std::string::npos);
  }
}
