#include "core/align/feature_distance.h"

#include <cmath>
#include <string>

namespace mm {

Result<FeaturePair> combineFeatures(const std::vector<FeatureBlock>& a, const std::vector<FeatureBlock>& b) {
  if (a.empty() || a.size() != b.size())
    return makeError("feature blocks: both clips need the same non-empty list of features, got " +
                     std::to_string(a.size()) + " and " + std::to_string(b.size()));
  Eigen::Index dims = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].name != b[k].name || a[k].values.cols() != b[k].values.cols())
      return makeError("feature blocks: '" + a[k].name + "' and '" + b[k].name + "' do not match");
    if (k > 0 && (a[k].values.rows() != a[0].values.rows() || b[k].values.rows() != b[0].values.rows()))
      return makeError("feature blocks: '" + a[k].name + "' has a different frame count");
    if (!a[k].values.allFinite() || !b[k].values.allFinite())
      return makeError("feature '" + a[k].name + "' has non-finite values");
    dims += a[k].values.cols();
  }
  FeaturePair out;
  out.a.resize(a[0].values.rows(), dims);
  out.b.resize(b[0].values.rows(), dims);
  Eigen::Index col = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const RowMatrix& va = a[k].values;
    const RowMatrix& vb = b[k].values;
    const double frames = static_cast<double>(va.rows() + vb.rows());
    const Eigen::RowVectorXd mean = (va.colwise().sum() + vb.colwise().sum()) / std::max(1.0, frames);
    const double ss = (va.rowwise() - mean).squaredNorm() + (vb.rowwise() - mean).squaredNorm();
    const double sigma = std::sqrt(ss / std::max(1.0, frames * static_cast<double>(va.cols())));
    const double scale = sigma > 1e-12 ? a[k].weight / sigma : 0.0;
    out.a.middleCols(col, va.cols()) = (va.rowwise() - mean) * scale;
    out.b.middleCols(col, vb.cols()) = (vb.rowwise() - mean) * scale;
    col += va.cols();
  }
  return out;
}

void normaliseRows(FeatureMatrix& f) {
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    const double n = f.row(i).norm();
    if (n > 0.0) f.row(i) /= n;
  }
}

FeatureMatrix windowFeatures(const FeatureMatrix& f, int window) {
  const Eigen::Index n = f.rows();
  const Eigen::Index w = std::max(1, window);
  FeatureMatrix out(n, f.cols());
  if (n == 0) return out;
  // Running sum from the end: s(i) = s(i+1) + f(i) - f(i+w).
  Eigen::RowVectorXd s = Eigen::RowVectorXd::Zero(f.cols());
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    s += f.row(i);
    if (i + w < n) s -= f.row(i + w);
    out.row(i) = s;
  }
  normaliseRows(out);
  return out;
}

Result<FeaturePair> dtwFeatures(const FeatureExtractor& extractor, const DtwFeatureOptions& options,
                                const Skeleton& skeletonA, const Motion& a, const Skeleton& skeletonB,
                                const Motion& b) {
  if (options.features.features.empty()) return makeError("DTW features: the feature set is empty");
  if (options.window < 1) return makeError("DTW features: window must be at least 1 frame");
  Result<std::vector<FeatureBlock>> fa = extractor.extract(options.features, skeletonA, a);
  if (!fa) return fa.error();
  Result<std::vector<FeatureBlock>> fb = extractor.extract(options.features, skeletonB, b);
  if (!fb) return fb.error();
  Result<FeaturePair> pair = combineFeatures(*fa, *fb);
  if (!pair) return pair.error();
  pair->a = windowFeatures(pair->a, options.window);
  pair->b = windowFeatures(pair->b, options.window);
  return pair;
}

}  // namespace mm
