// Scenes of a clip for screenshots (the `render` command, golden images): one figure at a frame, with optional
// onion skin, joint trails and foot-contact markers, and a camera framed on the clip.
#pragma once

#include <vector>

#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"
#include "render/scene.h"

namespace mm::render {

// A clip's flight phases (core/physics/flight.h: CoM acceleration close to gravity) and its centre of mass per frame,
// computed once per clip (core/physics/physics_features.h) and then looked up per frame.
struct FlightTrack {
  std::vector<int> flags;      // 1 on flight frames
  std::vector<glm::vec3> com;  // world, metres
  int phases = 0;
  bool inFlight(int frame) const {
    return frame >= 0 && frame < static_cast<int>(flags.size()) && flags[static_cast<size_t>(frame)] != 0;
  }
};
// Errors as computePhysicsFeatures: a skeleton without the CMU/HDM05 bone names, a bad motion.
Result<FlightTrack> flightTrack(const Skeleton& skeleton, const Motion& motion);

struct ClipSceneOptions {
  glm::vec3 colour = kRed;
  glm::vec3 offset{0.0f};
  int onion = 0;                          // past and future ghosts on each side
  int onionStep = 12;                     // frames between ghosts
  std::vector<int> trailJoints;           // joints whose path is drawn over the trail window
  int trailFrames = 120;                  // trail window: frames before (and after) the current one
  bool contacts = false;                  // green discs under feet that touch the floor
  const FlightTrack* flight = nullptr;    // when set: a violet ring on the floor under the CoM on flight frames
  const FlightTrack* comTrail = nullptr;  // when set: the centre of mass's path over the trail window (orange)
};

// The centre of mass's path over frames [first, last] every `step` frames, from a track (flightTrack()).
Trail comTrail(const FlightTrack& track, int first, int last, int step, glm::vec3 colour);

// Appends the figure of `frame` and its extras to `scene` (the camera is not touched).
void addClipFrame(Scene& scene, const Skeleton& skeleton, const Motion& motion, int frame,
                  const ClipSceneOptions& options);

// Foot contacts at `frame`: every foot or toe segment end (joint names containing "foot" or "toe") lower than
// `heightMetres` above the floor and slower than `speed` m/s horizontally gets a marker.
void addFootContacts(Scene& scene, const Skeleton& skeleton, const Motion& motion, int frame, glm::vec3 offset,
                     double heightMetres = 0.06, double speed = 0.6);

// On a flight frame of `track`: a violet ring on the floor under the centre of mass (else nothing).
void addFlightMarker(Scene& scene, const FlightTrack& track, int frame, glm::vec3 offset);

// Frames the camera (keeping yaw and pitch) on the figure's poses over frames [first, last] (sampled), so a
// fixed camera holds the whole range; aspect = width / height.
void frameClip(Scene& scene, const Skeleton& skeleton, const Motion& motion, int first, int last, float aspect);

// The heading the figure faces at `frame`, as a camera yaw in degrees that looks at its front (from the hips:
// lfemur/rfemur, LeftUpLeg/RightUpLeg, LeftHip/RightHip); 0 when the skeleton has no such joints.
float frontYawDegrees(const Skeleton& skeleton, const Motion& motion, int frame);

// World position of the root joint at `frame`.
glm::vec3 rootPosition(const Skeleton& skeleton, const Motion& motion, int frame);

}  // namespace mm::render
