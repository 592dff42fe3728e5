#pragma once
namespace deltaplc::plot::detail {
/// Whether pixel (col 0..4, row 0..6) of the glyph of c is set.
[[nodiscard]] bool glyph_pixel(char c, int col, int row);
}  // namespace deltaplc::plot::detail
