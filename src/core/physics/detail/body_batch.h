// Forward kinematics and the body segments of many frames at once (several frames per instruction), for the
// physics features: what center_of_mass.h's bodyTrajectories and angular_momentum.h's angular velocities compute
// frame by frame, within rounding (tested against poseTrack). Internal to the core (mm::detail).
//
// A plan is made once per clip from the skeleton and the body model. The kernels (body_lanes.h) then take N frames
// at a time: the rotation (as W, below), origin and tip of every joint a segment needs into a scratch block
// (joint-major, N values per coordinate), then each segment's centre and its rotation joint's world rotation into
// the columns of BodyTrajectories (frames contiguous). Angular velocities, the angular momentum and the
// Savitzky-Golay windows come from those columns the same way. The AVX-512 instances are in
// body_batch_avx512.cpp.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

#include "core/motion/kinematics_plan.h"
#include "core/physics/anthropometry.h"
#include "core/physics/center_of_mass.h"

namespace mm::detail {

// A joint's pose is kept as W = R C (its world rotation R times its axis C) and its origin and tip, so that no
// product by C^T is made per frame except for the segments' rotations: with the parent's W_p = R_p C_p,
//   W = W_p (C_p^T rest C) M,   origin = origin_p + W_p C_p^T local,   tip = origin + W C^T tip_local,
// where local = offset + C t + parentDir l_p. The constant products are made once (`fromParent` etc.).
struct BatchJoint {
  int parent = -1;
  JointPlan plan;
  Eigen::Matrix3d fromParent;   // C_p^T rest C (the root: rest C)
  Eigen::Vector3d offset;       // C_p^T offset (the root: offset)
  Eigen::Matrix3d translation;  // C_p^T C (the root: C), for translation channels
  Eigen::Vector3d parentDir;    // C_p^T unit(parent's tip): a parent's `l` moves this joint along it
  Eigen::Vector3d tip, tipDir;  // C^T tip and C^T unit(tip) (for `l`)
  Eigen::Matrix3d axisT;        // C^T: R = W C^T
  int parentLengthColumn = -1;  // the parent's `l` channel, or -1
  bool translated = false;      // has translation channels
};

struct BatchPoint {  // PosePoint in the scratch block
  int a = 0, b = -1;
  bool aTip = false, bTip = false;
};

struct BatchSegment {
  BatchPoint origin, end;
  int rotationJoint = 0;
  double comFraction = 0.0;
};

struct BodyBatchPlan {
  std::vector<BatchJoint> joints;
  std::vector<int> posed;  // the joints the segments need (and their ancestors), in order: the others are skipped
  std::vector<BatchSegment> segments;
  bool batched = true;      // false when a joint has more rotation channels than JointPlan holds (then poseTrack)
  std::vector<double> key;  // what the plan was made from (planKey)

  BodyBatchPlan(const BodyModel& body, const Skeleton& skeleton);
  // Whether the plan is the one `body` and `skeleton` would make (their key equals `key`).
  bool matches(const BodyModel& body, const Skeleton& skeleton) const;
};

// What a plan is made from, as numbers: every joint's parent, channels, offset, tip, axis and rest, the Euler
// convention, and every segment's landmarks, rotation joint and CoM fraction.
std::vector<double> planKey(const BodyModel& body, const Skeleton& skeleton);

// body.batchPlan when it matches the skeleton, else a plan made into `local`.
const BodyBatchPlan& planFor(const BodyModel& body, const Skeleton& skeleton, std::unique_ptr<BodyBatchPlan>& local);

// Where the kernels write: columns with frames contiguous.
struct BodyColumns {
  double* centers = nullptr;    // frames x (3 * segments), column-major
  double* rotations = nullptr;  // frames x (9 * segments), column-major, column 9 s + 3 r + c = R(r, c)
  double* heading = nullptr;    // raw heading atan2(f.x, f.z) per frame (not unwrapped)
  double* forward = nullptr;    // f.x^2 + f.z^2 per frame (the heading is kept where it is tiny)
  std::ptrdiff_t frames = 0;    // column length
};

inline constexpr int kJointScratch = 15;  // doubles per joint per frame: W = R C (row-major), origin, tip

// The frames [from, to) of `values` (row-major, `stride` values a row) into `out`; `scratch` holds
// joints * kJointScratch * 8 doubles.
void bodyFrames(const BodyBatchPlan& plan, const double* values, std::ptrdiff_t stride, int from, int to,
                const BodyColumns& out, double* scratch);

// Raw angular velocities w(f) = log(R(f+1) R(f-1)^T) / (2 dt) (one-sided at the ends) of every segment from the
// rotation columns: `omega` is frames x (3 * segments), column-major.
void angularVelocityFrames(const double* rotations, int frames, int segments, double fps, double* omega);

// Frame f of segment s of angularVelocityFrames, one at a time (Eigen's AngleAxis).
void omegaAt(const double* rotations, int frames, int s, double fps, double* omega, int f);

// out[i] = sum_k w[k] in[i - window / 2 + k] for i in [from, to) (the inputs read must exist): the centred
// windows of a filter (derivative.cpp).
void convolve(const double* in, double* out, int from, int to, const double* w, int window);

// One segment's columns for the angular momentum (angular_momentum.cpp), frames contiguous.
struct SegmentColumns {
  const double* rotation;     // nine columns, R(r, c) at 3 r + c
  const double* omega;        // three
  const double* centre;       // three
  const double* velocity;     // three
  const double* com;          // three: the body's
  const double* comVelocity;  // three
  double* out;                // three: L_i
  double* body;               // three: L, L_i added
  double inertia[9];          // J = A diag(I) A^T, row-major
  double mass;
  std::ptrdiff_t frames;
};
void segmentMomentum(const SegmentColumns& columns);

// The same through the lane widths of this CPU, chosen once (AVX-512, else SSE2).
struct WideBody {
  int (*body)(const BodyBatchPlan&, const double*, std::ptrdiff_t, int, int, const BodyColumns&, double*);
  int (*omega)(const double*, int, int, double, double*, int);
  int (*convolve)(const double*, double*, int, int, const double*, int);
  int (*momentum)(const SegmentColumns&, int, int);
};
bool avx512Body(WideBody& out);

}  // namespace mm::detail
