#include "core/tensor/synthesis.h"

#include <algorithm>
#include <string>
#include <utility>

namespace mm {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using ConstMap = Eigen::Map<const MatrixXd>;
using MutMap = Eigen::Map<MatrixXd>;
using MutVec = Eigen::Map<VectorXd>;

VectorXd oneHotWeights(Index size, Index index) {
  VectorXd w = VectorXd::Zero(size);
  if (index >= 0 && index < size) w(index) = 1.0;
  return w;
}

VectorXd meanWeights(Index size) { return VectorXd::Constant(size, 1.0 / static_cast<double>(size)); }

Result<Synthesizer> Synthesizer::make(TuckerModel modelIn, std::vector<bool> natural) {
  const int n = modelIn.order();
  if (static_cast<int>(natural.size()) != n)
    return makeError("synthesis: " + std::to_string(natural.size()) + " mode kinds given for a model of " +
                     std::to_string(n) + " modes");
  Synthesizer s;
  s.model_ = std::move(modelIn);
  const TuckerModel& model = s.model_;
  s.natural_ = std::move(natural);
  TensorDims cur = model.ranks();
  Index largest = 1;  // the buffers hold the intermediates only: the first step reads the core in place
  s.rows_.resize(static_cast<size_t>(n));
  for (int k = n - 1; k >= 0; --k) {
    if (!s.natural_[static_cast<size_t>(k)]) continue;
    s.contractOrder_.push_back(k);
    s.rows_[static_cast<size_t>(k)].resize(cur[static_cast<size_t>(k)]);
    cur[static_cast<size_t>(k)] = 1;
    largest = std::max(largest, dimsProduct(cur));
  }
  std::vector<int> technical;
  for (int k = 0; k < n; ++k)
    if (!s.natural_[static_cast<size_t>(k)]) technical.push_back(k);
  std::stable_sort(technical.begin(), technical.end(), [&](int a, int b) {
    const MatrixXd& fa = model.factors[static_cast<size_t>(a)];
    const MatrixXd& fb = model.factors[static_cast<size_t>(b)];
    return fa.rows() * fb.cols() < fb.rows() * fa.cols();  // I_a / r_a < I_b / r_b
  });
  for (int k : technical) {
    Expansion e;
    e.mode = k;
    e.left = dimsBefore(cur, k);
    e.in = cur[static_cast<size_t>(k)];
    e.out = model.factors[static_cast<size_t>(k)].rows();
    e.right = dimsAfter(cur, k);
    cur[static_cast<size_t>(k)] = e.out;
    largest = std::max(largest, dimsProduct(cur));
    s.expansions_.push_back(e);
  }
  for (int k = 0; k < n; ++k)
    if (!s.natural_[static_cast<size_t>(k)]) s.outputDims_.push_back(model.factors[static_cast<size_t>(k)].rows());
  if (s.outputDims_.empty()) s.outputDims_.push_back(1);
  s.bufferA_.resize(largest);
  s.bufferB_.resize(largest);
  return s;
}

Status Synthesizer::run(const std::vector<VectorXd>& weights, Eigen::Ref<VectorXd> out) {
  const int n = model_.order();
  if (static_cast<int>(weights.size()) != n)
    return makeError("synthesis: " + std::to_string(weights.size()) + " weight vectors for a model of " +
                     std::to_string(n) + " modes");
  if (out.size() != outputSize())
    return makeError("synthesis: output has " + std::to_string(out.size()) + " values, expected " +
                     std::to_string(outputSize()));
  for (int k : contractOrder_) {
    const VectorXd& w = weights[static_cast<size_t>(k)];
    if (w.size() != model_.factors[static_cast<size_t>(k)].rows())
      return makeError("synthesis: mode " + std::to_string(k) + " has " +
                       std::to_string(model_.factors[static_cast<size_t>(k)].rows()) + " labels, got " +
                       std::to_string(w.size()) + " weights");
    if (!w.allFinite()) return makeError("synthesis: mode " + std::to_string(k) + " has a non-finite weight");
  }
  for (int k : contractOrder_)
    rows_[static_cast<size_t>(k)].noalias() =
        model_.factors[static_cast<size_t>(k)].transpose() * weights[static_cast<size_t>(k)];

  const double* src = model_.core.data();
  double* bufs[2] = {bufferA_.data(), bufferB_.data()};
  int next = 0;
  TensorDims cur = model_.ranks();
  for (int k : contractOrder_) {
    const Index left = dimsBefore(cur, k), in = cur[static_cast<size_t>(k)], right = dimsAfter(cur, k);
    double* dst = bufs[next];
    const VectorXd& row = rows_[static_cast<size_t>(k)];
    for (Index r = 0; r < right; ++r)
      MutVec(dst + r * left, left).noalias() = ConstMap(src + r * left * in, left, in) * row;
    cur[static_cast<size_t>(k)] = 1;
    src = dst;
    next ^= 1;
  }
  for (size_t e = 0; e < expansions_.size(); ++e) {
    const Expansion& x = expansions_[e];
    const MatrixXd& u = model_.factors[static_cast<size_t>(x.mode)];
    double* dst = e + 1 == expansions_.size() ? out.data() : bufs[next];
    if (x.left == 1) {
      MutMap(dst, x.out, x.right).noalias() = u * ConstMap(src, x.in, x.right);
    } else {
      for (Index r = 0; r < x.right; ++r)
        MutMap(dst + r * x.left * x.out, x.left, x.out).noalias() =
            ConstMap(src + r * x.left * x.in, x.left, x.in) * u.transpose();
    }
    src = dst;
    next ^= 1;
  }
  if (expansions_.empty()) out(0) = src[0];
  return okStatus();
}

Result<Tensor> synthesize(const TuckerModel& model, const std::vector<VectorXd>& weights) {
  std::vector<bool> natural;
  for (const VectorXd& w : weights) natural.push_back(w.size() > 0);
  auto s = Synthesizer::make(model, natural);
  if (!s) return s.error();
  Tensor out(s->outputDims());
  if (Status st = s->run(weights, out.values()); !st) return st.error();
  return out;
}

Result<Tensor> reconstructCell(const TuckerModel& model, const std::vector<Index>& cell) {
  if (static_cast<int>(cell.size()) != model.order())
    return makeError("cell reconstruction: " + std::to_string(cell.size()) + " indices for a model of " +
                     std::to_string(model.order()) + " modes");
  std::vector<VectorXd> weights(cell.size());
  for (size_t k = 0; k < cell.size(); ++k) {
    if (cell[k] < 0) continue;
    if (cell[k] >= model.factors[k].rows())
      return makeError("cell reconstruction: index " + std::to_string(cell[k]) + " for mode " + std::to_string(k) +
                       " is outside 0.." + std::to_string(model.factors[k].rows() - 1));
    weights[k] = oneHotWeights(model.factors[k].rows(), cell[k]);
  }
  return synthesize(model, weights);
}

namespace {
// Offset of a cell's block (natural indices `cell`) and the block size; Error text on misfit.
Result<std::pair<Index, Index>> cellBlock(const Tensor& x, int technicalModes, const std::vector<Index>& cell) {
  if (technicalModes < 0 || technicalModes > x.order() || static_cast<int>(cell.size()) != x.order() - technicalModes)
    return makeError("cell: " + std::to_string(cell.size()) + " natural indices with " +
                     std::to_string(technicalModes) + " technical modes do not fit a tensor of " +
                     std::to_string(x.order()) + " modes");
  const Index block = dimsBefore(x.dims(), technicalModes);
  Index at = 0;
  for (size_t k = cell.size(); k-- > 0;) {
    const Index dim = x.dim(technicalModes + static_cast<int>(k));
    if (cell[k] < 0 || cell[k] >= dim)
      return makeError("cell: index " + std::to_string(cell[k]) + " for mode " +
                       std::to_string(technicalModes + static_cast<int>(k)) + " is outside 0.." +
                       std::to_string(dim - 1));
    at = at * dim + cell[k];
  }
  return std::pair<Index, Index>{at * block, block};
}
}  // namespace

Result<VectorXd> cellValues(const Tensor& x, int technicalModes, const std::vector<Index>& cell) {
  auto b = cellBlock(x, technicalModes, cell);
  if (!b) return b.error();
  return VectorXd(x.values().segment(b->first, b->second));
}

Status setCellValues(Tensor& x, int technicalModes, const std::vector<Index>& cell, const RowMatrix& clip) {
  auto b = cellBlock(x, technicalModes, cell);
  if (!b) return b.error();
  if (clip.size() != b->second)
    return makeError("cell: a clip of " + std::to_string(clip.rows()) + " frames x " + std::to_string(clip.cols()) +
                     " dofs does not fill a block of " + std::to_string(b->second) + " values");
  Eigen::Map<MatrixXd>(x.data() + b->first, clip.rows(), clip.cols()) = clip;
  return okStatus();
}

Result<RowMatrix> cellToClip(const Eigen::Ref<const VectorXd>& values, Index frames, Index dofs) {
  if (frames < 1 || dofs < 1 || values.size() != frames * dofs)
    return makeError("cell: " + std::to_string(values.size()) + " values are not " + std::to_string(frames) +
                     " frames x " + std::to_string(dofs) + " dofs");
  return RowMatrix(Eigen::Map<const MatrixXd>(values.data(), frames, dofs));
}

}  // namespace mm
