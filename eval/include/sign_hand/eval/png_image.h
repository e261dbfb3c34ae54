// A minimal PNG writer for the evaluation figures, so plots need no new dependency (the
// package links neither libpng nor zlib).
//
// The image is 8-bit RGB, scanlines unfiltered. The IDAT stream is a zlib stream with one
// deflate block of fixed Huffman codes (RFC 1951 BTYPE 01) whose LZ77 matches are looked for
// only one pixel back and one scanline up: the figures are flat colours and straight lines,
// which those two candidates capture (a 600 x 400 plot is some 10-20 KB instead of 700 KB
// stored), at a fraction of a real deflater's code.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sign_hand::eval {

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

// A zlib stream (RFC 1950) holding `data` in one fixed-Huffman deflate block; LZ77 matches
// (3..258 bytes) are tried at each of `distances` (each 1..32768; others are ignored).
std::vector<std::uint8_t> zlibCompress(const std::uint8_t* data, std::size_t n,
                                       const std::vector<std::size_t>& distances);

// The whole PNG file: signature, IHDR (8-bit RGB, no interlace), one IDAT, IEND.
std::vector<std::uint8_t> encodePng(const RgbImage& image);
// Writes encodePng(image) to path atomically (temporary file + rename). Throws
// std::runtime_error naming the file on failure.
void writePng(const std::string& path, const RgbImage& image);

}  // namespace sign_hand::eval
