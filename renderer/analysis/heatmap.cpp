// Heatmap layout: [error image] gap [colour bar] gap [labels]. The colour map is a
// piecewise-linear curve through a few hand-picked stops that follow inferno's path (near
// black, purple, red, orange, pale yellow); it is monotonic in luminance, so brighter always
// means more error, also in greyscale print. Labels use a built-in 5x7 bitmap font so the
// library needs no font files.
#include "renderer/analysis/heatmap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string_view>

namespace mapray {
namespace {

constexpr std::array<std::array<float, 3>, 9> kStops = {{
    {0, 0, 4},
    {32, 12, 74},
    {86, 15, 110},
    {138, 34, 106},
    {188, 55, 84},
    {228, 90, 50},
    {248, 142, 12},
    {248, 202, 52},
    {252, 254, 164},
}};

// 5x7 glyphs, one string of 7 rows per character; '#' is ink.
struct Glyph {
  char c;
  std::string_view rows[7];
};

constexpr Glyph kFont[] = {
    {'0', {".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###."}},
    {'1', {"..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."}},
    {'2', {".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"}},
    {'3', {"#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###."}},
    {'4', {"...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."}},
    {'5', {"#####", "#....", "####.", "....#", "....#", "#...#", ".###."}},
    {'6', {"..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###."}},
    {'7', {"#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#..."}},
    {'8', {".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###."}},
    {'9', {".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##.."}},
    {'.', {".....", ".....", ".....", ".....", ".....", ".##..", ".##.."}},
    {'e', {".....", ".....", ".###.", "#...#", "#####", "#....", ".###."}},
    {'-', {".....", ".....", ".....", "#####", ".....", ".....", "....."}},
    {'+', {".....", "..#..", "..#..", "#####", "..#..", "..#..", "....."}},
};
constexpr int kGlyphW = 5, kGlyphH = 7;

const Glyph* find_glyph(char c) {
  for (const Glyph& g : kFont) {
    if (g.c == c) return &g;
  }
  return nullptr;  // unknown characters are left blank
}

class Canvas {
 public:
  Canvas(int width, int height, std::array<unsigned char, 3> background)
      : width_(width), height_(height), rgb_(size_t(width) * height * 3) {
    for (size_t i = 0; i < rgb_.size(); i += 3)
      std::copy(background.begin(), background.end(), &rgb_[i]);
  }

  void set(int x, int y, std::array<unsigned char, 3> color) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
    std::copy(color.begin(), color.end(), &rgb_[(size_t(y) * width_ + x) * 3]);
  }

  void fill(int x0, int y0, int w, int h, std::array<unsigned char, 3> color) {
    for (int y = y0; y < y0 + h; ++y) {
      for (int x = x0; x < x0 + w; ++x) set(x, y, color);
    }
  }

  // Text with its top-left corner at (x, y), each font pixel drawn as a pixel_size square.
  void text(int x, int y, const std::string& s, int pixel_size, std::array<unsigned char, 3> ink) {
    for (char c : s) {
      if (const Glyph* g = find_glyph(c)) {
        for (int row = 0; row < kGlyphH; ++row) {
          for (int col = 0; col < kGlyphW; ++col) {
            if (g->rows[row][col] == '#') {
              fill(x + col * pixel_size, y + row * pixel_size, pixel_size, pixel_size, ink);
            }
          }
        }
      }
      x += (kGlyphW + 1) * pixel_size;
    }
  }

  std::vector<unsigned char>& rgb() { return rgb_; }

 private:
  int width_, height_;
  std::vector<unsigned char> rgb_;
};

int text_width(const std::string& s, int pixel_size) {
  return s.empty() ? 0 : int(s.size()) * (kGlyphW + 1) * pixel_size - pixel_size;
}

std::string format_scale(float scale) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", double(scale));
  return buffer;
}

// A marked pixel's colour: dark blue at 0 to cyan at 1, apart from the heat colours.
std::array<unsigned char, 3> marked_color(float t) {
  t = std::isfinite(t) ? std::clamp(t, 0.0f, 1.0f) : 1.0f;
  return {0, static_cast<unsigned char>(40.0f + 215.0f * t),
          static_cast<unsigned char>(110.0f + 145.0f * t)};
}

}  // namespace

std::array<unsigned char, 3> heat_color(float t) {
  // NaN (a broken pixel) shows as the maximum, where it will be noticed.
  if (!(t >= 0.0f)) t = std::isnan(t) ? 1.0f : 0.0f;
  t = std::min(t, 1.0f);
  const float position = t * float(kStops.size() - 1);
  const int i = std::min(int(position), int(kStops.size()) - 2);
  const float f = position - float(i);
  std::array<unsigned char, 3> color;
  for (int c = 0; c < 3; ++c) {
    const float v = kStops[i][c] + f * (kStops[i + 1][c] - kStops[i][c]);
    color[c] = static_cast<unsigned char>(std::lround(std::clamp(v, 0.0f, 255.0f)));
  }
  return color;
}

Heatmap make_heatmap(const Image& error, const Image* mask) {
  if (mask && (mask->width() != error.width() || mask->height() != error.height()))
    throw std::invalid_argument("make_heatmap: the mask's size differs from the error's");
  const int w = error.width(), h = error.height();
  float max_error = 0.0f;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float e = error.at(x, y, 0);
      if (std::isfinite(e)) max_error = std::max(max_error, e);
    }
  }
  Heatmap heatmap;
  heatmap.scale = max_error > 0.0f ? max_error : 1e-6f;

  // Sizes follow the image height so the bar and labels stay legible at any resolution.
  const int pixel_size = std::clamp(h / 200, 1, 4);
  const int gap = std::max(4, h / 60);
  const int bar_width = std::max(8, h / 24);
  const std::string top_label = format_scale(heatmap.scale);
  const std::string bottom_label = "0";
  const int label_width =
      std::max(text_width(top_label, pixel_size), text_width(bottom_label, pixel_size));
  const int bar_height = std::max(h, 2 * kGlyphH * pixel_size + 2);
  heatmap.width = w + gap + bar_width + gap + label_width + gap;
  heatmap.height = bar_height;

  const std::array<unsigned char, 3> white{255, 255, 255}, ink{20, 20, 20};
  Canvas canvas(heatmap.width, heatmap.height, white);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float t = error.at(x, y, 0) / heatmap.scale;
      const bool marked = mask && mask->at(x, y, 0) > 0.5f;
      canvas.set(x, y, marked ? marked_color(t) : heat_color(t));
    }
  }

  // The bar runs from 0 at the bottom row to the scale at the top row.
  const int bar_x = w + gap;
  for (int y = 0; y < bar_height; ++y) {
    const float t = bar_height > 1 ? float(bar_height - 1 - y) / float(bar_height - 1) : 1.0f;
    canvas.fill(bar_x, y, bar_width, 1, heat_color(t));
  }
  const int label_x = bar_x + bar_width + gap;
  canvas.text(label_x, 0, top_label, pixel_size, ink);
  canvas.text(label_x, bar_height - kGlyphH * pixel_size, bottom_label, pixel_size, ink);

  heatmap.rgb = std::move(canvas.rgb());
  return heatmap;
}

float write_heatmap(const Image& error, const std::string& path, const Image* mask) {
  const Heatmap heatmap = make_heatmap(error, mask);
  write_png_rgb8(path, heatmap.width, heatmap.height, heatmap.rgb);
  return heatmap.scale;
}

void write_heat_pixels(const Image& error, float scale, const std::string& path) {
  const int w = error.width(), h = error.height();
  std::vector<unsigned char> rgb(size_t(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::array<unsigned char, 3> c = heat_color(error.at(x, y, 0) / scale);
      std::copy(c.begin(), c.end(), rgb.begin() + (size_t(y) * w + x) * 3);
    }
  }
  write_png_rgb8(path, w, h, rgb);
}

}  // namespace mapray
