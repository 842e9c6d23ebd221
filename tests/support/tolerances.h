// Named tolerances for every test. Poses are compared in centimetres and degrees.
#pragma once

namespace mm::test {

inline constexpr double kExact = 1e-12;             // algebraic identities in double precision
inline constexpr double kRoundTripDegrees = 1e-6;   // AMC write -> read, per value
inline constexpr double kRoundTripMetres = 1e-9;    // translations through a writer
inline constexpr double kBvhPositionMetres = 1e-4;  // BVH written from AMC and read back: 0.1 mm
inline constexpr double kEulerPoseMetres = 1e-6;    // Euler -> quaternion -> Euler, joint positions
inline constexpr double kCrossFormatMetres = 0.01;  // the same trial from two sources (AMC vs BVH file): 1 cm
inline constexpr double kReconstruction = 1e-9;     // a full-rank model reproduces its input


// Tensor model (tensor, hosvd, hooi, pca, synthesis)
inline constexpr double kTensorProduct = 1e-12;    // mode products / folds against naive loops, relative
inline constexpr double kSubspace = 1e-9;          // recovered factor subspaces of an exactly low-rank tensor
inline constexpr double kProjectedError = 1e-7;   // sqrt(1 - |G|^2/|X|^2): cancellation limits it to sqrt(eps)
inline constexpr double kHooiFitSlack = 1e-12;     // HOOI fit may not drop by more than round-off per sweep
inline constexpr double kSynthesisCell = 1e-12;    // one-hot synthesis vs the reconstructed cell, relative

}  // namespace mm::test
