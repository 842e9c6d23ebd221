// The timing side of footplant cleanup (foot_plant.h): contact spans and their pins, the fading weights of the
// pins per frame, and the smoothing of the root's lowering. Internal to the core (mm::detail).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/physics/foot_plant.h"
#include "core/physics/foot_skating.h"

namespace mm::detail {

// A span's fade at a frame outside it: the span (index in the pins), its first or last frame, the weight.
struct PlantFade {
  int pin = -1;
  int boundary = 0;
  double weight = 0.0;
};

// Per point and frame: inside a span (its index) or not (-1); the pins' weight (1 inside, the fades' sum capped at
// 1 outside); the fades of the spans before and after (at most one each).
struct PlantFrame {
  int inside = -1;
  double weight = 0.0;
  PlantFade fades[2];
};

// The spans of every point (runs of 1 in its mask row, runs apart by at most bridgeFrames frames joined), pinned
// at the mean x and z of `origins` (frames x 3 joints, jointOrigins) over their contact frames and at
// heights[point]; pointJoints[point] is the point's joint. By point, then by frame.
std::vector<FootPin> findPlantSpans(const ContactMask& contacts, const Eigen::MatrixXd& origins,
                                    const std::vector<int>& pointJoints, const std::vector<double>& heights,
                                    int bridgeFrames);

// The weight of a span at `distance` frames outside it (0 inside): a raised cosine from 1 down to 0 at
// fadeFrames + 1 frames away.
double plantFadeWeight(int distance, int fadeFrames);

// The foot is rigid, so the means of its ankle and its ball over their spans are not in general a foot length
// apart: each pin of the ball point whose span overlaps a span of the ankle point (the one it overlaps most) moves
// horizontally onto the circle, at its own height, where the foot with the ankle on that pin puts the ball
// (`footLength` away). Else the ball would reach its pin only once the heel lifts, and slide by the mismatch then.
void plantFitBallPins(int anklePoint, int ballPoint, double footLength, std::vector<FootPin>& pins);

// The PlantFrame of every point and frame from the spans.
std::vector<std::vector<PlantFrame>> plantFrames(const std::vector<FootPin>& pins, int points, int frames,
                                                 int fadeFrames);

// The correction of a point (joint `joint`) at frame f, its positions being `origins` (jointOrigins) moved down by
// `lowering` (per frame, metres; empty: none): inside a span, the pin minus the position; outside, each fading
// span's pin minus the position at that span's boundary frame, by weight (averaged when the weights sum above 1).
// So the point follows its own trajectory shifted by a fading offset, which meets the pin at the span's ends.
Eigen::Vector3d plantCorrection(const PlantFrame& at, const std::vector<FootPin>& pins, const Eigen::MatrixXd& origins,
                                int joint, const std::vector<double>& lowering, int f);

// How much a foot's ankle target is held by its ball (foot_plant.h), per frame, before the ball's weight: 1 where
// the ball is inside a span, 0 where only the ankle is, and in between (neither inside) a raised-cosine ramp in time
// from the value before to the value after (the nearer one's alone at the clip's ends; 1 with no span at all). So
// the ankle passes from its own pin to the sphere about a pinned ball over the frames between the two spans.
// `ankle` is empty for a foot without an ankle point.
std::vector<double> plantBallHold(const std::vector<PlantFrame>& ankle, const std::vector<PlantFrame>& ball);

// A per-frame lowering made smooth and never below the input: a running maximum over +-radius frames, then a
// normalised raised-cosine window of the same radius (each output is a weighted mean of maxima of windows that all
// contain its own frame, so it is at least the input there; kept so against rounding).
std::vector<double> smoothPlantLowering(const std::vector<double>& required, int radius);

}  // namespace mm::detail
