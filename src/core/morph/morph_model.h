// The multi-mode model of one data set (paper sections 2.2-2.4 and 4.5): the aligned clips of every cell, the
// data tensor built from them, its N-mode SVD, truncation, reconstruction and synthesis.
//
// Tensor layout: technical modes first, then the natural modes in manifest order:
//   Arrangement::kData      -> (frames*dofs) x actor x style x repetition
//   Arrangement::kFrameDof  -> frames x dofs x actor x style x repetition
// DOF values: Euler -> the skeleton's channel values, angles in degrees, translations in centimetres;
// Quaternion -> per rotating joint the 4 components of the quaternion of M scaled by 360/pi (a small
// rotation of one degree changes them by about one), plus the root translation in centimetres.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/base/file_io.h"
#include "core/base/progress.h"
#include "core/dataset/manifest.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"
#include "core/tensor/hosvd.h"
#include "core/tensor/tensor.h"

namespace mm {

struct ModelErrors {
  // The paper's E: the mean absolute difference of the rotation DOFs, degrees, each difference first wrapped to
  // [-180, 180] (an angle and the same angle a turn away are the same rotation, and a decoded Euler angle may land
  // on either).
  double meanDegrees = 0.0;
  double meanDegreesUnwrapped = 0.0;  // the same without the wrap: the paper's formula as written, degrees
  double meanCm = 0.0;                // mean joint-position error, centimetres
  double maxCm = 0.0;                 // largest joint-position error, centimetres

  // Adds e's means divided by n (the mean over n cells, one call per cell) and keeps the larger maximum.
  void addMeanOf(const ModelErrors& e, int n) {
    meanDegrees += e.meanDegrees / n;
    meanDegreesUnwrapped += e.meanDegreesUnwrapped / n;
    meanCm += e.meanCm / n;
    maxCm = maxCm > e.maxCm ? maxCm : e.maxCm;
  }
};

// How the missing cells of a sparse data set were estimated (core/morph/morph_completion.h); empty when none were.
struct CompletionReport {
  int missingCells = 0;
  std::vector<int> ranks;  // completion ranks, frame-dof arrangement: frames, dofs, natural modes
  int iterations = 0;
  bool converged = false;
  double lastChange = 0.0;  // relative change of the imputed entries in the last round
  double residual = 0.0;    // fit on observed entries: ||P_obs(X - T)|| / ||P_obs X||
};

struct MorphModelData;  // the aligned clips, the tensor and its decomposition (morph/detail/morph_model_data.h)

class MorphModel {
 public:
  MorphModel();
  ~MorphModel();
  MorphModel(MorphModel&&) noexcept;
  MorphModel& operator=(MorphModel&&) noexcept;

  const Manifest& manifest() const;
  int frameCount() const;  // frames of every aligned clip (the reference's, at manifest fps)
  double fps() const;
  double sourceFps() const;  // the rate the clips were recorded at (synthesised clips are written at it)
  int cellCount() const;     // cells with their aligned clips (0 for a model loaded from a file)
  bool hasClips() const;
  const Skeleton& skeleton() const;              // the reference cell's skeleton, for synthesised clips
  const Skeleton& cellSkeleton(int cell) const;  // each cell's own skeleton
  const Motion& alignedClip(int cell) const;     // preprocessed and aligned original of a cell (estimated cells:
                                                 // the completed values decoded; they have no original)
  // How a cell was time-warped: per timeline frame, the (fractional) frame of its preprocessed clip shown there.
  // Empty for estimated cells and for a model read from a file (the file keeps the aligned data, not the warps).
  const std::vector<double>& cellWarpTimes(int cell) const;
  // Sparse data sets (morph_completion.cpp): cells the manifest left empty, filled by tensor completion. Known
  // for loaded models too (saved in the model file); errors() counts only the other cells.
  bool cellEstimated(int cell) const;
  int estimatedCellCount() const;
  const CompletionReport& completion() const;  // not saved in the model file except the estimated flags

  // All modes, technical first: names ("data" or "frame", "dof", then the natural modes) and full ranks.
  std::vector<std::string> modeNames() const;
  std::vector<int> fullRanks() const;
  int firstNaturalMode() const;  // 1 for kData, 2 for kFrameDof

  // Truncation: keeps the leading `ranks` components of each mode (clamped to the full ranks).
  Status setRanks(const std::vector<int>& ranks);
  const std::vector<int>& ranks() const;
  size_t storedNumbers() const;  // core + all factor matrices of the current truncation

  // Synthesis: one weight vector per natural mode (size = its label count). Weights summing to one interpolate;
  // anything else extrapolates. Quaternion models renormalise each joint. Returns a clip on skeleton().
  Result<Motion> synthesize(const std::vector<Eigen::VectorXd>& weights) const;
  // Reconstruction of one cell from the current truncation (one-hot weights).
  Motion reconstructCell(int cell) const;
  // Errors of the current truncation over all observed (not estimated) cells.
  ModelErrors errors() const;

  // What the studies (studies/: error tables, decomposition and hold-out studies) measure the model with, from
  // outside. Models built from a manifest only (a loaded model has no tensor and no clips).
  const Tensor& dataTensor() const;            // frames x dofs x natural modes (frame-dof, whatever the arrangement)
  Tensor arrangedTensor(Arrangement a) const;  // the same values in arrangement a
  int dofCount() const;                        // values per frame in the tensor (the DOF codec's width)
  int referenceCell() const;                   // linear index of the manifest's reference cell
  const std::vector<int>& cellLabels(int cell) const;  // label index per natural mode of a cell
  // The decomposition the model was built with: lossless N-mode SVD, or the manifest's truncated decomposition.
  const TuckerModel& decomposition() const;
  // Errors of any decomposition of the data tensor (in any arrangement) over every observed cell.
  ModelErrors errorsOf(const TuckerModel& model) const;
  // Errors of one frames x dofs block of tensor values taken as the given cell's clip.
  ModelErrors cellErrors(int cell, const Eigen::MatrixXd& values) const;

  // The internals, for the morph/ folder and the tests (morph/detail/morph_model_data.h).
  MorphModelData& data();
  const MorphModelData& data() const;

  // The model file (.mmm): the lossless decomposition, the mode labels, the reference skeleton and the settings
  // needed to synthesise; not the aligned clips (a loaded model has cellCount() == 0 and no errors()).
  Status save(const std::filesystem::path& path, const WriteOptions& options = {}) const;
  static Result<MorphModel> load(const std::filesystem::path& path);

 private:
  std::unique_ptr<MorphModelData> d_;
};

// Builds everything from a manifest: load, preprocess, resample, align to the reference, tensor, HOSVD.
// Cells are loaded, preprocessed and aligned on `threads` threads (0: one per hardware thread); the model is the
// same bit for bit for any count. `progress` is called from those threads, one call at a time, with fractions
// that never decrease; `cancel` is polled before each clip.
Result<MorphModel> buildMorphModel(const Manifest& manifest, const ProgressFn& progress = {},
                                   const CancelToken* cancel = nullptr, int threads = 0);

}  // namespace mm
