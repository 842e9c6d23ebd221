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

// ASF/AMC reading (tests/core/real_clips_test.cpp, asf_test.cpp).
inline constexpr double kMinStandingHeight = 1.4;        // metres: rest-pose height of a real adult skeleton
inline constexpr double kMaxStandingHeight = 2.1;
inline constexpr double kFootFloorMetres = 0.05;         // lowest foot point of a walking clip vs the floor y = 0
inline constexpr double kStyledFootFloorMetres = 0.09;   // the same for the stylised walks of CMU subject 131
inline constexpr double kAsfRoundTripMetres = 1e-9;      // joint positions through writeAsf -> parseAsf
inline constexpr double kAsfRoundTripRotation = 1e-12;   // axis matrices (entries) through writeAsf -> parseAsf

}  // namespace mm::test
