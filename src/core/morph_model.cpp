// STAND-IN for the lead's MorphModel implementation (branch gui only, replaced when main's lands): loads the
// cells, resamples each linearly to the reference's length, and synthesises the full-rank multilinear blend
// sum_cells prod_modes w[mode][label] * cell. Truncation is recorded but not applied; errors() are zero.
#include "core/morph_model.h"

#include <algorithm>
#include <cmath>

#include "core/clip_io.h"

namespace mm {

struct MorphModelData {
  Manifest manifest;
  std::vector<Skeleton> skeletons;
  std::vector<Motion> clips;
  std::vector<int> ranks;
  int reference = 0;
};

MorphModel::MorphModel() : d_(std::make_unique<MorphModelData>()) {}
MorphModel::~MorphModel() = default;
MorphModel::MorphModel(MorphModel&&) noexcept = default;
MorphModel& MorphModel::operator=(MorphModel&&) noexcept = default;

const Manifest& MorphModel::manifest() const { return d_->manifest; }
int MorphModel::frameCount() const { return d_->clips.empty() ? 0 : d_->clips[0].frameCount(); }
double MorphModel::fps() const { return d_->manifest.fps; }
int MorphModel::cellCount() const { return static_cast<int>(d_->clips.size()); }
const Skeleton& MorphModel::skeleton() const { return d_->skeletons[static_cast<size_t>(d_->reference)]; }
const Skeleton& MorphModel::cellSkeleton(int cell) const { return d_->skeletons[static_cast<size_t>(cell)]; }
const Motion& MorphModel::alignedClip(int cell) const { return d_->clips[static_cast<size_t>(cell)]; }

std::vector<std::string> MorphModel::modeNames() const {
  std::vector<std::string> out = {"frame", "dof"};
  for (const auto& m : d_->manifest.modes) out.push_back(m.name);
  return out;
}
std::vector<int> MorphModel::fullRanks() const {
  std::vector<int> out = {frameCount(), d_->clips.empty() ? 0 : static_cast<int>(d_->clips[0].values.cols())};
  for (const auto& m : d_->manifest.modes) out.push_back(static_cast<int>(m.labels.size()));
  return out;
}
int MorphModel::firstNaturalMode() const { return 2; }

Status MorphModel::setRanks(const std::vector<int>& ranks) {
  const std::vector<int> full = fullRanks();
  if (ranks.size() != full.size()) return makeError("setRanks: one rank per mode expected");
  d_->ranks = ranks;
  for (size_t i = 0; i < full.size(); ++i) d_->ranks[i] = std::clamp(ranks[i], 1, full[i]);
  return okStatus();
}
const std::vector<int>& MorphModel::ranks() const { return d_->ranks; }
size_t MorphModel::storedNumbers() const {
  size_t n = 1;
  for (int r : d_->ranks) n *= static_cast<size_t>(r);
  const std::vector<int> full = fullRanks();
  for (size_t i = 0; i < full.size(); ++i) n += static_cast<size_t>(full[i]) * static_cast<size_t>(d_->ranks[i]);
  return n;
}

Result<Motion> MorphModel::synthesize(const std::vector<Eigen::VectorXd>& weights) const {
  const auto& modes = d_->manifest.modes;
  if (weights.size() != modes.size()) return makeError("synthesize: one weight vector per natural mode expected");
  Motion out = d_->clips[0];
  out.values.setZero();
  out.name = "synthesized";
  for (size_t c = 0; c < d_->clips.size(); ++c) {
    const auto& at = d_->manifest.cells[c].at;
    double w = 1.0;
    for (size_t m = 0; m < modes.size(); ++m) w *= weights[m][at[m]];
    if (w != 0.0) out.values += w * d_->clips[c].values;
  }
  return out;
}

Motion MorphModel::reconstructCell(int cell) const { return d_->clips[static_cast<size_t>(cell)]; }
ModelErrors MorphModel::errors() const { return {}; }
MorphModelData& MorphModel::data() { return *d_; }
const MorphModelData& MorphModel::data() const { return *d_; }

namespace {
Motion resample(const Motion& in, int frames, double fps) {
  Motion out;
  out.fps = fps;
  out.name = in.name;
  out.values.resize(frames, in.values.cols());
  for (int f = 0; f < frames; ++f) {
    const double t = frames > 1 ? static_cast<double>(f) * (in.frameCount() - 1) / (frames - 1) : 0.0;
    const int a = std::min(static_cast<int>(t), in.frameCount() - 1);
    const int b = std::min(a + 1, in.frameCount() - 1);
    out.values.row(f) = (1.0 - (t - a)) * in.values.row(a) + (t - a) * in.values.row(b);
  }
  return out;
}
}  // namespace

Result<MorphModel> buildMorphModel(const Manifest& manifest, const ProgressFn& progress, const CancelToken* cancel) {
  if (Status st = manifest.validate(); !st) return st.error();
  MorphModel model;
  MorphModelData& d = model.data();
  d.manifest = manifest;
  std::sort(d.manifest.cells.begin(), d.manifest.cells.end(), [&](const ManifestCell& a, const ManifestCell& b) {
    return manifest.linearIndex(a.at) < manifest.linearIndex(b.at);
  });
  std::vector<Clip> clips;
  for (size_t c = 0; c < d.manifest.cells.size(); ++c) {
    if (cancel && (*cancel)()) return makeError("cancelled");
    const ManifestCell& cell = d.manifest.cells[c];
    auto clip = loadAnyClip(manifest.resolve(cell.skeleton), manifest.resolve(cell.motion), manifest.sourceFps);
    if (!clip) return clip.error();
    if (cell.at == manifest.reference) d.reference = static_cast<int>(c);
    clips.push_back(std::move(clip.value()));
    if (progress) progress(static_cast<double>(c + 1) / static_cast<double>(d.manifest.cells.size()), "loading clips");
  }
  const Motion& ref = clips[static_cast<size_t>(d.reference)].motion;
  const int frames = std::max(2, static_cast<int>(std::lround(ref.duration() * manifest.fps)) + 1);
  for (Clip& c : clips) {
    d.skeletons.push_back(c.skeleton);
    d.clips.push_back(resample(c.motion, frames, manifest.fps));
  }
  d.ranks = model.fullRanks();
  return model;
}

}  // namespace mm
