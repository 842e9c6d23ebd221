// Foot skating: how fast a foot slides over the floor while it should be planted. Animators reject clips whose
// feet slide, so synthesised blends are measured against the originals they come from.
//
// Contact points, per foot of an ASF skeleton (CMU and HDM05 name them alike; BVH names accepted too):
//   ankle = origin of `lfoot` / `rfoot` (LeftFoot, RightFoot), ball = origin of `ltoes` / `rtoes` (LeftToeBase,
//   RightToeBase): the ends of the foot segment, one of which carries the weight in every stance phase.
// Per point and frame, from the joint positions (metres, Y up) and central differences at the clip's fps
// (one-sided at the ends):
//   height     = y - floor, where the point's floor level is its lowest y over the clip (so a set whose floor is
//                not exactly at y = 0, as CMU subject 131's, and the ankle's offset above the sole both cancel);
//   contact    = height <= contactHeightMetres AND |vertical speed| <= contactVerticalSpeed;
//   slide      = for every two consecutive contact frames, the horizontal distance between them times fps, in
//                cm/s (a touch-down or lift-off frame, whose neighbour is in the air, adds no sample; at 30 Hz a
//                central-difference speed there would count the swing).
// Per point: contact frame count, and the mean, 95th percentile (nearest rank: the ceil(0.95 n)-th smallest) and
// max of its slide samples; per clip the same pooled over all points' samples.
// The thresholds were chosen on real clips at 30 Hz (tests/core/physics/foot_skating_test.cpp): with 4 cm the ball of a
// walking foot in mid-swing (toe clearance 1-3 cm, vertical speed near 0 at its lowest) counts as planted, so the
// height threshold is 2 cm and the vertical one 5 cm/s.
// A perfectly planted foot gives 0; a foot dragged along the floor at v gives v.
#pragma once

#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm {

inline constexpr double kContactHeightMetres = 0.02;         // 2 cm above the point's floor level
inline constexpr double kContactVerticalSpeedMetres = 0.05;  // 5 cm/s up or down

struct FootSkatingOptions {
  double contactHeightMetres = kContactHeightMetres;
  double contactVerticalSpeed = kContactVerticalSpeedMetres;  // metres per second
};

struct SlideStats {
  int samples = 0;          // pairs of consecutive contact frames
  double meanCmPerS = 0.0;  // 0 when there is no sample
  double p95CmPerS = 0.0;
  double maxCmPerS = 0.0;
};

struct FootPointSkating {
  std::string point;         // "left ankle", "left ball", "right ankle", "right ball"
  std::string joint;         // the skeleton's joint whose origin it is
  double floorMetres = 0.0;  // the point's lowest y over the clip
  int contactFrames = 0;
  SlideStats slide;
};

struct FootSkating {
  int frames = 0;
  std::vector<FootPointSkating> points;  // the points the skeleton has, in the order above
  int contactFrames = 0;                 // summed over the points
  SlideStats pooled;                     // every point's samples together
};

// Per foot point (in FootSkating::points order) and frame: 1 in contact, 0 not.
using ContactMask = std::vector<std::vector<unsigned char>>;

// The foot points a skeleton has, in the order above, each with the joint whose origin it is.
struct FootPoint {
  const char* name;  // "left ankle", ...
  int joint;
};
std::vector<FootPoint> footPoints(const Skeleton& skeleton);

// Errors: no foot joint found, fewer than 2 frames, a non-positive fps, negative thresholds.
// `contactSpeeds` (optional) receives per point the horizontal speeds of its slide samples (m/s), so that several
// clips can be pooled exactly (slideStats of the concatenation); `contacts` (optional) the detected contact frames.
Result<FootSkating> measureFootSkating(const Skeleton& skeleton, const Motion& motion,
                                       const FootSkatingOptions& options = {},
                                       std::vector<std::vector<double>>* contactSpeeds = nullptr,
                                       ContactMask* contacts = nullptr);

// The same statistics at contact frames given from elsewhere (e.g. where the clips a blend comes from have their
// feet planted: a blended foot that should stand but floats or slides is then caught). Errors also when the mask
// does not have one row per foot point and one entry per frame.
Result<FootSkating> measureFootSlideAt(const Skeleton& skeleton, const Motion& motion, const ContactMask& contacts,
                                       std::vector<std::vector<double>>* contactSpeeds = nullptr);

// Slide statistics of a list of speeds in m/s (reported in cm/s): mean, nearest-rank p95, max.
SlideStats slideStats(std::vector<double> speedsMetresPerSecond);

}  // namespace mm
