// deltaplc::plot — dependency-free PNG writing and simple line plots for the host tools
// (`deltaplc plan --png`, deltaplc-experiments). RGB 8 bit, zlib stream of stored deflate blocks
// (uncompressed: no zlib dependency), a 5 × 7 bitmap font for the labels.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace deltaplc::plot {

using Rgb = std::array<std::uint8_t, 3>;

inline constexpr Rgb kBlack{0, 0, 0}, kGrey{200, 200, 200}, kRed{200, 0, 0};
/// Distinct series colours (blue, orange, green, red, purple).
inline constexpr std::array<Rgb, 5> kPalette{{{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}, {148, 103, 189}}};

struct Image {
  int w, h;
  std::vector<std::uint8_t> rgb;  ///< row-major, 3 bytes per pixel, white at construction
  Image(int width, int height);
  void set(int x, int y, Rgb c);
  void line(double x0, double y0, double x1, double y1, Rgb c, int width = 1);
  void fill(int x0, int y0, int x1, int y1, Rgb c);
  /// Text with its top-left corner at (x, y); each font pixel is scale × scale pixels.
  void text(int x, int y, const std::string& s, Rgb c, int scale = 2);
  [[nodiscard]] static int text_width(const std::string& s, int scale = 2) { return int(s.size()) * 6 * scale; }
};

/// False if the file cannot be written.
[[nodiscard]] bool write_png(const std::string& file, const Image& img);

struct Series {
  std::string name;  ///< legend entry ("" = none)
  std::vector<double> x, y;
  Rgb color = kPalette[0];
  int width = 2;
  bool dashed = false;
};

/// One panel: axes with ticks at "nice" steps, grid, labels and a legend (top right).
struct Axes {
  std::string title, xlabel, ylabel;  ///< ylabel is printed above the axis
  std::vector<Series> series;
  double xmin = 0.0, xmax = 0.0;  ///< equal: from the data
  double ymin = 0.0, ymax = 0.0;  ///< equal: from the data (with 5 % head room)
};

/// Draws a panel into the rectangle (x, y, w, h) of img.
void draw_axes(Image& img, int x, int y, int w, int h, const Axes& axes);

/// Panels stacked vertically, one figure; false if the file cannot be written.
[[nodiscard]] bool write_figure(const std::string& file, const std::vector<Axes>& panels, int width = 1000,
                                int panel_height = 380);

}  // namespace deltaplc::plot
