// A built MorphModel truncated by a chosen decomposition method (decomposition.h) instead of the leading block of
// its lossless HOSVD, e.g. `modemorph build --method hooi --ranks ...`.
//
// How it is stored: the truncated model REPLACES the lossless one (MorphModelData::full), so fullRanks() become the
// given ranks, storedNumbers() counts its core and factors, and MorphModel::save writes exactly that Tucker model
// (the model file's rank fields are the truncated ranks) plus the metadata line `decomposition=<method>`. A loaded
// file synthesises like any other; it can be truncated further by setRanks (leading columns and core block; for
// HOOI factors this is no longer an optimal truncation), never enlarged.
#pragma once

#include <vector>

#include "core/morph/morph_model.h"
#include "core/tensor/decomposition.h"

namespace mm {

// Needs the model's data tensor (a model built from its manifest, still lossless). `ranks` one per mode, technical
// first, each within 1..fullRanks()[n]. Errors name the problem (wrong count, out of range, a loaded or already
// truncated model); the model is unchanged on error.
Status applyDecomposition(MorphModel& model, const std::vector<int>& ranks, const DecompositionOptions& options,
                          HooiReport* report = nullptr);

// Parses "20,40,5,2,4" (the CLI's --ranks); errors on anything but positive integers separated by commas.
Result<std::vector<int>> parseRankList(const std::string& text);

}  // namespace mm
