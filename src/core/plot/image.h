// An 8-bit RGB raster for plots and matrices drawn by the core (no GL): the DTW cost matrix, feature plots.
// Written as PNG by render/png.h.
#pragma once

#include <cstdint>
#include <vector>

namespace mm {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, top row first, 3 bytes a pixel

  Image() = default;
  Image(int w, int h, Rgb fill = {255, 255, 255});

  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  void set(int x, int y, Rgb c);  // ignores pixels outside
  Rgb get(int x, int y) const;
  void fillRect(int x0, int y0, int x1, int y1, Rgb c);  // inclusive-exclusive, clipped
  // Blends c over the rectangle with opacity alpha in [0, 1].
  void blendRect(int x0, int y0, int x1, int y1, Rgb c, double alpha);
  void line(int x0, int y0, int x1, int y1, Rgb c, int thickness = 1);  // Bresenham, clipped
};

// Grey level for a value in [0, 1] (0 = black); values outside are clamped.
Rgb grey(double v);

}  // namespace mm
