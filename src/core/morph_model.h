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

#include "core/error.h"
#include "core/file_io.h"
#include "core/manifest.h"
#include "core/motion.h"
#include "core/progress.h"
#include "core/skeleton.h"

namespace mm {

struct ModelErrors {
  double meanDegrees = 0.0;  // the paper's E: mean absolute difference of the rotation DOFs, degrees
  double meanCm = 0.0;       // mean joint-position error, centimetres
  double maxCm = 0.0;        // largest joint-position error, centimetres
};

// How the missing cells of a sparse data set were estimated (core/morph_completion.h); empty when none were.
struct CompletionReport {
  int missingCells = 0;
  std::vector<int> ranks;   // completion ranks, frame-dof arrangement: frames, dofs, natural modes
  int iterations = 0;
  bool converged = false;
  double lastChange = 0.0;  // relative change of the imputed entries in the last round
  double residual = 0.0;    // fit on observed entries: ||P_obs(X - T)|| / ||P_obs X||
};

struct MorphModelData;  // the aligned clips, the tensor and its decomposition (morph_model.cpp)

class MorphModel {
 public:
  MorphModel();
  ~MorphModel();
  MorphModel(MorphModel&&) noexcept;
  MorphModel& operator=(MorphModel&&) noexcept;

  const Manifest& manifest() const;
  int frameCount() const;  // frames of every aligned clip (the reference's, at manifest fps)
  double fps() const;
  int cellCount() const;   // cells with their aligned clips (0 for a model loaded from a file)
  bool hasClips() const;
  const Skeleton& skeleton() const;              // the reference cell's skeleton, for synthesised clips
  const Skeleton& cellSkeleton(int cell) const;  // each cell's own skeleton
  const Motion& alignedClip(int cell) const;     // preprocessed and aligned original of a cell (estimated cells:
                                                 // the completed values decoded; they have no original)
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
