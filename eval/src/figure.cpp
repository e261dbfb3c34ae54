#include "sign_hand/eval/figure.h"

#include <cairo.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "sign_hand/util/atomic_write.h"

namespace sign_hand::eval {
namespace {

constexpr int kMaxSide = 16384;
// fontconfig resolves the generic family to the installed sans font (DejaVu Sans on Debian).
constexpr const char* kFontFamily = "sans-serif";

void setColour(cairo_t* cr, Rgb c) {
  cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
}

void setFont(cairo_t* cr, double size) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

// A drawing context on the surface, destroyed at the end of the statement's scope.
class Context {
 public:
  explicit Context(cairo_surface_t* s) : cr_(cairo_create(s)) {}
  ~Context() { cairo_destroy(cr_); }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  operator cairo_t*() const { return cr_; }

 private:
  cairo_t* cr_;
};

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

Figure::Figure(int width, int height, Rgb background) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    throw std::invalid_argument("figure size " + std::to_string(width) + "x" +
                                std::to_string(height) + " outside 1.." + std::to_string(kMaxSide));
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cannot create a figure: ") +
                             cairo_status_to_string(cairo_surface_status(surface_)));
  fillRect(0, 0, width, height, background);
}

Figure::~Figure() {
  if (surface_) cairo_surface_destroy(surface_);
}

Figure::Figure(Figure&& o) noexcept
    : width_(o.width_), height_(o.height_), surface_(std::exchange(o.surface_, nullptr)) {}

Figure& Figure::operator=(Figure&& o) noexcept {
  std::swap(width_, o.width_);
  std::swap(height_, o.height_);
  std::swap(surface_, o.surface_);
  return *this;
}

void Figure::fillRect(double x, double y, double w, double h, Rgb c) {
  Context cr(surface_);
  setColour(cr, c);
  cairo_rectangle(cr, x, y, w, h);
  cairo_fill(cr);
}

void Figure::strokeRect(double x, double y, double w, double h, Rgb c) {
  Context cr(surface_);
  setColour(cr, c);
  cairo_set_line_width(cr, 1.0);
  // Half a pixel in: the one-pixel stroke then covers whole pixels.
  cairo_rectangle(cr, x + 0.5, y + 0.5, w - 1.0, h - 1.0);
  cairo_stroke(cr);
}

void Figure::line(int x0, int y0, int x1, int y1, Rgb c) {
  Context cr(surface_);
  setColour(cr, c);
  cairo_set_line_width(cr, 1.0);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
  cairo_move_to(cr, x0 + 0.5, y0 + 0.5);
  cairo_line_to(cr, x1 + 0.5, y1 + 0.5);
  cairo_stroke(cr);
}

double Figure::textWidth(const std::string& s, double size) const {
  Context cr(surface_);
  setFont(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

void Figure::text(double x, double y, const std::string& s, Rgb c, double size, TextAlign align) {
  Context cr(surface_);
  setFont(cr, size);
  cairo_font_extents_t font;
  cairo_font_extents(cr, &font);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  if (align == TextAlign::kCentre) x -= e.x_advance / 2.0;
  if (align == TextAlign::kRight) x -= e.x_advance;
  setColour(cr, c);
  cairo_move_to(cr, x, y + font.ascent);
  cairo_show_text(cr, s.c_str());
}

void Figure::textUp(double x, double y, const std::string& s, Rgb c, double size) {
  Context cr(surface_);
  setFont(cr, size);
  cairo_font_extents_t font;
  cairo_font_extents(cr, &font);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -M_PI / 2.0);
  setColour(cr, c);
  cairo_move_to(cr, -e.x_advance / 2.0, (font.ascent - font.descent) / 2.0);
  cairo_show_text(cr, s.c_str());
}

Rgb Figure::pixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return {};
  cairo_surface_flush(surface_);
  const unsigned char* row =
      cairo_image_surface_get_data(surface_) + y * cairo_image_surface_get_stride(surface_);
  std::uint32_t v;
  std::memcpy(&v, row + 4 * x, 4);  // RGB24: one native-endian 0x00RRGGBB word per pixel
  return {static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 8),
          static_cast<std::uint8_t>(v)};
}

std::string Figure::pngBytes() const {
  std::string bytes;
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface_, appendBytes, &bytes);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cannot encode PNG: ") + cairo_status_to_string(status));
  return bytes;
}

void Figure::writePng(const std::string& path) const {
  core::writeFileAtomically(path, pngBytes());
}

}  // namespace sign_hand::eval
