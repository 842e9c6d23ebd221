// The orientation filter of Lee and Shin 2002 ("General construction of time-domain filters for orientation
// data", IEEE TVCG 8(2)), the paper's preprocessing step a.
//
// Construction. A linear smoothing mask a_{-K..K} (symmetric, sum 1) filters vectors as
//   F(x_i) = sum_j a_j x_{i+j} = x_i + sum_{m=-K}^{K-1} b_m (x_{i+m+1} - x_{i+m}),
//   b_m = sum_{j>m} a_j (m >= 0),   b_m = -sum_{j<=m} a_j (m < 0).
// Lee and Shin replace the differences by the log map of successive displacements of unit quaternions:
//   omega_i = log(q_i^-1 q_{i+1}),   H(q_i) = q_i exp( sum_{m=-K}^{K-1} b_m omega_{i+m} ),
// so H is the linear mask for small angles, its output is a unit quaternion by construction, and it is
// coordinate-invariant. A constant rotation (omega = 0) and a constant angular velocity (all omega equal;
// sum_m b_m = sum_j j a_j = 0 for a symmetric mask) pass unchanged.
//
// Masks: binomial of odd width W = 2K+1, a_j = C(2K, K+j) / 4^K (W = 5: (1 4 6 4 1)/16); or a sampled
// Gaussian with standard deviation sigma frames truncated at K = ceil(3 sigma), renormalised to sum 1.
//
// Ends: the displacements are continued by odd reflection about each end, omega_{-1-m} = omega_m and
// omega_{n-1+m} = omega_{n-2-m} (for vectors: x_{-m} = 2 x_0 - x_m). A constant-velocity motion then stays
// unchanged up to the ends, and with a symmetric mask the first and last frames are kept exactly: the filter
// cannot drift the clip's ends (the price: the end frames themselves are not smoothed).
//
// Non-rotation channels (root translation, other translations, `l`) are filtered linearly with the same mask
// and the same end handling. `iterations` > 1 applies the filter repeatedly.
#pragma once

#include <vector>

#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/motion/quat_motion.h"
#include "core/motion/rotation_batch.h"
#include "core/motion/skeleton.h"

namespace mm {

enum class MaskKind { kBinomial, kGaussian };

struct LeeShinOptions {
  MaskKind mask = MaskKind::kBinomial;
  int width = 5;       // binomial: odd number of taps, >= 1 (1 = no smoothing)
  double sigma = 1.0;  // Gaussian: standard deviation in frames, > 0
  int iterations = 1;  // >= 1
};

// The mask a_{-K..K} (size 2K+1). Fails for an even or non-positive width, sigma <= 0, iterations < 1.
Result<std::vector<double>> smoothingMask(const LeeShinOptions& options);

// The b_m, m = -K..K-1 (size 2K), of a mask of size 2K+1.
std::vector<double> displacementWeights(const std::vector<double>& mask);

// Filters every joint's quaternion sequence and every non-rotation channel in place.
Status filterLeeShin(QuatMotion& clip, const LeeShinOptions& options);

// resample(filterLeeShin(clip), fps) computed without filtering the frames the resampling skips: every
// displacement is still taken (the mask needs them all), but the filtered pose (exp map, product, renormalisation)
// only at the source frames the output reads. Gives the same values (for an integer rate ratio such as 120 -> 30,
// bit for bit: every output frame is a copied source frame). With iterations > 1 it filters everything first.
Result<QuatMotion> filterLeeShinResampled(QuatMotion clip, const LeeShinOptions& options, double fps);

// The same from channel values: each joint's quaternions are made from the Motion's angles (as toQuatMotion
// makes them, so the result is the same bit for bit), and the clip at its own rate is never held as
// quaternions. The fast path of preprocess.
Result<QuatMotion> filterLeeShinResampled(const Skeleton& skeleton, const Motion& motion, const LeeShinOptions& options,
                                          double fps);

namespace detail {
// Index into the displacement sequence 0..count-1 after odd reflection about both ends.
inline int reflectDisplacement(int m, int count) {
  while (m < 0 || m >= count) m = m < 0 ? -1 - m : 2 * count - 1 - m;
  return m;
}

// taps[t][i]: the displacement that tap t of a mask of 2k displacement weights reads for frame frames[i].
std::vector<std::vector<int>> tapIndices(const std::vector<int>& frames, int k, int count);

}  // namespace detail

// Motion -> QuatMotion -> filter -> Motion (angles continued from the input's first frame).
Result<Motion> filterLeeShin(const Skeleton& skeleton, const Motion& motion, const LeeShinOptions& options);

}  // namespace mm
