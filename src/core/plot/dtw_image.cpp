#include "core/plot/dtw_image.h"

#include <algorithm>
#include <cmath>

namespace mm {

Image drawDtwImage(const FeatureMatrix& a, const FeatureMatrix& b, const Tube& tube, const WarpPath& path,
                   const DtwImageOptions& options) {
  const int n = tube.rows, m = tube.cols;
  if (n < 1 || m < 1 || a.rows() != n || b.rows() != m) return Image();
  const double scale = std::min(static_cast<double>(std::max(1, options.maxCellPixels)),
                                static_cast<double>(std::max(1, options.maxSize)) / std::max(n, m));
  const int w = std::max(1, static_cast<int>(std::lround(m * scale)));
  const int h = std::max(1, static_cast<int>(std::lround(n * scale)));
  std::vector<double> sum(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0.0);
  std::vector<int> count(sum.size(), 0);
  const auto px = [&](int j) { return std::min(w - 1, static_cast<int>(j * scale)); };
  const auto py = [&](int i) { return std::min(h - 1, static_cast<int>(i * scale)); };
  if (scale >= 1.0) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int i = std::min(n - 1, static_cast<int>(y / scale)), j = std::min(m - 1, static_cast<int>(x / scale));
        if (!tube.contains(i, j)) continue;
        const std::size_t k = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
        sum[k] = 1.0 - a.row(i).dot(b.row(j));
        count[k] = 1;
      }
  } else {
    for (int i = 0; i < n; ++i) {
      const std::size_t row = static_cast<std::size_t>(py(i)) * static_cast<std::size_t>(w);
      for (int j = tube.lo[static_cast<std::size_t>(i)]; j <= tube.hi[static_cast<std::size_t>(i)]; ++j) {
        const std::size_t k = row + static_cast<std::size_t>(px(j));
        sum[k] += 1.0 - a.row(i).dot(b.row(j));
        ++count[k];
      }
    }
  }
  std::vector<double> drawn;
  for (std::size_t k = 0; k < sum.size(); ++k)
    if (count[k] > 0) {
      sum[k] /= count[k];
      drawn.push_back(sum[k]);
    }
  Image img(w, h, options.outside);
  if (!drawn.empty()) {
    const double lo = *std::min_element(drawn.begin(), drawn.end());
    const std::size_t q =
        std::min(drawn.size() - 1, static_cast<std::size_t>(options.highQuantile * (drawn.size() - 1)));
    std::nth_element(drawn.begin(), drawn.begin() + static_cast<std::ptrdiff_t>(q), drawn.end());
    const double hi = std::max(drawn[q], lo + 1e-12);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t k = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
        if (count[k] > 0) img.set(x, y, grey((sum[k] - lo) / (hi - lo)));
      }
  }
  const int half = scale > 1.0 ? static_cast<int>(scale / 2) : 0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const int x = px(path[k].j) + half, y = py(path[k].i) + half;
    if (k == 0) {
      img.set(x, y, options.path);
    } else {
      img.line(px(path[k - 1].j) + half, py(path[k - 1].i) + half, x, y, options.path);
    }
  }
  return img;
}

DiagonalProfile diagonalMeans(const FeatureMatrix& a, const FeatureMatrix& b, int minOverlap) {
  const int n = static_cast<int>(a.rows()), m = static_cast<int>(b.rows());
  if (n < 1 || m < 1) return {};
  std::vector<double> sum(static_cast<std::size_t>(n + m - 1), 0.0), count(sum.size(), 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const std::size_t d = static_cast<std::size_t>(j - i + n - 1);
      sum[d] += 1.0 - a.row(i).dot(b.row(j));
      count[d] += 1.0;
    }
  DiagonalProfile p;
  p.firstOffset = 1 - n;
  bool started = false;
  for (std::size_t d = 0; d < sum.size(); ++d) {
    if (count[d] < minOverlap) {
      if (!started) ++p.firstOffset;
      continue;
    }
    started = true;
    p.mean.push_back(sum[d] / count[d]);
  }
  return p;
}

std::vector<int> profileMinima(const std::vector<double>& p, double threshold, int minSeparation) {
  std::vector<int> out;
  const int n = static_cast<int>(p.size());
  for (int k = 0; k < n; ++k) {
    const double v = p[static_cast<std::size_t>(k)];
    if (v >= threshold) continue;
    bool isMin = true;
    for (int d = -minSeparation; d <= minSeparation && isMin; ++d) {
      const int q = k + d;
      if (d == 0 || q < 0 || q >= n) continue;
      const double u = p[static_cast<std::size_t>(q)];
      if (u < v || (u == v && q < k)) isMin = false;
    }
    if (isMin) out.push_back(k);
  }
  return out;
}

}  // namespace mm
