// A data set for one motion class: the natural modes and their labels, which clip fills each cell, the
// reference clip, the representation and arrangement of the data tensor, the frame rate, the alignment and the
// preprocessing. Parsed from TOML by app/shared/manifest_toml.h; built into a model by buildMorphModel
// (core/morph/morph_model.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/base/error.h"

namespace mm {

enum class Representation { kEuler, kQuaternion };
enum class Arrangement { kData, kFrameDof };  // one data mode (frames*dofs) or frame and DOF modes
enum class AlignmentMethod { kDtw, kLinear, kNone };
// The timeline DTW warps onto (AlignmentOptions::reference).
enum class AlignmentReference { kTake, kStyle, kMean };

struct NaturalMode {
  std::string name;                 // "actor", "style", "repetition", or any other
  std::vector<std::string> labels;  // at least one
};

struct ManifestCell {
  std::vector<int> at;             // one label index per natural mode
  std::filesystem::path motion;    // AMC or BVH, relative to the data root unless absolute
  std::filesystem::path skeleton;  // ASF (empty for BVH)
  int line = 0;                    // where the cell was declared (for messages)
  bool missing = false;            // declared empty (`missing = true`): no clip, estimated by completion
};

// Low-rank completion of missing cells (core/tensor/tensor_completion.h, core/morph/morph_completion.h).
struct CompletionSettings {
  // Ranks of the completion's Tucker model: one per natural mode (the technical frame and DOF modes keep full
  // rank), or frames, dofs and then one per natural mode. Empty: defaultCompletionRanks().
  std::vector<int> ranks;
  double tolerance = 1e-5;  // stop when the relative change of the imputed entries falls below this
  int maxIterations = 500;  // ... or after this many fill-decompose-refill rounds
  bool center = false;      // decompose the deviations from the mean visible cell (the mean is kept exactly;
                            // the reported residual is then relative to the deviations)
};

struct AlignmentOptions {
  AlignmentMethod method = AlignmentMethod::kDtw;
  std::string features = "com_acc,feet_acc:2,hands_acc";
  std::string algorithm = "imdtw";  // "exact" or "imdtw"
  int radius = 8;                   // IMDTW tube radius, frames at each level
  int window = 4;                   // frames summed into a window feature
  bool centreWindow = false;        // the window around each frame, not after it (align/feature_distance.h)
  int smooth = 0;                   // warp times averaged over 2 smooth + 1 frames (align/warp.h smoothWarpTimes)
  // DTW's timeline. kTake: every clip onto the manifest's reference take (the paper). kStyle: the takes of each
  // style (the natural mode named "style"; all cells when there is none) onto that style's take with the
  // reference's other labels (its first observed take when that cell is empty). kMean: the takes of each style
  // onto a template averaged from all of them (align/dtw_barycenter.h). With kStyle and kMean each style's timeline
  // is then stretched linearly onto the reference's frame count: styles are different motions, and a warp across
  // them matches a hand that rises in one with a hand that falls in the other.
  AlignmentReference reference = AlignmentReference::kTake;
  int maxRun = 0;  // slope limit (align/slope_dtw.h): at most this many path steps in a row off the diagonal; 0 none
  // Method kNone with clips of other lengths: frame k of every clip at frame k of the reference's timeline, a
  // shorter clip holding its last pose, a longer one cut (the alignment study's "no alignment"); else an error.
  bool holdEnds = false;
};

// The largest AlignmentOptions::maxRun (align/slope_dtw.h kMaxSlopeRun).
inline constexpr int kMaxAlignmentRun = 100;

struct PreprocessSettings {
  bool filter = true;     // Lee-Shin orientation smoothing
  int filterWidth = 5;    // mask width in frames (at the source rate)
  bool normalize = true;  // root to the origin, facing one direction
};

struct Manifest {
  std::string name;
  std::string description;
  std::filesystem::path file;      // where it was read from ("" when built in code)
  std::filesystem::path dataRoot;  // relative cell paths resolve here
  std::vector<NaturalMode> modes;
  std::vector<ManifestCell> cells;
  std::vector<int> reference;  // label index per mode of the reference cell
  Representation representation = Representation::kEuler;
  Arrangement arrangement = Arrangement::kFrameDof;
  double fps = 30.0;
  double sourceFps = 120.0;  // AMC files carry no rate
  double bodyMass = 75.0;
  AlignmentOptions alignment;
  PreprocessSettings preprocess;
  CompletionSettings completion;  // used only when some cells are missing

  // Number of cells the natural modes span (product of label counts).
  size_t cellCount() const;
  // Linear index of a cell (mode 0 fastest), or -1 when out of range.
  long linearIndex(const std::vector<int>& at) const;
  // "actor=bd, style=grabHighR, repetition=1".
  std::string describe(const std::vector<int>& at) const;
  std::filesystem::path resolve(const std::filesystem::path& p) const;
  // Per linear cell: true when a clip fills it (cells not listed, or listed with `missing = true`, are missing).
  std::vector<bool> observedCells() const;
  size_t missingCellCount() const;
  // Label indices of a linear cell index (inverse of linearIndex).
  std::vector<int> cellLabels(size_t linear) const;
  // Checks labels, cells (none filled twice, every clip named), the reference (must be observed), that every label
  // of every mode has at least one observed cell, option ranges.
  Status validate() const;
};

const char* toString(Representation r);
const char* toString(Arrangement a);
const char* toString(AlignmentMethod m);
const char* toString(AlignmentReference r);  // "take", "style", "mean"

// Refuse manifests that ask for more than the machine can hold.
inline constexpr size_t kMaxManifestCells = 4096;

}  // namespace mm
