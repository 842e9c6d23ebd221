// Reconstruction of one cell and synthesis by weights from a Tucker model (paper sections 2.4 and 4.5).
//
// Modes are either technical (data, or frame and DOF: expanded fully through their factor matrices) or natural
// (actor, style, repetition: contracted with one weight vector over their labels). A natural mode's weight
// vector w (length I_k, one weight per label) stands for the row w^T U_k: one-hot w reproduces that label's
// cell, weights summing to one interpolate between labels, any other weights extrapolate; "mean" is the
// uniform 1/I_k vector. The result holds the technical modes only, in their original order: with technical
// modes first (frame-dof: dims (frames, dofs); data: (frames*dofs), index frame + frames*dof) the values are one
// frames x dofs column-major clip: Eigen::Map<const Eigen::MatrixXd>(out.data(), frames, dofs).
//
// Order of work (what makes sliders cheap): first every natural mode's row w^T U_k (1 x r_k), then the core is
// contracted with those rows, last mode first (each step one matrix-vector product over the contiguous core),
// leaving a tiny tensor over the technical ranks, which is then expanded by the technical factors (the modes
// that grow least first; the last product writes straight into the output). The Synthesizer job allocates all
// buffers once; run() allocates nothing of its own.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/tensor/hosvd.h"
#include "core/tensor/tensor.h"

namespace mm {

// Weights helpers: e_index of length `size`, and the uniform 1/size vector ("mean").
Eigen::VectorXd oneHotWeights(Eigen::Index size, Eigen::Index index);
Eigen::VectorXd meanWeights(Eigen::Index size);

class Synthesizer {
 public:
  // natural[n]: mode n is natural (weighted); false: technical (expanded). natural.size() == model.order().
  // The model is copied (its core and factors are small after truncation), or moved in when given as an rvalue.
  static Result<Synthesizer> make(TuckerModel model, std::vector<bool> natural);

  // weights.size() == order; weights[n] (length I_n, finite) is read for natural modes, ignored otherwise.
  // out.size() == outputSize(). Bad sizes or non-finite weights are an Error, out untouched.
  Status run(const std::vector<Eigen::VectorXd>& weights, Eigen::Ref<Eigen::VectorXd> out);

  const TensorDims& outputDims() const { return outputDims_; }  // technical I_n in order ({1} if none)
  Eigen::Index outputSize() const { return dimsProduct(outputDims_); }
  const TuckerModel& model() const { return model_; }
  const std::vector<bool>& natural() const { return natural_; }

 private:
  struct Expansion {  // one technical mode product on the small tensor
    int mode = 0;
    Eigen::Index left = 1, in = 1, out = 1, right = 1;
  };
  TuckerModel model_;
  std::vector<bool> natural_;
  TensorDims outputDims_;
  std::vector<int> contractOrder_;     // natural modes, last first
  std::vector<Expansion> expansions_;  // technical modes, cheapest growth first
  std::vector<Eigen::VectorXd> rows_;  // per natural mode: U_k^T w (length r_k)
  Eigen::VectorXd bufferA_, bufferB_;  // ping-pong, sized for the largest intermediate
};

// One-shot synthesis (allocates a Synthesizer): natural modes are those with a non-empty weight vector.
Result<Tensor> synthesize(const TuckerModel& model, const std::vector<Eigen::VectorXd>& weights);

// Reconstruction of one original cell (section 2.4): cell[n] is the label index for natural modes and -1 for
// technical modes. Equals synthesize with one-hot weights.
Result<Tensor> reconstructCell(const TuckerModel& model, const std::vector<Eigen::Index>& cell);

// The values of one cell of a data tensor whose first `technicalModes` modes are technical and the rest natural:
// cell = natural indices (size order - technicalModes). Copies the contiguous block (frames x dofs column-major).
Result<Eigen::VectorXd> cellValues(const Tensor& x, int technicalModes, const std::vector<Eigen::Index>& cell);

// Writes one clip (Motion::values, frames x dofs row-major) into a cell of a data tensor whose first
// `technicalModes` modes are technical (frame-dof: 2, data: 1): the cell block is frames x dofs column-major, so
// the data index is frame + frames*dof. Errors: wrong cell, or frames*dofs != the cell block size.
Status setCellValues(Tensor& x, int technicalModes, const std::vector<Eigen::Index>& cell, const RowMatrix& clip);

// A synthesised or reconstructed cell (frames x dofs column-major values) as Motion::values. Errors on a size
// mismatch.
Result<RowMatrix> cellToClip(const Eigen::Ref<const Eigen::VectorXd>& values, Eigen::Index frames, Eigen::Index dofs);

}  // namespace mm
