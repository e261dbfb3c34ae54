#include "sign_hand/eval/png_image.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "sign_hand/util/atomic_write.h"

namespace sign_hand::eval {
namespace {

constexpr int kMaxSide = 16384;

const std::array<std::uint32_t, 256>& crcTable() {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  return table;
}

void putU32(std::vector<std::uint8_t>* out, std::uint32_t v) {
  out->push_back(static_cast<std::uint8_t>(v >> 24));
  out->push_back(static_cast<std::uint8_t>(v >> 16));
  out->push_back(static_cast<std::uint8_t>(v >> 8));
  out->push_back(static_cast<std::uint8_t>(v));
}

// length, type, data, CRC over type + data.
void putChunk(std::vector<std::uint8_t>* out, const char type[4],
              const std::vector<std::uint8_t>& data) {
  putU32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t type_at = out->size();
  out->insert(out->end(), type, type + 4);
  out->insert(out->end(), data.begin(), data.end());
  putU32(out, crc32(out->data() + type_at, 4 + data.size()));
}

}  // namespace

RgbImage::RgbImage(int width, int height, Rgb background) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    throw std::invalid_argument("image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " outside 1.." +
                                std::to_string(kMaxSide));
  pixels_.resize(static_cast<std::size_t>(width) * height * 3);
  for (std::size_t i = 0; i < pixels_.size(); i += 3) {
    pixels_[i] = background.r;
    pixels_[i + 1] = background.g;
    pixels_[i + 2] = background.b;
  }
}

void RgbImage::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  std::uint8_t* p = &pixels_[(static_cast<std::size_t>(y) * width_ + x) * 3];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}

Rgb RgbImage::get(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return {0, 0, 0};
  const std::uint8_t* p = &pixels_[(static_cast<std::size_t>(y) * width_ + x) * 3];
  return {p[0], p[1], p[2]};
}

void RgbImage::fillRect(int x0, int y0, int x1, int y1, Rgb c) {
  if (x0 > x1) std::swap(x0, x1);
  if (y0 > y1) std::swap(y0, y1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) set(x, y, c);
}

void RgbImage::drawRect(int x0, int y0, int x1, int y1, Rgb c) {
  drawLine(x0, y0, x1, y0, c);
  drawLine(x1, y0, x1, y1, c);
  drawLine(x1, y1, x0, y1, c);
  drawLine(x0, y1, x0, y0, c);
}

void RgbImage::drawLine(int x0, int y0, int x1, int y1, Rgb c) {
  const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
  const int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (;;) {
    set(x0, y0, c);
    if (x0 == x1 && y0 == y1) return;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

std::uint32_t crc32(const std::uint8_t* data, std::size_t n, std::uint32_t crc) {
  const auto& table = crcTable();
  std::uint32_t c = crc ^ 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) c = table[(c ^ data[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::uint32_t adler32(const std::uint8_t* data, std::size_t n, std::uint32_t adler) {
  constexpr std::uint32_t kMod = 65521;
  std::uint32_t a = adler & 0xFFFFu, b = adler >> 16;
  for (std::size_t i = 0; i < n; ++i) {
    a = (a + data[i]) % kMod;
    b = (b + a) % kMod;
  }
  return (b << 16) | a;
}

namespace {

// Bits are packed least significant first; Huffman codes go most significant bit first.
class BitWriter {
 public:
  explicit BitWriter(std::vector<std::uint8_t>* out) : out_(out) {}
  void bits(std::uint32_t value, int count) {
    acc_ |= static_cast<std::uint64_t>(value) << n_;
    n_ += count;
    while (n_ >= 8) {
      out_->push_back(static_cast<std::uint8_t>(acc_ & 0xFF));
      acc_ >>= 8;
      n_ -= 8;
    }
  }
  void code(std::uint32_t code, int length) {
    std::uint32_t reversed = 0;
    for (int i = 0; i < length; ++i) reversed |= ((code >> i) & 1u) << (length - 1 - i);
    bits(reversed, length);
  }
  void flush() {
    if (n_ > 0) out_->push_back(static_cast<std::uint8_t>(acc_ & 0xFF));
    acc_ = 0;
    n_ = 0;
  }

 private:
  std::vector<std::uint8_t>* out_;
  std::uint64_t acc_ = 0;
  int n_ = 0;
};

// The fixed literal/length code (RFC 1951 3.2.6).
void literalLength(BitWriter* w, int symbol) {
  if (symbol < 144)
    w->code(0x30 + symbol, 8);
  else if (symbol < 256)
    w->code(0x190 + symbol - 144, 9);
  else if (symbol < 280)
    w->code(symbol - 256, 7);
  else
    w->code(0xC0 + symbol - 280, 8);
}

constexpr int kLengthBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                 31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr int kLengthExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                  2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr int kDistBase[30] = {1,    2,    3,    4,    5,    7,     9,     13,    17,  25,
                               33,   49,   65,   97,   129,  193,   257,   385,   513, 769,
                               1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr int kDistExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

void match(BitWriter* w, int length, int distance) {
  int l = 28;
  while (kLengthBase[l] > length) --l;
  literalLength(w, 257 + l);
  w->bits(length - kLengthBase[l], kLengthExtra[l]);
  int d = 29;
  while (kDistBase[d] > distance) --d;
  w->code(d, 5);
  w->bits(distance - kDistBase[d], kDistExtra[d]);
}

}  // namespace

std::vector<std::uint8_t> zlibCompress(const std::uint8_t* data, std::size_t n,
                                       const std::vector<std::size_t>& distances) {
  constexpr std::size_t kMaxMatch = 258, kMinMatch = 3, kWindow = 32768;
  std::vector<std::uint8_t> out;
  // CMF 0x78: deflate, 32 KiB window; FLG 0x01 makes (CMF*256 + FLG) a multiple of 31.
  out.push_back(0x78);
  out.push_back(0x01);
  BitWriter w(&out);
  w.bits(1, 1);  // BFINAL
  w.bits(1, 2);  // BTYPE 01: fixed Huffman codes
  std::size_t i = 0;
  while (i < n) {
    std::size_t best = 0, best_distance = 0;
    for (std::size_t d : distances) {
      if (d == 0 || d > kWindow || d > i) continue;
      std::size_t len = 0;
      while (len < kMaxMatch && i + len < n && data[i + len] == data[i + len - d]) ++len;
      if (len > best) {
        best = len;
        best_distance = d;
      }
    }
    if (best >= kMinMatch) {
      match(&w, static_cast<int>(best), static_cast<int>(best_distance));
      i += best;
    } else {
      literalLength(&w, data[i]);
      ++i;
    }
  }
  literalLength(&w, 256);  // end of block
  w.flush();
  putU32(&out, adler32(data, n));
  return out;
}

std::vector<std::uint8_t> encodePng(const RgbImage& image) {
  const int w = image.width(), h = image.height();
  // Each scanline: filter type 0 (none), then the RGB bytes.
  std::vector<std::uint8_t> raw;
  raw.reserve(static_cast<std::size_t>(h) * (w * 3 + 1));
  for (int y = 0; y < h; ++y) {
    raw.push_back(0);
    const auto row = image.pixels().begin() + static_cast<std::ptrdiff_t>(y) * w * 3;
    raw.insert(raw.end(), row, row + w * 3);
  }
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<std::uint8_t> ihdr;
  putU32(&ihdr, static_cast<std::uint32_t>(w));
  putU32(&ihdr, static_cast<std::uint32_t>(h));
  ihdr.push_back(8);  // bit depth
  ihdr.push_back(2);  // colour type: truecolour
  ihdr.push_back(0);  // compression: deflate
  ihdr.push_back(0);  // filter method 0
  ihdr.push_back(0);  // no interlace
  putChunk(&png, "IHDR", ihdr);
  // Candidates: the previous pixel, and the same pixel one scanline up.
  putChunk(&png, "IDAT", zlibCompress(raw.data(), raw.size(), {3, static_cast<std::size_t>(w) * 3 + 1}));
  putChunk(&png, "IEND", {});
  return png;
}

void writePng(const std::string& path, const RgbImage& image) {
  const std::vector<std::uint8_t> bytes = encodePng(image);
  core::writeFileAtomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace sign_hand::eval
