#include "core/derivative.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace mm {

int savitzkyGolayWindow(double fps, const SavitzkyGolayOptions& options) {
  const double frames = std::max(1.0, options.windowSeconds * fps);
  int w = static_cast<int>(std::lround((frames - 1.0) / 2.0)) * 2 + 1;
  w = std::max(w, options.order + 2 + ((options.order + 2) % 2 == 0 ? 1 : 0));
  return std::max(w, 1);
}

Eigen::MatrixXd savitzkyGolayWeights(int window, int order, int deriv, double dt) {
  const int q = std::clamp(order, 0, window - 1);
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(window, window);
  if (deriv > q) return w;
  // Offsets scaled by s keep A^T A well conditioned for long windows.
  const double s = std::max(1.0, window / 2.0);
  double factorial = 1.0;
  for (int k = 2; k <= deriv; ++k) factorial *= k;
  const double scale = factorial / (std::pow(s, deriv) * std::pow(dt, deriv));
  Eigen::MatrixXd a(window, q + 1);
  for (int p = 0; p < window; ++p) {
    for (int k = 0; k < window; ++k) {
      const double t = (k - p) / s;
      double v = 1.0;
      for (int j = 0; j <= q; ++j, v *= t) a(k, j) = v;
    }
    // Row `deriv` of the pseudo-inverse (A^T A)^-1 A^T gives the coefficient of t^deriv.
    const Eigen::MatrixXd pinv = (a.transpose() * a).ldlt().solve(a.transpose());
    w.row(p) = scale * pinv.row(deriv);
  }
  return w;
}

Eigen::MatrixXd savitzkyGolay(const Eigen::MatrixXd& x, double fps, int deriv, const SavitzkyGolayOptions& options) {
  const int n = static_cast<int>(x.rows());
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(x.rows(), x.cols());
  if (n == 0) return out;
  if (n == 1) {
    if (deriv == 0) out = x;
    return out;
  }
  const int window = std::min(savitzkyGolayWindow(fps, options), n);
  const Eigen::MatrixXd w = savitzkyGolayWeights(window, options.order, deriv, 1.0 / fps);
  const int half = window / 2;
  for (int i = 0; i < n; ++i) {
    const int start = std::clamp(i - half, 0, n - window);
    out.row(i) = w.row(i - start) * x.middleRows(start, window);
  }
  return out;
}

Eigen::MatrixXd secondDifference(const Eigen::MatrixXd& x, double fps) {
  const Eigen::Index n = x.rows();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, x.cols());
  if (n < 3) return out;
  const double f2 = fps * fps;
  for (Eigen::Index i = 1; i + 1 < n; ++i) out.row(i) = (x.row(i + 1) - 2.0 * x.row(i) + x.row(i - 1)) * f2;
  out.row(0) = out.row(1);
  out.row(n - 1) = out.row(n - 2);
  return out;
}

}  // namespace mm
