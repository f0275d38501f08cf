#pragma once
// A small bitmap font for plot labels, defined here: printable ASCII in 5x7 cells (cap height 7, two rows of
// descender below), drawn at an integer scale so edges stay crisp.
#include <string_view>

namespace lucerna::bench {

struct Glyph {
    // Rows top to bottom ('#' = ink), 9 rows: 0..6 above the baseline, 7..8 descenders; missing rows are empty.
    const char* rows[9];
};

constexpr int kGlyphWidth = 5;
constexpr int kGlyphRows = 9;
constexpr int kGlyphAscent = 7;   // rows above the baseline
constexpr int kGlyphAdvance = 6;  // glyph width plus one column of spacing

// The glyph for an ASCII character; a hollow box for anything without one.
const Glyph& glyph(char c);
bool glyph_ink(const Glyph& g, int column, int row);

// Width in pixels of `text` at `scale` (no trailing spacing).
int text_width(std::string_view text, int scale);

}  // namespace lucerna::bench
