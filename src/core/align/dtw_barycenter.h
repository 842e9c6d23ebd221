// A template sequence averaged from many takes: DTW barycenter averaging (Petitjean, Ketterlin and Gancarski 2011,
// "A global averaging method for dynamic time warping"), for the paper's distance 1 - <F1(i), F2(j)> over unit
// window features (feature_distance.h).
//
// Start: the medoid (the take whose plain DTW costs to all others sum least), resampled linearly to `frames` rows and
// renormalised. Each round aligns every take to the template (template first, take second) and replaces each
// template row by the normalised sum of the take rows matched with it. For this distance that is the best row for
// the given paths (the unit vector maximising the sum of inner products), so the total path cost never rises;
// the rounds stop when it falls by less than `tolerance` (relative) or after `maxIterations`. The paths returned
// are those against the final template.
#pragma once

#include <functional>
#include <vector>

#include "core/align/dtw.h"
#include "core/base/error.h"

namespace mm {

// A warping path of a take (second) against the template (first); the aligner the caller chose (IMDTW, exact,
// slope-limited).
using AlignFunction = std::function<Result<WarpPath>(const FeatureMatrix& templ, const FeatureMatrix& take)>;

struct BarycenterOptions {
  int frames = 0;           // template rows; 0 = the mean length of the takes
  int maxIterations = 10;   // rounds of align + average
  double tolerance = 1e-2;  // stop when the mean path cost falls by less than this share
  int threads = 1;          // takes aligned in parallel (the result does not depend on the count)
};

struct Barycenter {
  FeatureMatrix mean;            // frames x dims, unit rows
  std::vector<WarpPath> paths;   // per take: template (i) against the take (j)
  std::vector<double> meanCost;  // mean path cost per take, for the start and after each accepted round
  int medoid = 0;                // the take the template started from
};

// Errors: no take, takes of other dimensions or with fewer than 2 frames, the aligner's errors.
Result<Barycenter> dtwBarycenter(const std::vector<FeatureMatrix>& takes, const AlignFunction& align,
                                 const BarycenterOptions& options = {});

// A sequence resampled linearly to `frames` rows (row r at r (n-1)/(frames-1)), rows renormalised.
FeatureMatrix resampleFeatures(const FeatureMatrix& f, int frames);

}  // namespace mm
