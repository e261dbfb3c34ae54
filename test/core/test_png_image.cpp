#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "sign_hand/eval/bitmap_font.h"
#include "sign_hand/eval/png_image.h"

using namespace sign_hand::core;

namespace {

std::vector<std::uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }

std::uint32_t be32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) |
         (std::uint32_t{b[at + 2]} << 8) | b[at + 3];
}

// Inflates a zlib stream of stored blocks (what zlibStored writes); fails the test on
// anything else. Returns the payload.
std::vector<std::uint8_t> inflateStored(const std::vector<std::uint8_t>& z) {
  std::vector<std::uint8_t> out;
  EXPECT_GE(z.size(), 2u + 5u + 4u);
  EXPECT_EQ(z[0], 0x78);
  EXPECT_EQ((z[0] * 256 + z[1]) % 31, 0);  // FCHECK
  std::size_t at = 2;
  for (;;) {
    const std::uint8_t header = z.at(at);
    EXPECT_EQ(header & 0x06, 0) << "not a stored block";
    const unsigned len = z.at(at + 1) | (z.at(at + 2) << 8);
    const unsigned nlen = z.at(at + 3) | (z.at(at + 4) << 8);
    EXPECT_EQ(len ^ 0xFFFFu, nlen);
    out.insert(out.end(), z.begin() + at + 5, z.begin() + at + 5 + len);
    at += 5 + len;
    if (header & 1) break;
  }
  EXPECT_EQ(be32(z, at), adler32(out.data(), out.size()));
  EXPECT_EQ(at + 4, z.size());
  return out;
}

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

TEST(PngZlib, StoredBlocksRoundTripAcrossTheBlockLimit) {
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{65535}, std::size_t{65536},
                        std::size_t{200000}}) {
    std::vector<std::uint8_t> data(n);
    for (std::size_t i = 0; i < n; ++i) data[i] = static_cast<std::uint8_t>(i * 7 + i / 300);
    const std::vector<std::uint8_t> z = zlibStored(data.data(), data.size());
    EXPECT_EQ(inflateStored(z), data) << n;
  }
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
  const std::vector<std::uint8_t> raw = inflateStored(idat);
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
