// The rotation conversions and maps of rotations.h over many frames of one joint at once, a lane group of 2, 4 or
// 8 frames per step (SSE2, AVX2, AVX-512; motion/detail/rotation_kernels.h), with exactly the results of the
// one-frame functions. The hot loops of the preprocessing
// (toQuatMotion, the Lee-Shin filter) use them.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "core/motion/rotations.h"

namespace mm {

// A std::vector element type allocator that leaves new doubles uninitialised (resize does not zero them): for
// buffers whose every entry is written before it is read.
template <class T>
struct UninitializedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
};
using ScratchDoubles = std::vector<double, UninitializedAllocator<double>>;

// One joint's quaternions over frames, one row per component in one buffer: c(0)[f] = w, c(1) x, c(2) y, c(3) z.
struct QuatSeries {
  ScratchDoubles values;  // 4 x size()
  int frames = 0;

  int size() const { return frames; }
  // Contents are unspecified afterwards: callers write every frame.
  void resize(int n) {
    frames = n;
    values.resize(4 * static_cast<size_t>(n));
  }
  double* c(int i) { return values.data() + static_cast<size_t>(i) * static_cast<size_t>(frames); }
  const double* c(int i) const { return values.data() + static_cast<size_t>(i) * static_cast<size_t>(frames); }
  Eigen::Quaterniond at(int f) const { return Eigen::Quaterniond(c(0)[f], c(1)[f], c(2)[f], c(3)[f]); }
  void set(int f, const Eigen::Quaterniond& q) { c(0)[f] = q.w(), c(1)[f] = q.x(), c(2)[f] = q.y(), c(3)[f] = q.z(); }
};

// Three arrays of rotation vectors (x, y, z components).
using VectorSeries = std::array<std::vector<double>, 3>;

// series[r][f] = eulerToQuaternion(layouts[r], values + f * stride) for f in [0, n), each sign then flipped
// where needed so that series[r][f] . series[r][f - 1] >= 0 (as toQuatMotion does). The frames are taken in
// chunks, so that each row is read from memory once for all joints rather than once per joint.
void eulerToQuaternions(const std::vector<RotationLayout>& layouts, const double* values, std::ptrdiff_t stride, int n,
                        std::vector<QuatSeries>& series);

// One joint's q[f] = eulerToQuaternion(layout, values + f * stride) for f in [0, n), with the signs as they come
// (not aligned over time): for the Lee-Shin filter, whose displacements take the shorter arc anyway.
void eulerToQuaternionsAsIs(const RotationLayout& layout, const double* values, std::ptrdiff_t stride, int n,
                            QuatSeries& q);

// omega[f] = logMap(q[f].conjugate() * q[f + 1]) for f in [0, q.size() - 1).
void displacementLogs(const QuatSeries& q, VectorSeries& omega);

// The Lee-Shin step at frames[i], i in [0, frames.size()): out[i] = (q[frames[i]] * expMap(v)).normalized() with
// v = 0.0 + b[0] omega[taps[0][i]] + b[1] omega[taps[1][i]] + ... (added in that order, per component).
void applyTapDisplacements(const QuatSeries& q, const std::vector<int>& frames, const VectorSeries& omega,
                           const std::vector<double>& b, const std::vector<std::vector<int>>& taps, QuatSeries& out);

// Working memory of quaternionsToEuler, kept between calls. The joints are split by dof count: each 3-dof joint has
// one lane (its first candidate triple, threeDofCandidates; the second follows from it), each angle of a 1- or
// 2-dof joint one lane (fewDofAngles). A block of kEulerBlock frames at a time: the candidates of every joint with
// frames in lanes, into `staging` (one column of kEulerBlock frames per value; the quaternions likewise in
// `quats`), transposed into `block` (one row per frame of columns() values: 3 x threeWidth, then fewWidth), then
// frame by frame the choice with joints in lanes (prev and out in the same layout). Not held candidates are NaN,
// so that the choice sends them to the one-frame path.
inline constexpr int kEulerBlock = 8;  // frames per block
struct EulerScratch {
  std::vector<int> three;                  // layout index of each 3-dof joint, in lane order
  std::vector<int> few;                    // layout index of each 1- or 2-dof joint
  std::vector<int> fewLane;                // its first angle lane (then one per dof)
  std::vector<int> laneJoint;              // layout index of each lane of `fix` (-1: padding)
  std::vector<std::pair<int, int>> pairs;  // (index in prev / out, column of a frame row) of every angle
  int threeWidth = 0;                      // 3-dof lanes, a multiple of 4
  int fewWidth = 0;                        // few-dof angle lanes, a multiple of 4 (3 threeWidth + fewWidth of 8)
  ScratchDoubles quats;                    // 4 x layouts x kEulerBlock: a block's quaternions, frames in lanes
  ScratchDoubles staging;                  // columns() x kEulerBlock
  ScratchDoubles block;                    // kEulerBlock x columns()
  ScratchDoubles state;  // prev, out, fix, then per 3-dof lane all bits set where its outer axis is its inner one

  int columns() const { return 3 * threeWidth + fewWidth; }
};

// For every joint r and f in [0, n): quaternionToEuler(layouts[r], q, previous, values + f * stride) with q the
// quaternion (w x y z) at quats + f * quatStride + 4 r, and previous the row before (values + (f - 1) * stride) or,
// for f = 0, `seed` (may be nullptr). Writes only the rotation columns. The frames are read once, in blocks.
void quaternionsToEuler(const std::vector<RotationLayout>& layouts, const double* quats, std::ptrdiff_t quatStride,
                        int n, const double* seed, double* values, std::ptrdiff_t stride, EulerScratch& scratch);
// The plain twin of quaternionsToEuler: quaternionToEuler for every joint of every frame, in order. The same
// values (rotation_batch_test); what the scalar build (MODEMORPH_SIMD=OFF) runs.
void quaternionsToEulerFrames(const std::vector<RotationLayout>& layouts, const double* quats,
                              std::ptrdiff_t quatStride, int n, const double* seed, double* values,
                              std::ptrdiff_t stride);

}  // namespace mm
