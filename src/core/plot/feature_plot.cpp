#include "core/plot/feature_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/plot/bitmap_font.h"

namespace mm {

namespace {

constexpr Rgb kAxis{40, 40, 40};
constexpr Rgb kGrid{225, 225, 225};
constexpr Rgb kFlight{255, 200, 80};
constexpr Rgb kCurve[3] = {{215, 48, 39}, {26, 152, 80}, {44, 100, 200}};
constexpr const char* kCurveName[3] = {"X", "Y", "Z"};

double niceStep(double range, int target) {
  // The step of 1, 2, 5 or 10 times a power of ten whose tick count is nearest to the target.
  const double raw = range / std::max(1, target);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double best = p;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (std::abs(range / (m * p) - target) < std::abs(range / best - target)) best = m * p;
  return best;
}

std::string tickLabel(double v, double step) {
  char buf[32];
  if (std::abs(v) < step * 1e-6) v = 0.0;
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

std::vector<double> niceTicks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double step = niceStep(hi - lo, target);
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) ticks.push_back(v);
  return ticks;
}

Image plotComAcceleration(const Eigen::MatrixXd& acc, double fps, const std::vector<FrameInterval>& flight,
                          const PlotOptions& o) {
  Image img(o.width, o.height);
  const int left = 64, right = o.width - 16, top = 44, bottom = o.height - 40;
  const int n = static_cast<int>(acc.rows());
  const double duration = n > 1 ? (n - 1) / fps : 1.0;

  // Value range: the data (clipped to +-clampAbs), always including 0 and -g, with a margin.
  double lo = -10.0, hi = 2.0;
  for (int f = 0; f < n; ++f)
    for (int c = 0; c < 3; ++c)
      if (std::isfinite(acc(f, c))) {
        lo = std::min(lo, std::max(acc(f, c), -o.clampAbs));
        hi = std::max(hi, std::min(acc(f, c), o.clampAbs));
      }
  const double pad = 0.05 * (hi - lo);
  lo -= pad;
  hi += pad;
  auto px = [&](double t) { return left + static_cast<int>(std::lround((right - left) * t / duration)); };
  auto py = [&](double v) {
    v = std::clamp(v, lo, hi);
    return bottom - static_cast<int>(std::lround((bottom - top) * (v - lo) / (hi - lo)));
  };

  // Flight phases, shaded over the plot height (from the frame's start to the next frame).
  for (const FrameInterval& p : flight)
    img.blendRect(px(p.first / fps), top, std::max(px((p.last + 1) / fps), px(p.first / fps) + 1), bottom + 1, kFlight,
                  0.45);

  // Grid and tick labels.
  const std::vector<double> yt = niceTicks(lo, hi, 8);
  const double ys = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double v : yt) {
    const int y = py(v);
    img.line(left, y, right, y, kGrid);
    img.line(left - 5, y, left, y, kAxis);
    const std::string s = tickLabel(v, ys);
    drawText(img, left - 8 - textWidth(s), y - 3, s, kAxis);
  }
  const std::vector<double> xt = niceTicks(0.0, duration, 10);
  const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
  for (double t : xt) {
    const int x = px(t);
    img.line(x, top, x, bottom, kGrid);
    img.line(x, bottom, x, bottom + 5, kAxis);
    const std::string s = tickLabel(t, xs);
    drawText(img, x - textWidth(s) / 2, bottom + 9, s, kAxis);
  }
  // Zero line (solid) and -g (dashed).
  img.line(left, py(0.0), right, py(0.0), {120, 120, 120});
  for (int x = left; x < right; x += 10) img.line(x, py(-9.81), std::min(x + 5, right), py(-9.81), {90, 90, 90});

  // Curves.
  for (int c = 0; c < 3; ++c)
    for (int f = 1; f < n; ++f)
      img.line(px((f - 1) / fps), py(acc(f - 1, c)), px(f / fps), py(acc(f, c)), kCurve[c], 2);

  // Frame, labels, legend.
  img.line(left, top, left, bottom, kAxis);
  img.line(left, bottom, right, bottom, kAxis);
  img.line(left, top, right, top, kAxis);
  img.line(right, top, right, bottom, kAxis);
  drawText(img, (left + right - textWidth("TIME [S]")) / 2, bottom + 24, "TIME [S]", kAxis);
  drawText(img, 8, top - 14, "A [M/S^2]", kAxis);
  const std::string title = o.title.empty() ? "CENTRE OF MASS ACCELERATION" : o.title;
  drawText(img, left, 8, title, kAxis, 2);
  int lx = right - 300;
  const int ly = top - 14;
  for (int c = 0; c < 3; ++c) {
    img.line(lx, ly + 3, lx + 18, ly + 3, kCurve[c], 2);
    drawText(img, lx + 22, ly, kCurveName[c], kAxis);
    lx += 44;
  }
  img.blendRect(lx, ly - 1, lx + 18, ly + 8, kFlight, 0.6);
  drawText(img, lx + 22, ly, "FLIGHT", kAxis);
  lx += 70;
  for (int x = lx; x < lx + 18; x += 8) img.line(x, ly + 3, x + 4, ly + 3, {90, 90, 90});
  drawText(img, lx + 22, ly, "-G", kAxis);
  return img;
}

}  // namespace mm
