#include "core/morph/morph_model.h"

#include <algorithm>
#include <cmath>

#include "core/morph/detail/morph_model_data.h"
#include "core/motion/kinematics.h"

namespace mm {

MorphModel::MorphModel() : d_(std::make_unique<MorphModelData>()) {}
MorphModel::~MorphModel() = default;
MorphModel::MorphModel(MorphModel&&) noexcept = default;
MorphModel& MorphModel::operator=(MorphModel&&) noexcept = default;

const Manifest& MorphModel::manifest() const { return d_->manifest; }
int MorphModel::frameCount() const { return d_->frames; }
double MorphModel::fps() const { return d_->fps; }
int MorphModel::cellCount() const { return static_cast<int>(d_->aligned.size()); }
bool MorphModel::hasClips() const { return !d_->aligned.empty(); }
const Skeleton& MorphModel::skeleton() const {
  return d_->skeletons[d_->skeletons.size() == 1 ? 0 : static_cast<size_t>(d_->referenceCell)];
}
const Skeleton& MorphModel::cellSkeleton(int cell) const { return d_->skeletons[static_cast<size_t>(cell)]; }
double MorphModel::sourceFps() const { return d_->sourceFps; }
const Motion& MorphModel::alignedClip(int cell) const { return d_->aligned[static_cast<size_t>(cell)]; }
const std::vector<double>& MorphModel::cellWarpTimes(int cell) const {
  static const std::vector<double> kNoWarp;
  const size_t c = static_cast<size_t>(cell);
  return c < d_->warpTimes.size() ? d_->warpTimes[c] : kNoWarp;
}
std::vector<std::string> MorphModel::modeNames() const { return d_->modeNames; }
int MorphModel::firstNaturalMode() const { return d_->technicalModes(); }
const std::vector<int>& MorphModel::ranks() const { return d_->ranks; }
size_t MorphModel::storedNumbers() const { return static_cast<size_t>(d_->truncated().storedNumbers()); }
MorphModelData& MorphModel::data() { return *d_; }
const MorphModelData& MorphModel::data() const { return *d_; }
const Tensor& MorphModel::dataTensor() const { return d_->data; }
Tensor MorphModel::arrangedTensor(Arrangement a) const { return d_->arranged(a); }
int MorphModel::dofCount() const { return d_->codec ? d_->codec->width() : 0; }
int MorphModel::referenceCell() const { return d_->referenceCell; }
const std::vector<int>& MorphModel::cellLabels(int cell) const { return d_->cellAt.at(static_cast<size_t>(cell)); }
const TuckerModel& MorphModel::decomposition() const { return d_->full; }
ModelErrors MorphModel::errorsOf(const TuckerModel& model) const { return modelErrors(*d_, model); }
ModelErrors MorphModel::cellErrors(int cell, const Eigen::MatrixXd& values) const {
  return clipErrors(*d_, cell, values);
}

std::vector<int> MorphModel::fullRanks() const {
  std::vector<int> r;
  for (Eigen::Index x : d_->full.ranks()) r.push_back(static_cast<int>(x));
  return r;
}

Status MorphModel::setRanks(const std::vector<int>& ranks) {
  const std::vector<int> full = fullRanks();
  if (ranks.size() != full.size())
    return makeError("expected " + std::to_string(full.size()) + " ranks, one per mode, got " +
                     std::to_string(ranks.size()));
  TensorDims r;
  for (size_t k = 0; k < ranks.size(); ++k) r.push_back(std::clamp(ranks[k], 1, full[k]));
  if (r == d_->full.ranks()) {
    d_->truncation.reset();
  } else {
    auto t = truncateModel(d_->full, r);
    if (!t) return t.error();
    d_->truncation = std::move(*t);
  }
  d_->synthesizer.reset();  // made from `truncated` by the next synthesis: a build or a table row needs none
  d_->ranks.clear();
  for (Eigen::Index x : r) d_->ranks.push_back(static_cast<int>(x));
  return okStatus();
}

Result<Motion> MorphModel::synthesize(const std::vector<Eigen::VectorXd>& weights) const {
  const int t = d_->technicalModes();
  const size_t natural = d_->manifest.modes.size();
  if (weights.size() != natural)
    return makeError("expected " + std::to_string(natural) + " weight vectors, one per natural mode");
  std::vector<Eigen::VectorXd> all(static_cast<size_t>(t));
  for (size_t k = 0; k < natural; ++k) {
    if (weights[k].size() != static_cast<Eigen::Index>(d_->manifest.modes[k].labels.size()))
      return makeError("mode '" + d_->manifest.modes[k].name + "' needs " +
                       std::to_string(d_->manifest.modes[k].labels.size()) + " weights");
    all.push_back(weights[k]);
  }
  if (!d_->synthesizer) {
    std::vector<bool> kinds(static_cast<size_t>(d_->truncated().order()), false);
    for (size_t k = static_cast<size_t>(t); k < kinds.size(); ++k) kinds[k] = true;
    auto s = Synthesizer::make(d_->truncated(), std::move(kinds));
    if (!s) return s.error();
    d_->synthesizer.emplace(std::move(*s));
  }
  Eigen::VectorXd out(d_->synthesizer->outputSize());
  if (Status s = d_->synthesizer->run(all, out); !s) return s.error();
  const int dofs = d_->codec->width();
  const Eigen::Map<const Eigen::MatrixXd> block(out.data(), d_->frames, dofs);
  Motion m = d_->codec->decode(block, d_->fps, d_->seed.size() ? d_->seed.data() : nullptr);
  m.name = "synthesis";
  return m;
}

Motion MorphModel::reconstructCell(int cell) const {
  std::vector<Eigen::VectorXd> w;
  const auto& at = d_->cellAt[static_cast<size_t>(cell)];
  for (size_t k = 0; k < at.size(); ++k) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d_->manifest.modes[k].labels.size()));
    v[at[k]] = 1.0;
    w.push_back(v);
  }
  auto m = synthesize(w);
  return m ? std::move(*m) : Motion{};
}

ModelErrors MorphModel::errors() const { return modelErrors(*d_, d_->truncated()); }

Tensor MorphModelData::arranged(Arrangement a) const {
  if (a == Arrangement::kFrameDof) return data;
  TensorDims dims = {data.dim(0) * data.dim(1)};
  for (int k = 2; k < data.order(); ++k) dims.push_back(data.dim(k));
  return data.reshaped(dims);
}

ModelErrors clipErrors(const MorphModelData& d, int cell, const Eigen::MatrixXd& values) {
  const Motion& orig = d.aligned[static_cast<size_t>(cell)];
  const Motion rec = d.codec->decode(values, d.fps, orig.values.rows() ? orig.values.row(0).data() : nullptr);
  const Skeleton& sk = d.skeletons[static_cast<size_t>(cell)];
  ModelErrors e;
  double degSum = 0.0, plainSum = 0.0;
  size_t degCount = 0;
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  for (int c : d.codec->rotationColumns())
    for (Eigen::Index f = 0; f < orig.values.rows(); ++f) {
      const double plain = (orig.values(f, c) - rec.values(f, c)) * kDeg;
      degSum += std::abs(std::remainder(plain, 360.0));
      plainSum += std::abs(plain);
      ++degCount;
    }
  e.meanDegrees = degCount ? degSum / static_cast<double>(degCount) : 0.0;
  e.meanDegreesUnwrapped = degCount ? plainSum / static_cast<double>(degCount) : 0.0;
  // Segment ends of every frame, each clip's joints planned once (jointTips: the same values as computePose).
  const Eigen::MatrixXd a = jointTips(sk, orig), b = jointTips(sk, rec);
  double cmSum = 0.0;
  size_t cmCount = 0;
  for (Eigen::Index f = 0; f < a.rows(); ++f) {
    for (Eigen::Index j = 0; j + 2 < a.cols(); j += 3) {
      const double dist = (a.block<1, 3>(f, j) - b.block<1, 3>(f, j)).norm() * kCentimetresPerMetre;
      cmSum += dist;
      e.maxCm = std::max(e.maxCm, dist);
      ++cmCount;
    }
  }
  e.meanCm = cmCount ? cmSum / static_cast<double>(cmCount) : 0.0;
  return e;
}

bool isEstimated(const MorphModelData& d, int cell) {
  return static_cast<size_t>(cell) < d.estimated.size() && d.estimated[static_cast<size_t>(cell)];
}

ModelErrors modelErrors(const MorphModelData& d, const TuckerModel& model) {
  // The technical modes come first: one (kData) or two (kFrameDof), whichever arrangement `model` decomposes.
  const int t = model.order() - static_cast<int>(d.manifest.modes.size());
  std::vector<bool> natural(static_cast<size_t>(model.order()), false);
  for (size_t k = static_cast<size_t>(t); k < natural.size(); ++k) natural[k] = true;
  auto synth = Synthesizer::make(model, natural);
  ModelErrors total;
  if (!synth) return total;
  Eigen::VectorXd out(synth->outputSize());
  const int cells = static_cast<int>(d.aligned.size());
  int observed = 0;
  for (int c = 0; c < cells; ++c) observed += isEstimated(d, c) ? 0 : 1;
  for (int c = 0; c < cells; ++c) {
    if (isEstimated(d, c)) continue;
    std::vector<Eigen::VectorXd> w(static_cast<size_t>(t));
    const auto& at = d.cellAt[static_cast<size_t>(c)];
    for (size_t k = 0; k < at.size(); ++k)
      w.push_back(oneHotWeights(static_cast<Eigen::Index>(d.manifest.modes[k].labels.size()), at[k]));
    if (!synth->run(w, out)) continue;
    const Eigen::Map<const Eigen::MatrixXd> block(out.data(), d.frames, d.codec->width());
    total.addMeanOf(clipErrors(d, c, block), observed);
  }
  return total;
}

}  // namespace mm
