#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "sign_hand/eval/bitmap_font.h"
#include "sign_hand/eval/png_image.h"

using namespace sign_hand::eval;

namespace {

std::vector<std::uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }

std::uint32_t be32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) |
         (std::uint32_t{b[at + 2]} << 8) | b[at + 3];
}

// A small inflater for what a PNG reader meets in our files: a zlib stream of stored or
// fixed-Huffman deflate blocks (RFC 1950/1951), written independently of the encoder so
// that the test checks the format, not the encoder against itself. Fails the test (and
// returns what it has) on anything else.
class Inflater {
 public:
  explicit Inflater(const std::vector<std::uint8_t>& z) : z_(z) {}
  std::vector<std::uint8_t> run() {
    std::vector<std::uint8_t> out;
    EXPECT_GE(z_.size(), 6u);
    EXPECT_EQ(z_[0], 0x78);
    EXPECT_EQ((z_[0] * 256 + z_[1]) % 31, 0);  // FCHECK
    pos_ = 16;
    bool final = false;
    while (!final && ok_) {
      final = bit();
      const int type = bit() | (bit() << 1);
      if (type == 0) {
        pos_ = (pos_ + 7) / 8 * 8;
        const unsigned len = bits(16), nlen = bits(16);
        EXPECT_EQ(len ^ 0xFFFFu, nlen);
        for (unsigned k = 0; k < len && ok_; ++k) out.push_back(static_cast<std::uint8_t>(bits(8)));
      } else if (type == 1) {
        for (;;) {
          const int sym = literalLength();
          if (!ok_ || sym == 256) break;
          if (sym < 256) {
            out.push_back(static_cast<std::uint8_t>(sym));
            continue;
          }
          static const int lbase[] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                      31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
          static const int lextra[] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                       2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
          const int li = sym - 257;
          const int length = lbase[li] + static_cast<int>(bits(lextra[li]));
          int dcode = 0;
          for (int k = 0; k < 5; ++k) dcode = (dcode << 1) | bit();
          const int dextra = dcode < 4 ? 0 : dcode / 2 - 1;
          int dbase = 1;
          for (int c = 0; c < dcode; ++c) dbase += 1 << (c < 4 ? 0 : c / 2 - 1);
          const std::size_t distance = dbase + bits(dextra);
          EXPECT_LE(distance, out.size());
          if (distance > out.size()) return out;
          for (int k = 0; k < length; ++k) out.push_back(out[out.size() - distance]);
        }
      } else {
        ADD_FAILURE() << "unexpected block type " << type;
        return out;
      }
    }
    const std::size_t at = (pos_ + 7) / 8;
    EXPECT_EQ(at + 4, z_.size());
    if (at + 4 <= z_.size()) {
      EXPECT_EQ(be32(z_, at), adler32(out.data(), out.size()));
    }
    return out;
  }

 private:
  int bit() {
    if (pos_ / 8 >= z_.size()) {
      if (ok_) ADD_FAILURE() << "truncated stream";
      ok_ = false;
      return 0;
    }
    const int b = (z_[pos_ / 8] >> (pos_ % 8)) & 1;
    ++pos_;
    return b;
  }
  unsigned bits(int n) {
    unsigned v = 0;
    for (int k = 0; k < n; ++k) v |= static_cast<unsigned>(bit()) << k;
    return v;
  }
  int literalLength() {
    int code = 0;
    for (int k = 0; k < 7; ++k) code = (code << 1) | bit();
    if (code <= 0x17) return 256 + code;
    code = (code << 1) | bit();
    if (code >= 0x30 && code <= 0xBF) return code - 0x30;
    if (code >= 0xC0 && code <= 0xC7) return 280 + code - 0xC0;
    code = (code << 1) | bit();
    if (code >= 0x190 && code <= 0x1FF) return 144 + code - 0x190;
    ADD_FAILURE() << "bad literal/length code";
    ok_ = false;
    return 256;
  }
  const std::vector<std::uint8_t>& z_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

std::vector<std::uint8_t> inflate(const std::vector<std::uint8_t>& z) { return Inflater(z).run(); }

}  // namespace

TEST(PngChecksums, Crc32KnownValues) {
  const auto check = bytes("123456789");
  EXPECT_EQ(crc32(check.data(), check.size()), 0xCBF43926u);  // the CRC-32 check value
  const auto iend = bytes("IEND");
  EXPECT_EQ(crc32(iend.data(), iend.size()), 0xAE426082u);  // every PNG's last four bytes
  EXPECT_EQ(crc32(nullptr, 0), 0u);
  // Continuing a CRC over a split buffer gives the CRC of the whole.
  EXPECT_EQ(crc32(check.data() + 4, 5, crc32(check.data(), 4)), 0xCBF43926u);
}

TEST(PngChecksums, Adler32KnownValues) {
  const auto wiki = bytes("Wikipedia");
  EXPECT_EQ(adler32(wiki.data(), wiki.size()), 0x11E60398u);
  EXPECT_EQ(adler32(nullptr, 0), 1u);
  // Many 0xFF bytes: the sums wrap modulo 65521 (a naive 16-bit sum would differ).
  const std::vector<std::uint8_t> ff(100000, 0xFF);
  std::uint32_t a = 1, b = 0;
  for (std::uint8_t v : ff) {
    a = (a + v) % 65521;
    b = (b + a) % 65521;
  }
  EXPECT_EQ(adler32(ff.data(), ff.size()), (b << 16) | a);
}

TEST(PngZlib, FixedHuffmanStreamInflatesToTheInput) {
  // Lengths around the match limits (3, 258) and distances across the code table.
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{1000},
                        std::size_t{70000}}) {
    std::vector<std::uint8_t> data(n);
    for (std::size_t i = 0; i < n; ++i)
      data[i] = static_cast<std::uint8_t>((i / 37) % 3 == 0 ? 200 : i * 7 + i / 300);
    for (const std::vector<std::size_t>& d :
         {std::vector<std::size_t>{}, std::vector<std::size_t>{1}, std::vector<std::size_t>{3, 1201},
          std::vector<std::size_t>{37, 111, 30000, 40000}}) {
      const std::vector<std::uint8_t> z = zlibCompress(data.data(), data.size(), d);
      EXPECT_EQ(inflate(z), data) << n << " bytes, " << d.size() << " distances";
    }
  }
  // A flat run compresses to a few bytes per 258.
  const std::vector<std::uint8_t> flat(100000, 42);
  EXPECT_LT(zlibCompress(flat.data(), flat.size(), {1}).size(), 1000u);
}

TEST(PngEncoder, FileParsesSignatureIhdrIdatIend) {
  RgbImage img(3, 2, {10, 20, 30});
  img.set(0, 0, {255, 0, 0});
  img.set(2, 1, {0, 0, 255});
  const std::vector<std::uint8_t> png = encodePng(img);
  const std::vector<std::uint8_t> signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  ASSERT_GT(png.size(), 8u);
  EXPECT_TRUE(std::equal(signature.begin(), signature.end(), png.begin()));

  // Walk the chunks, checking every CRC.
  std::size_t at = 8;
  std::vector<std::string> types;
  std::vector<std::uint8_t> idat;
  while (at < png.size()) {
    const std::uint32_t len = be32(png, at);
    const std::string type(png.begin() + at + 4, png.begin() + at + 8);
    types.push_back(type);
    EXPECT_EQ(be32(png, at + 8 + len), crc32(png.data() + at + 4, 4 + len)) << type;
    if (type == "IHDR") {
      ASSERT_EQ(len, 13u);
      EXPECT_EQ(be32(png, at + 8), 3u);   // width
      EXPECT_EQ(be32(png, at + 12), 2u);  // height
      EXPECT_EQ(png[at + 16], 8);         // bit depth
      EXPECT_EQ(png[at + 17], 2);         // truecolour
      EXPECT_EQ(png[at + 18], 0);         // deflate
      EXPECT_EQ(png[at + 19], 0);         // filter method
      EXPECT_EQ(png[at + 20], 0);         // no interlace
    }
    if (type == "IDAT") idat.insert(idat.end(), png.begin() + at + 8, png.begin() + at + 8 + len);
    at += 12 + len;
  }
  EXPECT_EQ(at, png.size());
  EXPECT_EQ(types, (std::vector<std::string>{"IHDR", "IDAT", "IEND"}));

  // Scanlines: filter byte 0, then RGB.
  const std::vector<std::uint8_t> raw = inflate(idat);
  const std::vector<std::uint8_t> expect = {0, 255, 0, 0,  10, 20, 30, 10, 20, 30,
                                            0, 10,  20, 30, 10, 20, 30, 0,  0,  255};
  EXPECT_EQ(raw, expect);
}

TEST(PngEncoder, WritesTheFileAndRefusesBadSizesAndPaths) {
  const std::string path = ::testing::TempDir() + "/sign_hand_test.png";
  RgbImage img(16, 9);
  img.fillRect(2, 2, 5, 5, {1, 2, 3});
  writePng(path, img);
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> read((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
  EXPECT_EQ(read, encodePng(img));
  std::remove(path.c_str());
  EXPECT_THROW(RgbImage(0, 5), std::invalid_argument);
  EXPECT_THROW(RgbImage(5, 20000), std::invalid_argument);
  try {
    writePng("/nonexistent-dir/x.png", img);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.png"), std::string::npos);
  }
}

TEST(RgbImage, DrawsClippedLinesAndRects) {
  RgbImage img(10, 10);
  img.drawLine(-5, 5, 20, 5, {0, 0, 0});  // clipped, no crash
  for (int x = 0; x < 10; ++x) EXPECT_EQ(img.get(x, 5).r, 0) << x;
  EXPECT_EQ(img.get(3, 4).r, 255);
  img.drawLine(0, 0, 9, 9, {7, 7, 7});
  for (int i = 0; i < 10; ++i) EXPECT_EQ(img.get(i, i).g, 7);
}

TEST(BitmapFont, GlyphsAndTextExtent) {
  // 'I' is a full vertical bar in the middle column, serifs top and bottom.
  for (int row = 0; row < kGlyphHeight; ++row) EXPECT_TRUE(glyphPixel('I', 2, row));
  EXPECT_TRUE(glyphPixel('I', 1, 0));
  EXPECT_FALSE(glyphPixel('I', 0, 3));
  for (int c = 0; c < kGlyphWidth; ++c)
    for (int r = 0; r < kGlyphHeight; ++r) EXPECT_FALSE(glyphPixel(' ', c, r));
  EXPECT_EQ(textWidth("ab"), 11);
  EXPECT_EQ(textWidth("ab", 2), 22);

  RgbImage img(40, 20);
  drawText(&img, 2, 3, "Hi", {0, 0, 0});
  int minx = 99, maxx = -1, miny = 99, maxy = -1;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 40; ++x)
      if (img.get(x, y).r == 0) {
        minx = std::min(minx, x);
        maxx = std::max(maxx, x);
        miny = std::min(miny, y);
        maxy = std::max(maxy, y);
      }
  EXPECT_EQ(minx, 2);
  EXPECT_LE(maxx, 2 + textWidth("Hi") - 1);
  EXPECT_EQ(miny, 3);
  EXPECT_EQ(maxy, 3 + kGlyphHeight - 1);
}
