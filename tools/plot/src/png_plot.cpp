#include "deltaplc/plot/png_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "font5x7.hpp"

namespace deltaplc::plot {

Image::Image(int width, int height) : w(width), h(height), rgb(std::size_t(width) * std::size_t(height) * 3, 255) {}

void Image::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= w || y >= h) return;
  std::uint8_t* p = &rgb[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 3];
  p[0] = c[0], p[1] = c[1], p[2] = c[2];
}

void Image::line(double x0, double y0, double x1, double y1, Rgb c, int width) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
  const int n = int(std::min(1e5, std::max(std::fabs(x1 - x0), std::fabs(y1 - y0)))) + 1;
  for (int i = 0; i <= n; ++i) {
    const double t = double(i) / n;
    const int x = int(std::lround(x0 + (x1 - x0) * t)), y = int(std::lround(y0 + (y1 - y0) * t));
    for (int dx = -(width / 2); dx <= (width - 1) / 2; ++dx)
      for (int dy = -(width / 2); dy <= (width - 1) / 2; ++dy) set(x + dx, y + dy, c);
  }
}

void Image::fill(int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) set(x, y, c);
}

void Image::text(int x, int y, const std::string& s, Rgb c, int scale) {
  for (std::size_t k = 0; k < s.size(); ++k)
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col)
        if (detail::glyph_pixel(s[k], col, row))
          fill(x + int(k) * 6 * scale + col * scale, y + row * scale, x + int(k) * 6 * scale + (col + 1) * scale,
               y + (row + 1) * scale, c);
}

namespace {

std::uint32_t crc32(const std::uint8_t* data, std::size_t n) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void put32(std::vector<std::uint8_t>& v, std::uint32_t x) {
  for (int s = 24; s >= 0; s -= 8) v.push_back(std::uint8_t(x >> s));
}

void chunk(std::vector<std::uint8_t>& png, const char* type, const std::vector<std::uint8_t>& data) {
  put32(png, std::uint32_t(data.size()));
  std::vector<std::uint8_t> body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  png.insert(png.end(), body.begin(), body.end());
  put32(png, crc32(body.data(), body.size()));
}

// A tick step of 1, 2 or 5 × 10^k giving about `target` intervals.
double nice_step(double range, int target) {
  if (!(range > 0.0)) return 1.0;
  const double raw = range / target, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / mag;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * mag;
}

std::string tick_label(double v, double step) {
  char b[32];
  const int decimals = step >= 1.0 ? 0 : int(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(b, sizeof b, "%.*f", decimals, std::fabs(v) < step * 1e-6 ? 0.0 : v);
  return b;
}

}  // namespace

bool write_png(const std::string& file, const Image& img) {
  std::vector<std::uint8_t> raw;  // scanlines with filter byte 0
  raw.reserve(std::size_t(img.h) * (std::size_t(img.w) * 3 + 1));
  for (int y = 0; y < img.h; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), img.rgb.begin() + std::ptrdiff_t(y) * img.w * 3, img.rgb.begin() + std::ptrdiff_t(y + 1) * img.w * 3);
  }
  std::vector<std::uint8_t> z = {0x78, 0x01};
  std::uint32_t a = 1, b = 0;  // Adler-32
  for (std::uint8_t c : raw) a = (a + c) % 65521u, b = (b + a) % 65521u;
  for (std::size_t off = 0; off < raw.size() || off == 0; off += 65535) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - off);
    z.push_back(off + n >= raw.size() ? 1 : 0);
    z.push_back(std::uint8_t(n & 0xFF));
    z.push_back(std::uint8_t(n >> 8));
    z.push_back(std::uint8_t(~n & 0xFF));
    z.push_back(std::uint8_t((~n >> 8) & 0xFF));
    z.insert(z.end(), raw.begin() + std::ptrdiff_t(off), raw.begin() + std::ptrdiff_t(off + n));
    if (raw.empty()) break;
  }
  put32(z, (b << 16) | a);
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<std::uint8_t> ihdr;
  put32(ihdr, std::uint32_t(img.w));
  put32(ihdr, std::uint32_t(img.h));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", z);
  chunk(png, "IEND", {});
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(png.data(), 1, png.size(), f) == png.size();
  return std::fclose(f) == 0 && ok;
}

void draw_axes(Image& img, int x, int y, int w, int h, const Axes& ax) {
  // the legend sits above the frame (right), so it never hides data
  int entries = 0, lw = 0;
  for (const Series& s : ax.series)
    if (!s.name.empty()) lw = std::max(lw, Image::text_width(s.name)), ++entries;
  const int left = x + 80, right = x + w - 20, top = y + 30 + std::max(22, entries * 22) + 4, bottom = y + h - 50;
  double x0 = ax.xmin, x1 = ax.xmax, y0 = ax.ymin, y1 = ax.ymax;
  if (x0 == x1 || y0 == y1) {
    double dx0 = 1e300, dx1 = -1e300, dy0 = 1e300, dy1 = -1e300;
    for (const Series& s : ax.series)
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        dx0 = std::min(dx0, s.x[i]), dx1 = std::max(dx1, s.x[i]);
        dy0 = std::min(dy0, s.y[i]), dy1 = std::max(dy1, s.y[i]);
      }
    if (dx0 > dx1) dx0 = 0.0, dx1 = 1.0, dy0 = 0.0, dy1 = 1.0;
    if (x0 == x1) x0 = dx0, x1 = dx1 > dx0 ? dx1 : dx0 + 1.0;
    if (y0 == y1) {
      y0 = std::min(0.0, dy0);
      y1 = dy1 > y0 ? dy1 + 0.05 * (dy1 - y0) : y0 + 1.0;
      if (dy0 < 0.0) y0 = dy0 - 0.05 * (y1 - dy0);
    }
  }
  auto px = [&](double v) { return left + (right - left) * (v - x0) / (x1 - x0); };
  auto py = [&](double v) { return bottom - (bottom - top) * (v - y0) / (y1 - y0); };
  // grid and ticks
  // x ticks: as many as fit without the labels touching
  double xs = nice_step(x1 - x0, 10);
  for (int target = 10; target >= 2; --target) {
    xs = nice_step(x1 - x0, target);
    const int label_w = std::max(Image::text_width(tick_label(x0, xs)), Image::text_width(tick_label(x1, xs)));
    if ((right - left) * xs / (x1 - x0) >= label_w + 16) break;
  }
  const double ys = nice_step(y1 - y0, 6);
  for (double v = std::ceil(x0 / xs - 1e-9) * xs; v <= x1 + 1e-9 * xs; v += xs) {
    img.line(px(v), top, px(v), bottom, kGrey);
    const std::string l = tick_label(v, xs);
    img.text(int(px(v)) - Image::text_width(l) / 2, bottom + 8, l, kBlack);
  }
  for (double v = std::ceil(y0 / ys - 1e-9) * ys; v <= y1 + 1e-9 * ys; v += ys) {
    img.line(left, py(v), right, py(v), kGrey);
    const std::string l = tick_label(v, ys);
    img.text(left - 8 - Image::text_width(l), int(py(v)) - 7, l, kBlack);
  }
  if (y0 < 0.0 && y1 > 0.0) img.line(left, py(0.0), right, py(0.0), kBlack);
  img.line(left, top, left, bottom, kBlack);
  img.line(left, bottom, right, bottom, kBlack);
  img.line(left, top, right, top, kBlack);
  img.line(right, top, right, bottom, kBlack);
  // labels
  img.text(left, y + 6, ax.title, kBlack);
  img.text(left, top - 20, ax.ylabel, kBlack);
  img.text(right - Image::text_width(ax.xlabel), bottom + 28, ax.xlabel, kBlack);
  // data (clipped to the frame)
  for (const Series& s : ax.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 1; i < n; ++i) {
      if (s.dashed && (i / 8) % 2 == 1) continue;
      auto cy = [&](double v) { return std::clamp(py(v), double(top), double(bottom)); };
      img.line(px(s.x[i - 1]), cy(s.y[i - 1]), px(s.x[i]), cy(s.y[i]), s.color, s.width);
    }
  }
  // legend
  const int lx = right - lw - 52;
  int ly = y + 30;
  for (const Series& s : ax.series) {
    if (s.name.empty()) continue;
    img.line(lx, ly + 7, lx + 36, ly + 7, s.color, 3);
    img.text(lx + 44, ly, s.name, kBlack);
    ly += 22;
  }
}

bool write_figure(const std::string& file, const std::vector<Axes>& panels, int width, int panel_height) {
  Image img(width, panel_height * int(std::max<std::size_t>(1, panels.size())));
  for (std::size_t i = 0; i < panels.size(); ++i) draw_axes(img, 0, int(i) * panel_height, width, panel_height, panels[i]);
  return write_png(file, img);
}

}  // namespace deltaplc::plot
