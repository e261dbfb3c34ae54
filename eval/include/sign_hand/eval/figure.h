// A raster figure for the evaluation plots, drawn with cairo (lines, rectangles, antialiased
// text through fontconfig) and written as PNG by cairo's encoder. Coordinates are pixels,
// origin top-left, y down; a shape at integer coordinates covers whole pixels.
#pragma once

#include <cstdint>
#include <string>

// cairo's own typedef, so this header does not pull in cairo.h.
typedef struct _cairo_surface cairo_surface_t;

namespace sign_hand::eval {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

enum class TextAlign { kLeft, kCentre, kRight };

class Figure {
 public:
  // Throws std::invalid_argument for a size outside 1..16384 per side.
  Figure(int width, int height, Rgb background = {255, 255, 255});
  ~Figure();
  Figure(Figure&& other) noexcept;
  Figure& operator=(Figure&& other) noexcept;
  Figure(const Figure&) = delete;
  Figure& operator=(const Figure&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  void fillRect(double x, double y, double w, double h, Rgb c);
  // A one-pixel outline around the pixels [x, x + w) x [y, y + h).
  void strokeRect(double x, double y, double w, double h, Rgb c);
  // A one-pixel line through the centres of pixels (x0, y0) and (x1, y1).
  void line(int x0, int y0, int x1, int y1, Rgb c);
  // Text whose box has its top at y; x is its left edge, centre or right edge.
  void text(double x, double y, const std::string& s, Rgb c, double size = 11.0,
            TextAlign align = TextAlign::kLeft);
  // The same turned 90 degrees counter-clockwise (reading bottom to top), centred on
  // (x, y): the vertical axis titles.
  void textUp(double x, double y, const std::string& s, Rgb c, double size = 11.0);
  double textWidth(const std::string& s, double size = 11.0) const;

  Rgb pixel(int x, int y) const;  // black outside the figure

  std::string pngBytes() const;
  // Writes pngBytes() to path atomically (core::writeFileAtomically). Throws
  // core::AtomicWriteError (a std::runtime_error) naming the file on failure.
  void writePng(const std::string& path) const;

 private:
  int width_, height_;
  cairo_surface_t* surface_ = nullptr;
};

}  // namespace sign_hand::eval
