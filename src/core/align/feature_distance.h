// The paper's distance measure (section 3.2): frame features f(i) -> window features F(i) -> D = 1 - <F1, F2>.
//
// combineFeatures puts the raw feature blocks of two clips side by side. Each block is normalised over both
// clips together so that the two clips are scaled alike and blocks of different units become comparable:
// per dimension the mean over all frames of both clips is subtracted, then the block is divided by its global
// standard deviation (the root mean square over all its centred values of both clips) and multiplied by its
// weight. A block that is constant over both clips becomes zero (it cannot tell frames apart).
// windowFeatures turns f into F(i) = s / |s|, s = f(i) + ... + f(i + window - 1) (truncated at the last frame;
// a zero sum stays zero, so its distance to anything is 1).
#pragma once

#include <vector>

#include "core/align/dtw.h"
#include "core/align/feature_set.h"

namespace mm {

struct FeaturePair {
  FeatureMatrix a;  // frames of clip A x total dims
  FeatureMatrix b;  // frames of clip B x total dims
};

// Blocks of A and B must have the same names, order and dims (as FeatureExtractor::extract gives them).
Result<FeaturePair> combineFeatures(const std::vector<FeatureBlock>& a, const std::vector<FeatureBlock>& b);
// The same for any number of clips, each block normalised over all of them together (a common feature space for
// a template averaged from many takes, dtw_barycenter.h).
Result<std::vector<FeatureMatrix>> combineFeatureSets(const std::vector<std::vector<FeatureBlock>>& clips);

// Window features; window >= 1 (window 1 = unit-length frame features). Forward (the paper): F(i) sums
// f(i) .. f(i + window - 1). Centred: F(i) sums f(i - (window - 1) / 2) .. f(i + window / 2), so F(i) describes
// the motion around frame i; a forward window describes the motion a little after it, by an amount that grows
// with the clip's speed, which biases DTW between takes played at other speeds by about
// (window - 1) / 2 * (1 - speed ratio) frames (tests/core/morph/known_warp_test.cpp measures it).
FeatureMatrix windowFeatures(const FeatureMatrix& f, int window, bool centred = false);

// Rows scaled to unit length (zero rows stay zero).
void normaliseRows(FeatureMatrix& f);

struct DtwFeatureOptions {
  FeatureSet features;
  int window = 4;  // frames summed into F(i)
};

// Extract -> combine -> window for two clips: the inputs of exactDtw / imdtw.
Result<FeaturePair> dtwFeatures(const FeatureExtractor& extractor, const DtwFeatureOptions& options,
                                const Skeleton& skeletonA, const Motion& a, const Skeleton& skeletonB, const Motion& b);

}  // namespace mm
