#include "core/physics/detail/body_batch.h"

#include <Eigen/Geometry>

#include "core/physics/detail/body_lanes.h"
#include "core/simd/config.h"

namespace mm::detail {

namespace {

// Calls add(x) for every number planKey lists, in its order.
template <class Add>
void forEachKeyValue(const BodyModel& body, const Skeleton& skeleton, Add&& add) {
  add(static_cast<double>(skeleton.convention == EulerConvention::kFirstInnermost));
  add(static_cast<double>(skeleton.joints.size()));
  for (const Joint& j : skeleton.joints) {
    add(j.parent), add(j.firstDof), add(static_cast<double>(j.channels.size()));
    for (Channel c : j.channels) add(static_cast<double>(c));
    for (int i = 0; i < 3; ++i) add(j.offset[i]), add(j.tip[i]);
    for (int i = 0; i < 9; ++i) add(j.axis.data()[i]), add(j.rest.data()[i]);
  }
  add(static_cast<double>(body.segments.size()));
  for (const BodySegment& g : body.segments)
    for (const PosePoint& p : {g.origin, g.end}) add(p.a), add(p.b), add(p.aTip), add(p.bTip);
  for (const BodySegment& g : body.segments) add(g.rotationJoint), add(g.comFraction);
}

}  // namespace

std::vector<double> planKey(const BodyModel& body, const Skeleton& skeleton) {
  std::vector<double> key;
  forEachKeyValue(body, skeleton, [&](double x) { key.push_back(x); });
  return key;
}

bool BodyBatchPlan::matches(const BodyModel& body, const Skeleton& skeleton) const {
  size_t i = 0;
  bool same = true;
  forEachKeyValue(body, skeleton, [&](double x) { same = same && i < key.size() && key[i++] == x; });
  return same && i == key.size();
}

const BodyBatchPlan& planFor(const BodyModel& body, const Skeleton& skeleton, std::unique_ptr<BodyBatchPlan>& local) {
  if (body.batchPlan && body.batchPlan->matches(body, skeleton)) return *body.batchPlan;
  local = std::make_unique<BodyBatchPlan>(body, skeleton);
  return *local;
}

BodyBatchPlan::BodyBatchPlan(const BodyModel& body, const Skeleton& skeleton) : key(planKey(body, skeleton)) {
  joints.reserve(skeleton.joints.size());
  for (const Joint& j : skeleton.joints) {
    BatchJoint b;
    b.parent = j.parent;
    b.plan = planJoint(skeleton, j);
    if (b.plan.rotations < 0) batched = false;
    const Eigen::Matrix3d toParent =
        j.parent >= 0 ? Eigen::Matrix3d(skeleton.joints[static_cast<size_t>(j.parent)].axis.transpose())
                      : Eigen::Matrix3d::Identity();
    b.fromParent = toParent * b.plan.restAxis;
    b.offset = toParent * j.offset;
    b.translation = toParent * j.axis;
    b.parentDir = Eigen::Vector3d::Zero();
    if (j.parent >= 0) {
      b.parentDir = toParent * unitOrZero(skeleton.joints[static_cast<size_t>(j.parent)].tip);
      b.parentLengthColumn = joints[static_cast<size_t>(j.parent)].plan.lengthColumn;
    }
    b.axisT = j.axis.transpose();
    b.tip = b.axisT * j.tip;
    b.tipDir = b.axisT * unitOrZero(j.tip);
    for (int c : b.plan.translationColumn) b.translated = b.translated || c >= 0;
    joints.push_back(b);
  }
  auto point = [](const PosePoint& p) { return BatchPoint{p.a, p.b, p.aTip, p.bTip}; };
  std::vector<char> needed(joints.size(), 0);
  auto need = [&](int j) {
    for (; j >= 0 && !needed[static_cast<size_t>(j)]; j = joints[static_cast<size_t>(j)].parent)
      needed[static_cast<size_t>(j)] = 1;
  };
  if (!joints.empty()) need(0);  // the heading
  for (const BodySegment& s : body.segments) {
    segments.push_back({point(s.origin), point(s.end), s.rotationJoint, s.comFraction});
    for (int j : {s.origin.a, s.origin.b, s.end.a, s.end.b, s.rotationJoint}) need(j);
  }
  for (size_t j = 0; j < joints.size(); ++j)
    if (needed[j]) posed.push_back(static_cast<int>(j));
}

namespace {

constexpr int kLastGroup = 8;  // frames: the widest lanes; a clip's last frames are one such group (see bodyFrames)

// The widest lane loops this build and CPU have (AVX-512, else SSE2); without kSimd (MODEMORPH_SIMD=OFF) the
// loops' plain instances over double, one frame at a time. All give the same bits (body_batch_test).
const WideBody& laneBody() {
  static const WideBody chosen = [] {
    if constexpr (!kSimd)
      return WideBody{&bodyBlocks<double>, &omegaBlocks<double>, &convolveBlocks<double>, &momentumBlocks<double>};
#if defined(MODEMORPH_SIMD_WIDE)
    WideBody wide{};
    if (__builtin_cpu_supports("avx512f") && avx512Body(wide)) return wide;
#endif
    return WideBody{&bodyBlocks<Lanes>, &omegaBlocks<Lanes>, &convolveBlocks<Lanes>, &momentumBlocks<Lanes>};
  }();
  return chosen;
}

Eigen::Matrix3d rotationAt(const double* rotations, int frames, int s, int f) {
  Eigen::Matrix3d r;
  const double* col = rotations + 9 * static_cast<std::ptrdiff_t>(s) * frames + f;
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) r(i, c) = col[(3 * i + c) * static_cast<std::ptrdiff_t>(frames)];
  return r;
}

}  // namespace

void bodyFrames(const BodyBatchPlan& plan, const double* values, std::ptrdiff_t stride, int from, int to,
                const BodyColumns& out, double* scratch) {
  const WideBody& wide = laneBody();
  const int f = wide.body(plan, values, stride, from, to, out, scratch);
  // The last frames again in one group ending at `to` (each frame's values do not depend on its group).
  if (f < to && to - from >= kLastGroup) wide.body(plan, values, stride, to - kLastGroup, to, out, scratch);
  else bodyBlocks<double>(plan, values, stride, f, to, out, scratch);
}

void omegaAt(const double* rotations, int frames, int s, double fps, double* omega, int f) {
  const int a = f == 0 ? 0 : f - 1;
  const int b = f == frames - 1 ? frames - 1 : f + 1;
  const double rate = 1.0 / ((b - a) * (1.0 / fps));
  const Eigen::AngleAxisd aa(
      Eigen::Matrix3d(rotationAt(rotations, frames, s, b) * rotationAt(rotations, frames, s, a).transpose()));
  const Eigen::Vector3d w = aa.axis() * aa.angle() * rate;
  for (int k = 0; k < 3; ++k) omega[(3 * static_cast<std::ptrdiff_t>(s) + k) * frames + f] = w[k];
}

void angularVelocityFrames(const double* rotations, int frames, int segments, double fps, double* omega) {
  if (frames < 2) {
    for (std::ptrdiff_t i = 0; i < 3 * static_cast<std::ptrdiff_t>(segments) * frames; ++i) omega[i] = 0.0;
    return;
  }
  // The two ends one-sided, one frame at a time by the same arithmetic.
  const double endRate = 1.0 / (1.0 / fps);  // 1 / ((b - a) dt), as omegaAt
  for (int s = 0; s < segments; ++s) omegaGroup<double>(rotations, frames, s, fps, omega, 0, 0, 1, endRate);
  const WideBody& wide = laneBody();
  int f = wide.omega(rotations, frames, segments, fps, omega, 1);
  if (f < frames - 1 && frames - 2 >= kLastGroup)
    f = wide.omega(rotations, frames, segments, fps, omega, frames - 1 - kLastGroup);
  f = omegaBlocks<double>(rotations, frames, segments, fps, omega, f);
  for (int s = 0; s < segments; ++s) omegaGroup<double>(rotations, frames, s, fps, omega, f, 1, 0, endRate);
}

void convolve(const double* in, double* out, int from, int to, const double* w, int window) {
  const WideBody& wide = laneBody();
  int i = wide.convolve(in, out, from, to, w, window);
  if (i < to && to - from >= kLastGroup) i = wide.convolve(in, out, to - kLastGroup, to, w, window);
  convolveBlocks<double>(in, out, i, to, w, window);
}

void segmentMomentum(const SegmentColumns& c) {
  const int n = static_cast<int>(c.frames);
  const WideBody& wide = laneBody();
  momentumBlocks<double>(c, wide.momentum(c, 0, n), n);  // (no overlapping last group: it adds to `body`)
}

}  // namespace mm::detail
