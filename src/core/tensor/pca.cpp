#include "core/tensor/pca.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "core/tensor/hosvd.h"

namespace mm {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

Result<PcaModel> computePca(const MatrixXd& data, Index components) {
  if (data.rows() < 1 || data.cols() < 1) return makeError("PCA of an empty matrix");
  if (!data.allFinite()) return makeError("PCA: the data holds non-finite values");
  if (components < 1 || components > data.cols())
    return makeError("PCA: " + std::to_string(components) + " components requested, expected 1.." +
                     std::to_string(data.cols()) + " (the number of DOFs)");
  PcaModel m;
  m.mean = data.colwise().mean().transpose();
  const MatrixXd centred = data.rowwise() - m.mean.transpose();
  MatrixXd g = MatrixXd::Zero(data.cols(), data.cols());
  g.selfadjointView<Eigen::Lower>().rankUpdate(centred.transpose());
  g.triangularView<Eigen::StrictlyUpper>() = g.transpose();
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(g);  // ascending
  const Index d = data.cols();
  m.singularValues.resize(d);
  MatrixXd axes(d, components);
  for (Index j = 0; j < d; ++j) m.singularValues(j) = std::sqrt(std::max(0.0, es.eigenvalues()(d - 1 - j)));
  for (Index j = 0; j < components; ++j) axes.col(j) = es.eigenvectors().col(d - 1 - j);
  detail::fixSigns(axes);
  m.components = std::move(axes);
  m.scores = centred * m.components;
  return m;
}

Result<PcaModel> truncatePca(const PcaModel& model, Index components) {
  if (components < 1 || components > model.componentCount())
    return makeError("PCA truncation: " + std::to_string(components) + " components requested, the model has " +
                     std::to_string(model.componentCount()));
  PcaModel t;
  t.mean = model.mean;
  t.components = model.components.leftCols(components);
  t.scores = model.scores.leftCols(components);
  t.singularValues = model.singularValues;
  return t;
}

MatrixXd reconstructPca(const PcaModel& model) {
  MatrixXd x = model.scores * model.components.transpose();
  x.rowwise() += model.mean.transpose();
  return x;
}

MatrixXd pcaDataMatrix(const Tensor& frameDof) {
  assert(frameDof.order() >= 2);
  return unfold(frameDof, 1).transpose();
}

}  // namespace mm
