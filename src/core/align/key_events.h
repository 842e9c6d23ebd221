// Key events of a clip, to measure how well an alignment lines up the moments that matter: after a good time
// warp, the frame where a hand is highest (or a foot lands) is the same frame in every aligned cell.
//
// Events, found on the clip's own frames (Y up, metres, the clip's fps):
//   "<part> gets high" / "<part> leaves high" (and low): the first and last frame of the run of frames whose
//       height is within kEventPlateauShare of its range from the largest (smallest) height, unless the run
//       starts at the clip's first frame or ends at its last (a hand arriving at a shelf and leaving it), and
//       "<part> fastest": the frame of the largest speed (central differences, one-sided at the ends), whose run
//       within kEventPeakShare of the range is at most kEventPeakSpan of the clip; of the segment tip of each end
//       effector the skeleton has: left hand, right hand, left foot, right foot, head (ASF names lhand, rhand,
//       lfoot, rfoot, head; BVH LeftHand, RightHand, LeftFoot, RightFoot, Head). Only pronounced extremes are
//       events: the signal's range over the clip is at least kEventHeightRange (heights) or kEventSpeedRange
//       (speeds), and the frames near the extreme form one run (gaps of at most kEventPeakGap frames), so a flat
//       or repeated extreme has no event. Ties: the first frame.
//   "<foot point> contact start", "<foot point> contact end": the first frame a foot point (foot_skating.h) comes
//       into contact after being off the floor, and the last frame it is in contact before leaving it; none when
//       the point never lifts off or never lands.
// The spread of an event over cells is the standard deviation (over the cells that have it, divided by their
// count, not count - 1) of its frame as a fraction of each cell's timeline, frame / (frames - 1), and in frames
// of a timeline of `timelineFrames` frames.
#pragma once

#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm {

inline constexpr double kEventHeightRange = 0.05;   // metres
inline constexpr double kEventSpeedRange = 0.3;     // metres per second
inline constexpr double kEventPeakShare = 0.05;     // of the range: a speed peak
inline constexpr double kEventPlateauShare = 0.25;  // of the range: how near its extreme a height counts
inline constexpr double kEventPeakSpan = 1.0 / 3;   // of the clip's frames
inline constexpr int kEventPeakGap = 2;             // frames

struct KeyEvent {
  std::string name;  // e.g. "right hand highest", "left ankle contact start"
  int frame = 0;     // on the clip's own timeline
};

// Errors: fewer than 3 frames, a non-positive fps, or no end effector found.
Result<std::vector<KeyEvent>> findKeyEvents(const Skeleton& skeleton, const Motion& motion);

struct EventSpread {
  std::string name;
  int cells = 0;  // cells that have the event
  double meanFraction = 0.0;
  double fraction = 0.0;  // standard deviation of frame / (frames - 1)
  double frames = 0.0;    // the same in frames of the timeline: fraction * (timelineFrames - 1)
};

// The spread of each event that every cell has (in the first cell's order); cells with fewer than 2 frames count
// as not having any. `frameCounts[c]` is the length of cell c's timeline.
std::vector<EventSpread> eventSpread(const std::vector<std::vector<KeyEvent>>& perCell,
                                     const std::vector<int>& frameCounts, int timelineFrames);

}  // namespace mm
