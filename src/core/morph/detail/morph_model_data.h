// Internals of MorphModel shared by morph_model.cpp (queries, truncation, synthesis) and morph_build.cpp
// (building from a manifest) and by the table and report code. Not for the GUI.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/dataset/manifest.h"
#include "core/morph/dof_codec.h"
#include "core/morph/morph_model.h"
#include "core/physics/foot_skating.h"
#include "core/tensor/hosvd.h"
#include "core/tensor/synthesis.h"
#include "core/tensor/tensor.h"

namespace mm {

struct MorphModelData {
  Manifest manifest;
  std::vector<Skeleton> skeletons;             // per cell, linear cell order (first natural mode fastest)
  std::vector<Motion> aligned;                 // per cell: preprocessed, on the reference timeline
  std::vector<std::vector<double>> warpTimes;  // per cell: the frame of its preprocessed clip at each timeline
                                               // frame (empty: estimated, or a model read from a file)
  // Per cell, what a usable synthesis needs (clip_synthesis.h), empty for estimated cells: the foot contacts of its
  // own clip carried onto the timeline through its warp (per foot point of the reference skeleton, per timeline
  // frame), each point's world height where it stood (metres), its skeleton's bones (per joint the offset, then
  // per joint the tip: 6 numbers a joint, metres), its clip's duration at the source rate (seconds; the 30 Hz
  // timeline ends up to a frame earlier). Saved in the model file from version 3.
  std::vector<ContactMask> contacts;
  std::vector<std::vector<double>> contactY;
  std::vector<std::vector<double>> bones;
  std::vector<double> cellSeconds;
  double sourceFps = 120.0;              // the rate the clips were recorded at: what synthesised clips are written at
  std::vector<std::vector<int>> cellAt;  // label index per natural mode, per cell
  int referenceCell = 0;
  int frames = 0;
  double fps = 30.0;
  std::optional<DofCodec> codec;          // built on the reference skeleton
  Tensor data;                            // frame-dof: frames x dofs x natural modes (data arrangement: reshaped)
  TuckerModel full;                       // lossless N-mode SVD of the tensor in the manifest's arrangement, or
                                          // the truncated model of decomposition (morph_decomposition.h)
  std::string decomposition;              // empty: `full` is lossless; else how it was truncated ("hooi", ...)
  std::optional<TuckerModel> truncation;  // the current truncation when below the full ranks (setRanks)
  std::vector<int> ranks;
  std::optional<Synthesizer> synthesizer;  // of `truncated`: made by the first synthesis after setRanks
  std::vector<std::string> modeNames;
  Eigen::VectorXd seed;         // the reference's first Motion row: guides decoded Euler angles
  std::vector<bool> estimated;  // per linear cell: filled by completion (empty: none)
  CompletionReport completion;

  // The current truncation: `full` itself at the full ranks (not copied: a tensor-sized copy costs a page
  // fault per 4 KB), else the leading block kept in `truncation`.
  const TuckerModel& truncated() const { return truncation ? *truncation : full; }
  int technicalModes() const { return manifest.arrangement == Arrangement::kData ? 1 : 2; }
  // The data tensor in the given arrangement (same values).
  Tensor arranged(Arrangement a) const;
};

// Errors of a model's reconstruction against the data it was built from (every observed cell).
ModelErrors modelErrors(const MorphModelData& d, const TuckerModel& model);

// True when the cell was filled by completion (no original to compare with).
bool isEstimated(const MorphModelData& d, int cell);

// Per-cell reconstruction errors (degrees, cm) for one frames x dofs block against a cell's aligned clip.
ModelErrors clipErrors(const MorphModelData& d, int cell, const Eigen::MatrixXd& values);

}  // namespace mm
