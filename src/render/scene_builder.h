// Builds render scenes from the core's skeletons and motions: figures from poses, onion skins, trails and
// camera framing. The bridge between core/motion/kinematics.h and render/scene.h.
#pragma once

#include <string>

#include "core/motion/kinematics.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"
#include "render/scene.h"

namespace mm::render {

// Points and bones of one pose: each joint origin is a point, bones join a joint origin to its parent's origin,
// and a joint with a tip and no children adds its tip and the bone origin -> tip; zero-length bones are skipped.
// A joint named "head" gets a head sphere. Keeps the figure's colour, offset and radii; reuses its storage.
void figureFromPose(const Skeleton& skeleton, const Pose& pose, Figure& figure);

// Bone and joint radii proportional to a standing height in metres (1.75 m: 2.2 cm bones).
void sizeFigure(Figure& figure, double heightMetres);

// A figure of `frame` of a clip, sized for the skeleton, with `colour`.
Figure figureAtFrame(const Skeleton& skeleton, const Motion& motion, int frame, glm::vec3 colour);

// Onion skin: `count` past and `count` future poses around `frame`, `step` frames apart, fading with distance
// in time, in the colour of the main figure (past slightly cooler, future slightly warmer). Frames outside the
// clip are skipped. The main figure is not added.
void addOnionSkin(Scene& scene, const Skeleton& skeleton, const Motion& motion, int frame, int count, int step,
                  glm::vec3 colour, glm::vec3 offset = glm::vec3(0.0f));

// The path of one joint's origin over frames [first, last] every `step` frames.
Trail jointTrail(const Skeleton& skeleton, const Motion& motion, int joint, int first, int last, int step,
                 glm::vec3 colour);

// Axis-aligned bounds of everything in the scene (figures with offsets and radii, trails, markers) and the
// floor point under it. false when the scene is empty.
bool sceneBounds(const Scene& scene, glm::vec3& lo, glm::vec3& hi);

// Frames the camera on the scene's bounds at its current yaw and pitch.
void frameScene(Scene& scene, float aspect, float margin = 1.08f);

}  // namespace mm::render
