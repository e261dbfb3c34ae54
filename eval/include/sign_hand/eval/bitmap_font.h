// A built-in 5x7 bitmap font (printable ASCII) for the labels of the evaluation figures, so
// that plots need no font library. Each glyph occupies a 6x8 cell (one column and one row of
// spacing) at scale 1; `scale` magnifies it by pixel replication.
#pragma once

#include <string>

#include "sign_hand/eval/png_image.h"

namespace sign_hand::eval {

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 7;
constexpr int kGlyphAdvance = 6;

// Characters outside 32..126 are drawn as '?'. (x, y) is the top-left corner of the text.
void drawText(RgbImage* image, int x, int y, const std::string& text, Rgb colour, int scale = 1);
// Rotated 90 degrees counter-clockwise (reading bottom to top), for a vertical axis title;
// (x, y) is the bottom-left corner of the rotated text.
void drawTextUp(RgbImage* image, int x, int y, const std::string& text, Rgb colour,
                int scale = 1);
int textWidth(const std::string& text, int scale = 1);   // pixels along the text
int textHeight(int scale = 1);                           // kGlyphHeight * scale
// True where glyph `c` has a pixel at column col (0..4), row row (0..6, top down).
bool glyphPixel(char c, int col, int row);

}  // namespace sign_hand::eval
