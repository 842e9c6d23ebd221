// Step 2 of buildMorphModel (morph_build.cpp): where each cell's preprocessed clip is read on the reference's
// timeline, by the manifest's [alignment] (dataset/manifest.h AlignmentOptions): per cell and per timeline frame,
// a fractional frame of the cell's clip. The build samples the clips at these times (align/warp.h sampleMotion).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/align/dtw.h"
#include "core/base/error.h"
#include "core/dataset/manifest.h"
#include "core/io/clip_io.h"

namespace mm::detail {

// "<manifest file>:<line>: cell (actor=bd, ...): what".
Error cellError(const Manifest& m, const ManifestCell& c, const std::string& what);

struct AlignmentInputs {
  const Manifest& manifest;
  const std::vector<Clip>& clips;                 // per linear cell, loaded and preprocessed (observed cells)
  const std::vector<const ManifestCell*>& cells;  // per linear cell; null for a missing one
  int referenceCell = 0;
  int workers = 1;
  std::function<void(double, const std::string&)> report;  // progress of this step, 0..1; may be empty
  std::function<bool()> cancelled;                         // may be empty
};

// Per linear cell (empty for missing cells) the reference timeline's frames as fractional frames of the cell's
// clip, non-decreasing, each in [0, frames - 1]. Errors name the first failing cell in linear order.
Result<std::vector<std::vector<double>>> alignmentTimes(const AlignmentInputs& in);

// The path of `other` against `reference` (reference first) by the options' algorithm and slope limit. A slope
// limit that no path inside the search can meet (lengths differing by more than the limit allows) falls back to
// unconstrained steps rather than failing the build.
Result<WarpPath> alignmentPath(const AlignmentOptions& options, const FeatureMatrix& reference,
                               const FeatureMatrix& other);

// Times over a template of templateFrames frames, stretched linearly onto `frames` timeline frames.
std::vector<double> stretchTimes(const std::vector<double>& times, int frames);

}  // namespace mm::detail
