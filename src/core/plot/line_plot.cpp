#include "core/plot/line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/plot/bitmap_font.h"
#include "core/plot/feature_plot.h"

namespace mm {

Rgb seriesColour(int k) {
  static const Rgb kColours[] = {{44, 100, 200}, {26, 152, 80},  {215, 48, 39},
                                 {240, 140, 20}, {120, 60, 170}, {20, 160, 170}};
  return kColours[static_cast<size_t>(k) % (sizeof kColours / sizeof kColours[0])];
}

namespace {
std::string label(double v, double step) {
  char buf[32];
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return buf;
}
}  // namespace

Image drawLinePlot(const LinePlot& p) {
  Image img(p.width, p.height);
  const Rgb axis{40, 40, 40}, grid{228, 228, 228};
  const int left = 64, right = p.width - 20, top = 40, bottom = p.height - 48;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  bool any = false;
  for (const PlotSeries& s : p.series)
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      if (!any) {
        x0 = x1 = s.x[i];
        y1 = s.y[i];
        any = true;
      }
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y1 = std::max(y1, s.y[i]);
    }
  if (x1 <= x0) x1 = x0 + 1;
  y0 = 0.0;
  if (y1 <= y0) y1 = 1.0;
  y1 *= 1.08;
  auto px = [&](double x) { return left + static_cast<int>(std::lround((right - left) * (x - x0) / (x1 - x0))); };
  auto py = [&](double y) {
    return bottom - static_cast<int>(std::lround((bottom - top) * (std::clamp(y, y0, y1) - y0) / (y1 - y0)));
  };
  const auto yt = niceTicks(y0, y1, 6);
  const double ys = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double v : yt) {
    img.line(left, py(v), right, py(v), grid);
    const std::string s = label(v, ys);
    drawText(img, left - 6 - textWidth(s), py(v) - 3, s, axis);
  }
  const auto xt = niceTicks(x0, x1, 8);
  const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
  for (double v : xt) {
    img.line(px(v), bottom, px(v), bottom + 4, axis);
    const std::string s = label(v, xs);
    drawText(img, px(v) - textWidth(s) / 2, bottom + 8, s, axis);
  }
  img.line(left, top, left, bottom, axis);
  img.line(left, bottom, right, bottom, axis);
  if (p.markerX >= x0 && p.markerX <= x1) img.line(px(p.markerX), top, px(p.markerX), bottom, {200, 60, 60}, 2);
  for (const PlotSeries& s : p.series) {
    int lx = 0, ly = 0;
    bool have = false;
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const int x = px(s.x[i]), y = py(s.y[i]);
      if (have) img.line(lx, ly, x, y, s.colour, 2);
      img.fillRect(x - 2, y - 2, x + 3, y + 3, s.colour);
      lx = x;
      ly = y;
      have = true;
    }
  }
  drawText(img, left, 12, p.title, axis, 2);
  drawText(img, (left + right) / 2 - textWidth(p.xLabel) / 2, bottom + 24, p.xLabel, axis);
  drawText(img, 8, top - 14, p.yLabel, axis);
  int ly = top + 8;
  for (const PlotSeries& s : p.series) {
    const int lx = right - 12 - textWidth(s.name) - 18;
    img.fillRect(lx, ly + 1, lx + 12, ly + 6, s.colour);
    drawText(img, lx + 18, ly, s.name, axis);
    ly += 14;
  }
  return img;
}

}  // namespace mm
