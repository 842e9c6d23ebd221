#include "core/align/feature_distance.h"

#include <cmath>
#include <string>

namespace mm {

Result<std::vector<FeatureMatrix>> combineFeatureSets(const std::vector<std::vector<FeatureBlock>>& clips) {
  if (clips.empty() || clips[0].empty()) return makeError("feature blocks: no clip or an empty list of features");
  Eigen::Index dims = 0;
  for (const std::vector<FeatureBlock>& c : clips)
    if (c.size() != clips[0].size())
      return makeError("feature blocks: every clip needs the same list of features, got " +
                       std::to_string(clips[0].size()) + " and " + std::to_string(c.size()));
  for (std::size_t k = 0; k < clips[0].size(); ++k) {
    for (const std::vector<FeatureBlock>& c : clips) {
      if (c[k].name != clips[0][k].name || c[k].values.cols() != clips[0][k].values.cols())
        return makeError("feature blocks: '" + clips[0][k].name + "' and '" + c[k].name + "' do not match");
      if (k > 0 && c[k].values.rows() != c[0].values.rows())
        return makeError("feature blocks: '" + c[k].name + "' has a different frame count");
      if (!c[k].values.allFinite()) return makeError("feature '" + c[k].name + "' has non-finite values");
    }
    dims += clips[0][k].values.cols();
  }
  std::vector<FeatureMatrix> out(clips.size());
  for (std::size_t c = 0; c < clips.size(); ++c) out[c].resize(clips[c][0].values.rows(), dims);
  Eigen::Index col = 0;
  for (std::size_t k = 0; k < clips[0].size(); ++k) {
    const Eigen::Index width = clips[0][k].values.cols();
    double frames = 0.0;
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(width);
    for (const std::vector<FeatureBlock>& c : clips) {
      frames += static_cast<double>(c[k].values.rows());
      sum += c[k].values.colwise().sum();
    }
    const Eigen::RowVectorXd mean = sum / std::max(1.0, frames);
    double ss = 0.0;
    for (const std::vector<FeatureBlock>& c : clips) ss += (c[k].values.rowwise() - mean).squaredNorm();
    const double sigma = std::sqrt(ss / std::max(1.0, frames * static_cast<double>(width)));
    const double scale = sigma > 1e-12 ? clips[0][k].weight / sigma : 0.0;
    for (std::size_t c = 0; c < clips.size(); ++c)
      out[c].middleCols(col, width) = (clips[c][k].values.rowwise() - mean) * scale;
    col += width;
  }
  return out;
}

Result<FeaturePair> combineFeatures(const std::vector<FeatureBlock>& a, const std::vector<FeatureBlock>& b) {
  if (a.empty() || a.size() != b.size())
    return makeError("feature blocks: both clips need the same non-empty list of features, got " +
                     std::to_string(a.size()) + " and " + std::to_string(b.size()));
  auto both = combineFeatureSets({a, b});
  if (!both) return both.error();
  return FeaturePair{std::move((*both)[0]), std::move((*both)[1])};
}

void normaliseRows(FeatureMatrix& f) {
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    const double n = f.row(i).norm();
    if (n > 0.0) f.row(i) /= n;
  }
}

FeatureMatrix windowFeatures(const FeatureMatrix& f, int window, bool centred) {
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
  if (centred) {  // F(i) = forward sum from i - back, the first rows truncated at frame 0
    const Eigen::Index back = (w - 1) / 2;
    FeatureMatrix shifted(n, f.cols());
    Eigen::RowVectorXd head = Eigen::RowVectorXd::Zero(f.cols());
    for (Eigen::Index i = 0; i < n; ++i) {
      if (i >= back) {
        shifted.row(i) = out.row(i - back);
        continue;
      }
      head.setZero();
      for (Eigen::Index k = 0; k <= std::min(n - 1, i + w / 2); ++k) head += f.row(k);
      shifted.row(i) = head;
    }
    out = std::move(shifted);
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
