// DTW with a slope limit: a path may take at most `maxRun` consecutive steps in the same non-diagonal direction,
// so a stretch of one clip is never matched with a single frame of the other for long (no stall, no jump).
//
// The steps stay (1,0), (0,1) and (1,1) (isValidPath holds for every path), but a run of (1,0) steps, or of (0,1)
// steps, longer than maxRun is not allowed; runs in the two directions may follow each other. The local slope of
// the path then lies between 1/(maxRun+1) and maxRun+1 over any stretch that ends in a diagonal step. This is the
// slope constraint of Sakoe and Chiba (1978) in its "at most k off-diagonal moves in a row" form, solved with one
// accumulated cost per cell and per state (diagonal, k vertical run lengths, k horizontal run lengths).
// Two sequences whose lengths differ by more than that factor have no such path inside the tube: an Error.
#pragma once

#include "core/align/imdtw.h"

namespace mm {

inline constexpr int kMaxSlopeRun = 100;  // states per cell stay below 256 (one byte each for backtracking)

// maxRun >= 1; maxRun = 1 is the symmetric P = 1 pattern (slopes 1/2 .. 2).
Result<DtwResult> slopeLimitedTubeDtw(const FeatureMatrix& a, const FeatureMatrix& b, const Tube& tube, int maxRun);

// Exact DTW (every cell) with the slope limit; maxRun = 0 is exactDtw.
Result<DtwResult> slopeLimitedDtw(const FeatureMatrix& a, const FeatureMatrix& b, int maxRun);

}  // namespace mm
