// The clips of the lane tests (rotation and body batches): the real clip when the mocap data is there, else a
// generated one, so that those tests never skip. The generated clip is asfLikeSkeleton with the joints' channel
// orders cycled through the six Tait-Bryan orders and some joints cut to one or two DOFs, at 120 Hz, 361 frames
// (not a whole number of lane groups), its angles sums of sines with some joints swinging past +-90 degrees on the
// middle axis (near gimbal lock) and some turning through whole turns (the angles wrap).
#pragma once

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/io/clip_io.h"
#include "support/asf_like_skeleton.h"
#include "support/real_clip.h"
#include "support/test_data.h"

namespace mm::test {

inline Clip generatedLaneClip(int frames = 361, double fps = 120.0) {
  using C = Channel;
  const std::vector<std::vector<Channel>> orders = {{C::kRx, C::kRy, C::kRz},
                                                    {C::kRx, C::kRz, C::kRy},
                                                    {C::kRy, C::kRx, C::kRz},
                                                    {C::kRy, C::kRz, C::kRx},
                                                    {C::kRz, C::kRx, C::kRy},
                                                    {C::kRz, C::kRy, C::kRx},
                                                    {C::kRx},
                                                    {C::kRz, C::kRx},
                                                    {C::kRy, C::kRz}};
  Clip clip;
  Skeleton& s = clip.skeleton;
  s = asfLikeSkeleton();
  for (size_t j = 1; j < s.joints.size(); ++j) s.joints[j].channels = orders[j % orders.size()];
  s.assignDofIndices();
  Motion& m = clip.motion;
  m.fps = fps;
  m.name = "generated lane clip";
  m.values.resize(frames, s.dofCount());
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    double* r = m.values.row(f).data();
    r[0] = 0.9 * t, r[1] = 0.95 + 0.03 * std::sin(6.0 * t), r[2] = 0.25 * std::sin(1.1 * t);  // metres
    r[3] = 0.1 * std::sin(2.3 * t), r[4] = 0.4 + 1.5 * t, r[5] = 0.08 * std::cos(3.1 * t);    // radians
    for (int k = 6; k < s.dofCount(); ++k) {
      double a = 0.5 * std::sin(1.9 * t + 0.7 * k) + 0.25 * std::cos(5.3 * t + k);
      if (k % 7 == 1) a = 1.6 * std::sin(2.2 * t + k);                    // past +-90 degrees
      if (k % 11 == 3) a = 2.0 * std::numbers::pi * (0.8 * t) - 0.3 * k;  // whole turns: wraps
      r[k] = a;
    }
  }
  return clip;
}

// `rel` from the data root when the data is there, else the generated clip.
inline Clip laneClip(const std::string& rel) { return dataAvailable() ? loadRealClip(rel) : generatedLaneClip(); }

}  // namespace mm::test
