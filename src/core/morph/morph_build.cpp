// buildMorphModel: manifest -> load -> preprocess -> align to the reference -> tensor -> lossless N-mode SVD.
#include <cmath>
#include <map>
#include <mutex>
#include <optional>

#include "core/align/warp.h"
#include "core/base/parallel.h"
#include "core/io/clip_io.h"
#include "core/morph/detail/morph_alignment.h"
#include "core/morph/detail/morph_cell_traits.h"
#include "core/morph/detail/morph_model_data.h"
#include "core/morph/morph_completion.h"
#include "core/morph/morph_model.h"
#include "core/motion/euler_branch.h"
#include "core/preprocess/preprocess.h"

namespace mm {

namespace {

using detail::AlignmentInputs;
using detail::alignmentTimes;
using detail::cellError;
using detail::cellTraits;

// Skeletons of the ASF/AMC cells, each ASF read once for all the cells that share it (5 actors, 40 cells).
using SkeletonCache = std::map<std::filesystem::path, Result<Skeleton>>;

bool asfAmcCell(const ManifestCell& c) {
  return !c.skeleton.empty() && lowerExtension(c.skeleton) == ".asf" && lowerExtension(c.motion) == ".amc";
}

SkeletonCache loadSkeletons(const Manifest& m, const std::vector<bool>& observed) {
  SkeletonCache out;
  for (const ManifestCell& c : m.cells)
    if (!c.missing && asfAmcCell(c) && observed[static_cast<size_t>(m.linearIndex(c.at))])
      if (const std::filesystem::path p = m.resolve(c.skeleton); !out.count(p)) out.emplace(p, loadAsf(p));
  return out;
}

Result<Clip> loadCell(const Manifest& m, const ManifestCell& c, const SkeletonCache& skeletons) {
  const auto motion = m.resolve(c.motion);
  std::optional<std::filesystem::path> second;
  if (!c.skeleton.empty()) second = m.resolve(c.skeleton);
  if (const auto cached = second ? skeletons.find(*second) : skeletons.end(); cached != skeletons.end()) {
    // What loadAsfAmc does, with the skeleton read once.
    if (!cached->second) return cellError(m, c, cached->second.error().what());
    Result<Motion> amc = loadAmc(motion, *cached->second, m.sourceFps);
    if (!amc) return cellError(m, c, amc.error().what());
    if (amc->frameCount() < 2) return cellError(m, c, "the clip has fewer than 2 frames");
    return Clip{*cached->second, std::move(*amc), *second, motion};
  }
  // loadAnyClip takes the skeleton first for an ASF/AMC pair.
  auto clip = second ? loadAnyClip(*second, motion, m.sourceFps) : loadAnyClip(motion, std::nullopt, m.sourceFps);
  if (!clip) return cellError(m, c, clip.error().what());
  if (clip->motion.frameCount() < 2) return cellError(m, c, "the clip has fewer than 2 frames");
  return clip;
}

PreprocessOptions morphPreprocessOptions(const Manifest& manifest) {
  PreprocessOptions pre;
  pre.filter = manifest.preprocess.filter;
  pre.filterOptions.width = manifest.preprocess.filterWidth | 1;  // the binomial mask needs an odd width
  pre.normalize = manifest.preprocess.normalize;
  pre.resample = true;
  pre.fps = manifest.fps;
  return pre;
}

// The state the steps of one model build share. The workers put each cell's error in its own slot, so that the
// error reported is the first failing cell's in linear cell order, whatever the thread count.
struct MorphBuildRun {
  MorphBuildRun(const Manifest& m, const ProgressFn& p, const CancelToken* c, MorphModelData& data, int threads)
      : manifest(m),
        progress(p),
        cancel(c),
        d(data),
        cells(m.cellCount()),
        observed(m.observedCells()),
        workers(workerCount(threads, cells)),
        clips(cells),
        byIndex(cells, nullptr),
        failed(cells),
        seconds(cells, 0.0) {}

  const Manifest& manifest;
  const ProgressFn& progress;
  const CancelToken* cancel;
  MorphModelData& d;
  const size_t cells;
  const std::vector<bool> observed;  // missing cells are estimated by completion
  const int workers;
  std::vector<Clip> clips;                   // per cell, loaded and preprocessed
  std::vector<const ManifestCell*> byIndex;  // per cell, null for a missing one
  std::vector<std::optional<Error>> failed;  // per cell
  std::vector<double> seconds;               // per cell: its clip's duration at the source rate
  int firstObserved = -1;
  std::mutex reportMutex;
  double reported = 0.0;

  void report(double f, const std::string& what) {  // from any worker; one call at a time, never backwards
    if (!progress) return;
    std::lock_guard lock(reportMutex);
    reported = std::max(reported, f);
    progress(reported, what);
  }
  bool cancelled() const { return cancel && (*cancel)(); }
  const Clip& ref() const { return clips[static_cast<size_t>(d.referenceCell)]; }
  std::optional<Error> firstFailure() const {
    for (const std::optional<Error>& e : failed)
      if (e) return e;
    return std::nullopt;
  }

  void startModel() {
    d.manifest = manifest;
    d.fps = manifest.fps;
    d.referenceCell = static_cast<int>(manifest.linearIndex(manifest.reference));
  }

  // 1. Load and preprocess every cell, on the workers, one cell per item.
  Status loadCells() {
    const PreprocessOptions pre = morphPreprocessOptions(manifest);
    for (const ManifestCell& c : manifest.cells)
      if (!c.missing) byIndex[static_cast<size_t>(manifest.linearIndex(c.at))] = &c;
    const SkeletonCache skeletons = loadSkeletons(manifest, observed);
    std::atomic<size_t> loaded{0};
    parallelFor(cells, workers, [&](size_t i) {
      if (!observed[i]) return;
      if (cancelled()) return void(failed[i] = makeError("model build cancelled"));
      const ManifestCell& c = *byIndex[i];
      report(0.45 * static_cast<double>(loaded++) / static_cast<double>(cells),
             "loading " + c.motion.filename().string());
      auto clip = loadCell(manifest, c, skeletons);
      if (!clip) return void(failed[i] = clip.error());
      auto p = preprocess(clip->skeleton, clip->motion, pre);
      if (!p) return void(failed[i] = cellError(manifest, c, "preprocess: " + p.error().what()));
      seconds[i] = (clip->motion.frameCount() - 1) / clip->motion.fps;  // before resampling drops the tail
      clip->motion = std::move(*p);
      clips[i] = std::move(*clip);
    });
    if (auto e = firstFailure()) return *e;
    return okStatus();
  }

  // Every clip of the tensor has the first observed clip's joints and channels.
  Status checkChannelLayouts() {
    for (size_t i = 0; i < cells; ++i) {
      if (!observed[i]) continue;
      if (firstObserved < 0) firstObserved = static_cast<int>(i);
      if (static_cast<int>(i) != firstObserved &&
          !sameChannelLayout(clips[static_cast<size_t>(firstObserved)].skeleton, clips[i].skeleton))
        return cellError(manifest, *byIndex[i],
                         "its skeleton has other joints or channels than the first cell's; "
                         "every clip of a data set needs the same channel layout");
    }
    return okStatus();
  }

  // The reference sets the frame count, and its first frame the Euler branch of every clip.
  void takeReferenceTimeline() {
    d.frames = ref().motion.frameCount();
    d.seed = ref().motion.values.row(0).transpose();
  }

  // 2. Every clip read on the reference's timeline at the times of its alignment (detail/morph_alignment.h),
  // then its Euler angles put on the branch nearest the reference's first frame (the same poses, continuous in
  // time), so that the tensor does not average 360-degree wraps or the two Euler solutions of a joint across clips
  // (an upside-down root halfway between two clips otherwise). On the workers, one cell per item.
  Status alignCells() {
    AlignmentInputs in{manifest, clips, byIndex, d.referenceCell, workers, {}, {}};
    if (progress) in.report = [this](double f, const std::string& what) { report(0.45 + 0.4 * f, what); };
    if (cancel) in.cancelled = [this] { return cancelled(); };
    auto times = alignmentTimes(in);
    if (!times) return times.error();
    d.warpTimes = std::move(*times);
    d.aligned.resize(cells);
    // The reference's times are the identity unless it is warped onto a style's timeline.
    const bool identity =
        manifest.alignment.method != AlignmentMethod::kDtw || manifest.alignment.reference == AlignmentReference::kTake;
    parallelFor(cells, workers, [&](size_t i) {
      if (!observed[i]) return;
      if (cancelled()) return void(failed[i] = makeError("model build cancelled"));
      if (identity && static_cast<int>(i) == d.referenceCell) {  // the reference take itself, unresampled
        d.aligned[i] = ref().motion;
        return;
      }
      auto a = sampleMotion(clips[i].skeleton, clips[i].motion, d.warpTimes[i], ref().motion.fps);
      if (!a) return void(failed[i] = cellError(manifest, *byIndex[i], a.error().what()));
      // The branch chosen in the channels themselves (euler_branch.h): what a round trip through quaternions
      // (toMotion(toQuatMotion(a), seed)) gives, without its trigonometry and round-off.
      if (Status s = rebranchMotion(clips[i].skeleton, *a, d.seed.data()); !s)
        return void(failed[i] = cellError(manifest, *byIndex[i], s.error().what()));
      d.aligned[i] = std::move(*a);
    });
    if (auto e = firstFailure()) return *e;
    return okStatus();
  }

  // 2b. What a usable synthesis needs of each cell (detail/morph_cell_traits.h): contacts through the warp,
  // where the feet stood, bone lengths.
  Status describeCells() {
    d.sourceFps = manifest.sourceFps;
    d.contacts.assign(cells, {});
    d.contactY.assign(cells, {});
    d.bones.assign(cells, {});
    d.cellSeconds = seconds;
    parallelFor(cells, workers, [&](size_t i) {
      if (!observed[i]) return;
      auto traits = cellTraits(clips[i].skeleton, clips[i].motion, d.warpTimes[i]);
      if (!traits) return void(failed[i] = cellError(manifest, *byIndex[i], traits.error().what()));
      d.contacts[i] = std::move(traits->contacts);
      d.contactY[i] = std::move(traits->contactY);
      d.bones[i] = std::move(traits->bones);
    });
    if (auto e = firstFailure()) return *e;
    return okStatus();
  }

  // 3. The data tensor: frames x dofs x natural modes; cell blocks contiguous in linear cell order.
  Status fillTensor() {
    auto codec = DofCodec::make(ref().skeleton, manifest.representation);
    if (!codec) return codec.error();
    d.codec.emplace(std::move(*codec));
    const int dofs = d.codec->width();
    TensorDims dims = {d.frames, dofs};
    for (const NaturalMode& nm : manifest.modes) dims.push_back(static_cast<Eigen::Index>(nm.labels.size()));
    d.data = Tensor(dims);
    Eigen::VectorXd hemisphere;  // quaternions: every clip on the hemisphere of the first observed one's first frame
    for (size_t i = 0; i < cells; ++i) {
      d.cellAt.push_back(manifest.cellLabels(i));
      if (!observed[i]) {  // filled below by completion; shown on the reference's skeleton
        d.skeletons.push_back(ref().skeleton);
        continue;
      }
      const bool first = static_cast<int>(i) == firstObserved;
      auto block = d.codec->encode(d.aligned[i], first ? nullptr : &hemisphere);
      if (!block) return cellError(manifest, *byIndex[i], block.error().what());
      if (first) hemisphere = block->row(0).transpose();
      if (!block->allFinite()) return cellError(manifest, *byIndex[i], "non-finite values after alignment");
      std::copy(block->data(), block->data() + block->size(),
                d.data.data() + static_cast<Eigen::Index>(i) * d.frames * dofs);
      d.skeletons.push_back(clips[i].skeleton);
    }
    return okStatus();
  }

  // 3b. Sparse data sets: missing cells by low-rank completion, decoded as their "aligned clips".
  Status estimateMissingCells() {
    d.estimated.assign(cells, false);
    if (manifest.missingCellCount() == 0) return okStatus();
    report(0.85, "completing " + std::to_string(manifest.missingCellCount()) + " missing cells");
    ProgressFn inner;
    if (progress) inner = [this](double f, const std::string& what) { report(0.85 + 0.1 * f, what); };
    auto done = completeMissingCells(d.data, manifest, observed, manifest.completion, inner);
    if (!done) return makeError(manifest.file.string(), 0, 0, done.error().message);
    d.completion = std::move(*done);
    const int dofs = d.codec->width();
    for (size_t i = 0; i < cells; ++i) {
      if (observed[i]) continue;
      d.estimated[i] = true;
      const Eigen::Map<const Eigen::MatrixXd> block(d.data.data() + static_cast<Eigen::Index>(i) * d.frames * dofs,
                                                    d.frames, dofs);
      d.aligned[i] = d.codec->decode(block, d.fps, d.seed.data());
      d.aligned[i].name = "estimated (" + manifest.describe(d.cellAt[i]) + ")";
    }
    return okStatus();
  }

  // 4. Lossless N-mode SVD in the manifest's arrangement.
  Status decompose() {
    report(0.95, "N-mode SVD");
    if (cancelled()) return makeError("model build cancelled");
    // The frame-dof arrangement is the data tensor itself: decomposed in place, not copied.
    const bool reshape = manifest.arrangement != Arrangement::kFrameDof;
    const Tensor reshaped = reshape ? d.arranged(manifest.arrangement) : Tensor();
    const Tensor& x = reshape ? reshaped : d.data;
    HosvdOptions h;
    h.ranks = losslessRanks(x.dims());
    auto full = computeHosvd(x, h);
    if (!full) return full.error();
    d.full = std::move(*full);
    d.modeNames = manifest.arrangement == Arrangement::kData ? std::vector<std::string>{"data"}
                                                             : std::vector<std::string>{"frame", "dof"};
    for (const NaturalMode& nm : manifest.modes) d.modeNames.push_back(nm.name);
    return okStatus();
  }
};

}  // namespace

Result<MorphModel> buildMorphModel(const Manifest& manifest, const ProgressFn& progress, const CancelToken* cancel,
                                   int threads) {
  if (Status s = manifest.validate(); !s) return s.error();
  MorphModel model;
  MorphBuildRun run(manifest, progress, cancel, model.data(), threads);
  run.startModel();
  if (Status s = run.loadCells(); !s) return s.error();
  if (Status s = run.checkChannelLayouts(); !s) return s.error();
  run.takeReferenceTimeline();
  if (Status s = run.alignCells(); !s) return s.error();
  if (Status s = run.describeCells(); !s) return s.error();
  if (Status s = run.fillTensor(); !s) return s.error();
  if (Status s = run.estimateMissingCells(); !s) return s.error();
  if (Status s = run.decompose(); !s) return s.error();
  if (Status s = model.setRanks(model.fullRanks()); !s) return s.error();
  run.report(1.0, "done");
  return model;
}

}  // namespace mm
