// A built-in 5 x 9 bitmap font for printable ASCII (32..126): rows 0..6 hold capitals and digits
// (cap height 7), rows 7..8 the descenders of g, j, p, q, y and a few punctuation marks.
// Glyphs are proportional (advance = inked width + 1) except digits, which share one width so
// tick labels line up.
#pragma once

#include <string_view>

namespace hmloco::plot {

inline constexpr int kGlyphColumns = 5;
inline constexpr int kGlyphRows = 9;
inline constexpr int kCapHeight = 7;    // rows above the baseline
inline constexpr int kLineHeight = 11;  // glyph rows plus two rows of leading

// True where glyph c has ink at (row, col); characters outside 32..126 draw as '?'.
bool GlyphPixel(char c, int row, int col);
// First inked column and inked width of c (space: 0 and 3).
int GlyphLeft(char c);
int GlyphWidth(char c);
// Horizontal advance of c at scale 1 (inked width plus one column of spacing).
int GlyphAdvance(char c);
// Width in pixels of text at the given integer scale (no trailing spacing).
int TextWidth(std::string_view text, int scale);

}  // namespace hmloco::plot
