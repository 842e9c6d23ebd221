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

// --- time warping (dtw, imdtw, warp) ---
inline constexpr double kDtwZeroCost = 1e-9;        // DTW cost of a sequence against itself
inline constexpr double kDtwWarpFrames = 2.0;       // recovered path vs the known time warp, frames
inline constexpr double kImdtwRelativeCost = 0.01;  // IMDTW path cost vs exact DTW, relative
inline constexpr double kWarpDegrees = 1e-6;        // Euler -> rotation -> Euler, slerp against a reference

// Physics features (anthropometry, derivatives, angular momentum, flight).
inline constexpr double kFilterExact = 1e-9;        // Savitzky-Golay on a polynomial of its degree
inline constexpr double kPhysicsInvariance = 1e-9;  // local features of a clip turned about Y and moved
inline constexpr double kSpinRelative = 1e-4;       // spinning body: L vs I w (SG velocity of a circle)
inline constexpr double kBatchPoseMetres =
    1e-12;  // body_batch trajectories vs per-frame poses (m, rotation entries, rad)
inline constexpr double kBatchOmegaRelative = 1e-9;  // batch angular velocities / filters vs Eigen, |d| / (1 + |ref|)

// Tensor model (tensor, hosvd, hooi, pca, synthesis)
inline constexpr double kTensorProduct = 1e-12;  // mode products / folds against naive loops, relative
inline constexpr double kSubspace = 1e-9;        // recovered factor subspaces of an exactly low-rank tensor
inline constexpr double kProjectedError = 1e-7;  // sqrt(1 - |G|^2/|X|^2): cancellation limits it to sqrt(eps)
inline constexpr double kHooiFitSlack = 1e-12;   // HOOI fit may not drop by more than round-off per sweep
inline constexpr double kSynthesisCell = 1e-12;  // one-hot synthesis vs the reconstructed cell, relative
// ASF/AMC reading (tests/core/real_clips_test.cpp, asf_test.cpp).
inline constexpr double kMinStandingHeight = 1.4;  // metres: rest-pose height of a real adult skeleton
inline constexpr double kMaxStandingHeight = 2.1;
inline constexpr double kFootFloorMetres = 0.05;        // lowest foot point of a walking clip vs the floor y = 0
inline constexpr double kStyledFootFloorMetres = 0.09;  // the same for the stylised walks of CMU subject 131
inline constexpr double kAsfRoundTripMetres = 1e-9;     // joint positions through writeAsf -> parseAsf
inline constexpr double kAsfRoundTripRotation = 1e-12;  // axis matrices (entries) through writeAsf -> parseAsf

// Renderer (golden images, OSMesa + llvmpipe): a pixel differs when a channel moves by more than the threshold;
// an image matches when at most this share of its pixels differ (llvmpipe is bit-identical run to run; this
// absorbs a few anti-aliased edge pixels across Mesa builds).
inline constexpr int kGoldenChannelThreshold = 24;          // of 255
inline constexpr double kGoldenDifferingShare = 0.002;      // 0.2 % of the pixels
inline constexpr double kFlightFootClearanceMetres = 0.05;  // lowest foot tip mid-flight of a hop vs standing
inline constexpr int kBlendOrderChannel = 2;                // translucent scenes in either order: per-channel match

// BVH (bvh_cross_format_test.cpp): cmu 16_15 AMC vs its MotionBuilder BVH conversion, which filtered the rotation
// curves (see the test's comment for what was measured). Centimetres, over 29 joints x 471 frames.
inline constexpr double kCrossFormatRootCm = 0.01;   // root position: the BVH prints 3 decimals of a cm
inline constexpr double kCrossFormatMeanCm = 0.3;    // measured 0.124
inline constexpr double kCrossFormatP99Cm = 1.5;     // measured 0.86
inline constexpr double kCrossFormatMedianCm = 0.3;  // per joint; measured at most 0.21
// --- interactive app (gui) ---
inline constexpr double kDrawnPoseCm = 1e-6;  // drawn synthetic pose vs FK of synthesize(), centimetres
inline constexpr int kGoldenChannel = 24;     // app screenshot vs golden: per-channel difference counted
inline constexpr double kGoldenShare = 0.01;  // ... and at most 1 % of the pixels may differ
// --- app input events ---
inline constexpr double kCameraDegrees = 1e-3;  // scripted orbit vs the expected yaw and pitch (float camera)
inline constexpr double kCameraMetres = 1e-4;   // scripted pan, zoom and follow vs the expected target/distance
// --- decompositions and foot skating ---
inline constexpr double kSavedModelCm = 1e-6;           // synthesis of a truncated model before and after save/load
inline constexpr double kPlantedFootCmPerS = 1e-6;      // a synthetic planted foot slides at 0 cm/s
inline constexpr double kKnownSlideCmPerS = 1e-6;       // a synthetic foot sliding at a known constant speed
inline constexpr double kRealPlantedMeanCmPerS = 15.0;  // real standing/walking clips: mean contact slide below this
inline constexpr double kRealPlantedP95CmPerS = 40.0;   // ... and its 95th percentile below this

// --- sparse data sets (tensor completion, holdout study) ---
inline constexpr double kCompletionRecovery = 1e-6;  // hidden cells of an exactly low-rank tensor, relative
// Hidden takes of rotateArms 3x1x3 (sparse_model_test): completion (default ranks) measured 7.04 degrees mean E
// against 6.95 for averaging the actor's other takes, 1.3 % worse; it may not be more than 5 % worse.
inline constexpr double kHoldoutBaselineSlack = 1.05;

// --- build speed: work removed from the model build ---
inline constexpr double kRebranchRadians = 1e-9;  // Euler branch chosen in the channels vs the quaternion round trip

}  // namespace mm::test
