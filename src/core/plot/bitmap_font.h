// A tiny built-in 5x7 bitmap font for labels on plots drawn by the core (no text library). Upper-case letters,
// digits and a little punctuation (- . , : / [ ] ( ) _ ^ = + space); lower-case letters are drawn upper-case,
// other characters as a hollow box.
#pragma once

#include <string_view>

#include "core/plot/image.h"

namespace mm {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;

// Pixel advance of `text` at `scale` (each glyph 5 * scale wide plus a 1 * scale gap).
int textWidth(std::string_view text, int scale = 1);

// Draws `text` with its top-left corner at (x, y); pixels outside the image are skipped.
void drawText(Image& image, int x, int y, std::string_view text, Rgb colour, int scale = 1);

}  // namespace mm
