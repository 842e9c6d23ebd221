#include "core/motion/quat_motion.h"

#include <algorithm>

#include "core/motion/rotation_batch.h"

namespace mm {

int QuatLayout::rotationIndex(int joint) const {
  const auto it = std::lower_bound(rotationJoints.begin(), rotationJoints.end(), joint);
  return it != rotationJoints.end() && *it == joint ? static_cast<int>(it - rotationJoints.begin()) : -1;
}

int QuatLayout::channelIndex(int motionColumn) const {
  const auto it = std::lower_bound(channelColumns.begin(), channelColumns.end(), motionColumn);
  return it != channelColumns.end() && *it == motionColumn ? static_cast<int>(it - channelColumns.begin()) : -1;
}

Result<QuatLayout> quatLayout(const Skeleton& skeleton) {
  QuatLayout out;
  out.motionWidth = skeleton.dofCount();
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const Joint& jt = skeleton.joints[static_cast<size_t>(j)];
    for (size_t k = 0; k < jt.channels.size(); ++k)
      if (!isRotation(jt.channels[k])) out.channelColumns.push_back(jt.firstDof + static_cast<int>(k));
    Result<RotationLayout> r = rotationLayout(skeleton, j);
    if (!r) return r.error();
    if (r->count == 0) continue;
    out.rotationJoints.push_back(j);
    out.rotations.push_back(*r);
  }
  std::sort(out.channelColumns.begin(), out.channelColumns.end());
  return out;
}

Result<QuatLayout> quatLayout(const Skeleton& skeleton, const Motion& motion) {
  Result<QuatLayout> layout = quatLayout(skeleton);
  if (!layout) return layout.error();
  if (motion.values.cols() != layout->motionWidth)
    return makeError("motion '" + motion.name + "' has " + std::to_string(motion.values.cols()) +
                     " values per frame, skeleton '" + skeleton.name + "' expects " +
                     std::to_string(layout->motionWidth));
  return layout;
}

Result<QuatMotion> toQuatMotion(const Skeleton& skeleton, const Motion& motion) {
  Result<QuatLayout> layout = quatLayout(skeleton, motion);
  if (!layout) return layout.error();
  QuatMotion q;
  q.layout = std::move(*layout);
  q.fps = motion.fps;
  q.name = motion.name;
  const int frames = motion.frameCount();
  q.values.resize(frames, q.layout.width());
  const int nc = q.layout.channelCount();
  for (int f = 0; f < frames; ++f)
    for (int c = 0; c < nc; ++c) q.values(f, c) = motion.values(f, q.layout.channelColumns[static_cast<size_t>(c)]);
  std::vector<QuatSeries> series;
  eulerToQuaternions(q.layout.rotations, motion.values.data(), motion.values.cols(), frames, series);
  for (int r = 0; r < q.layout.rotationCount(); ++r)
    for (int f = 0; f < frames; ++f) q.setQuat(f, r, series[static_cast<size_t>(r)].at(f));
  return q;
}

Motion toMotion(const QuatMotion& q, const double* seed) {
  Motion m;
  m.fps = q.fps;
  m.name = q.name;
  const int frames = q.frameCount();
  const QuatLayout& l = q.layout;
  m.values.resize(frames, l.motionWidth);
  // Every column is a channel or a rotation angle, each written once below; zeros only if some were neither.
  int written = l.channelCount();
  for (const RotationLayout& r : l.rotations) written += r.count;
  if (written != l.motionWidth) m.values.setZero();
  const int nc = l.channelCount();
  for (int f = 0; f < frames; ++f) {
    const double* from = q.values.row(f).data();
    double* to = m.values.row(f).data();
    for (int c = 0; c < nc; ++c) to[l.channelColumns[static_cast<size_t>(c)]] = from[c];
  }
  if (frames == 0) return m;
  EulerScratch scratch;
  quaternionsToEuler(l.rotations, q.values.data() + l.quatColumn(0), q.values.cols(), frames, seed, m.values.data(),
                     m.values.cols(), scratch);
  return m;
}

void alignHemispheres(QuatMotion& q) {
  for (int f = 1; f < q.frameCount(); ++f)
    for (int r = 0; r < q.layout.rotationCount(); ++r) {
      const double* a = q.values.row(f - 1).data() + q.layout.quatColumn(r);
      double* b = q.values.row(f).data() + q.layout.quatColumn(r);
      if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0.0)
        for (int k = 0; k < 4; ++k) b[k] = -b[k];
    }
}

void alignHemispheres(QuatMotion& q, int r) {
  for (int f = 1; f < q.frameCount(); ++f) {
    const double* a = q.values.row(f - 1).data() + q.layout.quatColumn(r);
    double* b = q.values.row(f).data() + q.layout.quatColumn(r);
    if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0.0)
      for (int k = 0; k < 4; ++k) b[k] = -b[k];
  }
}

}  // namespace mm
