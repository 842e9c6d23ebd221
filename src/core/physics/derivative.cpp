#include "core/physics/derivative.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/physics/detail/body_batch.h"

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
  // One least-squares fit of the window about its centre, in offsets scaled by s (which keeps A^T A well
  // conditioned for long windows): a = pinv(A) y with A(k, j) = t_k^j, t_k = (k - centre) / s. The derivative at
  // sample p is (1 / (s dt))^deriv sum_{j >= deriv} j! / (j - deriv)! a_j t_p^(j - deriv).
  const double s = std::max(1.0, window / 2.0);
  const int centre = window / 2;
  Eigen::MatrixXd a(window, q + 1);
  for (int k = 0; k < window; ++k) {
    const double t = (k - centre) / s;
    double v = 1.0;
    for (int j = 0; j <= q; ++j, v *= t) a(k, j) = v;
  }
  const Eigen::MatrixXd pinv = (a.transpose() * a).ldlt().solve(a.transpose());
  const double scale = 1.0 / std::pow(s * dt, deriv);
  for (int p = 0; p < window; ++p) {
    const double t = (p - centre) / s;
    double power = 1.0;  // t^(j - deriv)
    for (int j = deriv; j <= q; ++j, power *= t) {
      double falling = 1.0;  // j! / (j - deriv)!
      for (int k = j - deriv + 1; k <= j; ++k) falling *= k;
      w.row(p) += (scale * falling * power) * pinv.row(j);
    }
  }
  return w;
}

Eigen::MatrixXd savitzkyGolay(const Eigen::MatrixXd& x, double fps, int deriv, const SavitzkyGolayOptions& options) {
  const int n = static_cast<int>(x.rows());
  if (n <= 1) return deriv == 0 ? x : Eigen::MatrixXd::Zero(x.rows(), x.cols()).eval();
  const int window = std::min(savitzkyGolayWindow(fps, options), n);
  const Eigen::MatrixXd w = savitzkyGolayWeights(window, options.order, deriv, 1.0 / fps);
  const int half = window / 2;
  const int last = n - window + half;  // the last sample whose window is centred
  const Eigen::RowVectorXd centred = w.row(half);
  Eigen::MatrixXd out(x.rows(), x.cols());
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    const double* in = x.col(c).data();
    double* o = out.col(c).data();
    detail::convolve(in, o, half, last + 1, centred.data(), window);  // the centred windows
    // The windows that slid inwards at the two ends.
    auto slid = [&](int i) {
      const int start = std::clamp(i - half, 0, n - window);
      double sum = 0.0;
      for (int k = 0; k < window; ++k) sum += w(i - start, k) * in[start + k];
      o[i] = sum;
    };
    for (int i = 0; i < half; ++i) slid(i);
    for (int i = last + 1; i < n; ++i) slid(i);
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
