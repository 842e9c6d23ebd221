// PCA for the paper's comparison (section 4.4, Figure 6): "the number of principal components and the size of
// the DOF mode". The data matrix has one row per frame (all frames of all motions stacked) and one column per DOF;
// it is centred by its column mean, and k principal axes are kept:
//   X (samples x dofs) ~ 1 mean^T + scores (samples x k) * components^T (k x dofs).
// Axes from the DOF x DOF Gram matrix of the centred data (Eigen::SelfAdjointEigenSolver), eigenvalues sorted
// descending, signs fixed as in the HOSVD (largest-magnitude entry of each axis positive). Stored numbers count
// what a PCA-compressed data set keeps: k*dofs (axes) + samples*k (scores) + dofs (mean).
// The Tucker side of the comparison truncates the DOF mode of a frame-dof model to k and keeps the others.
#pragma once

#include <Eigen/Core>

#include "core/base/error.h"
#include "core/tensor/tensor.h"

namespace mm {

struct PcaModel {
  Eigen::VectorXd mean;            // dofs
  Eigen::MatrixXd components;      // dofs x k, orthonormal columns, descending variance
  Eigen::MatrixXd scores;          // samples x k
  Eigen::VectorXd singularValues;  // all dofs singular values of the centred matrix, descending (zero-padded)

  Eigen::Index componentCount() const { return components.cols(); }
  Eigen::Index storedNumbers() const { return components.size() + scores.size() + mean.size(); }
};

// k in 1..dofs. Errors: an empty or non-finite matrix, k out of range.
Result<PcaModel> computePca(const Eigen::MatrixXd& data, Eigen::Index components);
// Leading k axes and score columns of a model (k in 1..componentCount()): the same as computePca with k.
Result<PcaModel> truncatePca(const PcaModel& model, Eigen::Index components);
// samples x dofs.
Eigen::MatrixXd reconstructPca(const PcaModel& model);

// The PCA data matrix of a frame-dof tensor (mode 0 frames, mode 1 DOFs, the rest natural): row
// frame + frames * cell (cells in storage order, first natural mode fastest), column dof. This is
// unfold(x, 1)^T. For a data-arrangement tensor pass x.reshaped({frames, dofs, natural dims...}).
// x.order() < 2 is asserted.
Eigen::MatrixXd pcaDataMatrix(const Tensor& frameDof);

}  // namespace mm
