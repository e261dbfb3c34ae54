// A minimal PNG writer for the evaluation figures, so plots need no new dependency (the
// package links neither libpng nor zlib).
//
// The image is 8-bit RGB. The IDAT stream is a zlib stream of *stored* (uncompressed) deflate
// blocks, which every PNG reader accepts: the files are larger than compressed ones, but the
// figures are small (a few hundred pixels square; ~0.5 MB at most) and flat colours would not
// be the bottleneck of anything here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sign_hand::core {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

class RgbImage {
 public:
  // Throws std::invalid_argument for a size outside 1..16384 per side.
  RgbImage(int width, int height, Rgb background = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  // Pixels outside the image are ignored (plots clip by drawing), reads return black.
  void set(int x, int y, Rgb c);
  Rgb get(int x, int y) const;
  void fillRect(int x0, int y0, int x1, int y1, Rgb c);  // inclusive corners, any order
  void drawLine(int x0, int y0, int x1, int y1, Rgb c);  // Bresenham
  void drawRect(int x0, int y0, int x1, int y1, Rgb c);  // outline
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }  // row-major RGB

 private:
  int width_, height_;
  std::vector<std::uint8_t> pixels_;
};

// CRC-32 (ISO 3309 / PNG / zlib polynomial 0xEDB88320), continuing from `crc` (0 to start).
std::uint32_t crc32(const std::uint8_t* data, std::size_t n, std::uint32_t crc = 0);
// Adler-32 (zlib's checksum), continuing from `adler` (1 to start).
std::uint32_t adler32(const std::uint8_t* data, std::size_t n, std::uint32_t adler = 1);

// A zlib stream (RFC 1950) of stored deflate blocks (RFC 1951 BTYPE 00) holding `data`.
std::vector<std::uint8_t> zlibStored(const std::uint8_t* data, std::size_t n);

// The whole PNG file: signature, IHDR (8-bit RGB, no interlace), one IDAT, IEND.
std::vector<std::uint8_t> encodePng(const RgbImage& image);
// Writes encodePng(image) to path atomically (temporary file + rename). Throws
// std::runtime_error naming the file on failure.
void writePng(const std::string& path, const RgbImage& image);

}  // namespace sign_hand::core
