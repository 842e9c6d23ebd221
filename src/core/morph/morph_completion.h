// Missing cells of a sparse data set (core/dataset/manifest.h: cells not listed or `missing = true`), filled by
// low-rank tensor completion (core/tensor/tensor_completion.h) on the frame-dof data tensor frames x dofs x natural
// modes, whose cells are contiguous frames x dofs blocks in linear cell order (first natural mode fastest).
//
// First guess of a missing cell: the mean of the observed cells with the same label of the first natural mode
// (the same actor), or, when that actor has no observed cell, the mean of all observed cells.
//
// Default ranks (defaultCompletionRanks): every mode keeps full rank except the last natural mode (the
// repetitions), which keeps one component. Completion needs some rank deficit in the natural modes (with every mode
// at full rank the reconstruction reproduces any fill, so nothing is learnt). Takes of one actor and style have no
// order that means anything across actors (take 2 of bd and take 2 of bk are unrelated), so the repetition mode
// has no low-rank structure beyond their common motion: at rank 1 every cell is a scaled copy of its actor+style
// motion, X(a, s, r) = v_r M(a, s), and a missing take is estimated from that common motion. Measured on HDM05
// reach (docs/results/sparse.md), dropping one component of every mode of three or more labels instead (4 x 2 x 3)
// was more than twice as bad as averaging the actor's other takes, rank 1 in the repetitions about as good.
// The default was chosen after that measurement, on the same data. Whole actor+style groups missing need a rank
// deficit in the actor or style mode too (e.g. ranks 4,2,1); see the study.
#pragma once

#include <vector>

#include "core/base/error.h"
#include "core/base/progress.h"
#include "core/dataset/manifest.h"
#include "core/morph/morph_model.h"
#include "core/tensor/tensor.h"

namespace mm {

// `frameDofDims`: frames, dofs, then one dim per natural mode.
std::vector<int> defaultCompletionRanks(const TensorDims& frameDofDims);
// The settings' ranks resolved to one per mode of the frame-dof tensor (natural-only lists get full technical
// ranks; every rank is clamped to its mode's size). Empty settings: the default.
Result<std::vector<int>> resolveCompletionRanks(const CompletionSettings& settings, const TensorDims& frameDofDims);

// Overwrites every missing cell block of `data` with its first guess (see above). `observed`: per linear cell.
void fillMissingCells(Tensor& data, const Manifest& manifest, const std::vector<bool>& observed);

// First guess, then completion; `data` is changed in place (observed blocks unchanged). With no missing cell it
// returns an empty report without touching `data`.
Result<CompletionReport> completeMissingCells(Tensor& data, const Manifest& manifest, const std::vector<bool>& observed,
                                              const CompletionSettings& settings, const ProgressFn& progress = {});

}  // namespace mm
