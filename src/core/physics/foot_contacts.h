// Foot contacts as a footplant cleanup needs them: when each foot point (foot_skating.h: ankle and ball of each
// foot) rests on the floor, detected with hysteresis and a minimum span so that a contact does not flicker.
//
// Per point, height = y - the point's lowest y over the clip, vertical speed by central differences. A contact
// starts at a frame whose height is at most enterHeight and whose vertical speed is at most enterSpeed, and lasts
// while the height stays at most exitHeight and the speed at most exitSpeed (exit >= enter: the hysteresis).
// Runs shorter than minSpanSeconds are dropped, then gaps shorter than maxGapSeconds between two runs are filled.
// contactHeight[p] is the point's mean height above its floor level over its contact frames (0 without any), and
// floor[p] its floor level (world y, metres), so a cleanup can pin the point where the source stood.
#pragma once

#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"
#include "core/physics/foot_skating.h"

namespace mm {

struct FootContactOptions {
  double enterHeightMetres = kContactHeightMetres;       // 2 cm: as foot_skating's detector
  double exitHeightMetres = 2.0 * kContactHeightMetres;  // 4 cm
  double enterSpeed = kContactVerticalSpeedMetres;       // 5 cm/s vertical
  double exitSpeed = 3.0 * kContactVerticalSpeedMetres;  // 15 cm/s
  double minSpanSeconds = 0.1;                           // 3 frames at 30 Hz, 12 at 120 Hz
  double maxGapSeconds = 0.05;                           // a frame at 30 Hz
};

struct FootContacts {
  std::vector<std::string> points;    // the skeleton's foot points (foot_skating.h order)
  std::vector<int> joints;            // the joint of each
  ContactMask mask;                   // per point, per frame
  std::vector<double> floor;          // per point: lowest y over the clip, metres
  std::vector<double> contactHeight;  // per point: mean height above `floor` over its contact frames, metres
};

// Errors: no foot joint, fewer than 2 frames, a non-positive fps, thresholds that are negative or exit < enter.
Result<FootContacts> detectFootContacts(const Skeleton& skeleton, const Motion& motion,
                                        const FootContactOptions& options = {});

// A mask cleaned in place: runs of 1 shorter than minSpan frames dropped, then gaps of 0 of at most maxGap frames
// between two runs filled.
void cleanContactRuns(std::vector<unsigned char>& mask, int minSpan, int maxGap);

}  // namespace mm
