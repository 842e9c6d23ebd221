// The scenes of the golden images (tests/golden/*.png), built from real clips of ../shared/mocap. Shared by
// golden_test.cpp and the README screenshots (MODEMORPH_DOCS_DIR, see golden_test.cpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"
#include "render/clip_scene.h"
#include "render/scene_builder.h"

namespace mm::render::golden {

inline const char* const kStandingAmc =
    "hdm05/amc/rotateArmsBothBackward1Reps/HDM_bd_rotateArmsBothBackward1Reps_001_120.amc";
inline const char* const kStandingAsf = "hdm05/asf/HDM_bd.asf";

inline Result<Clip> loadCmu(const std::filesystem::path& root, const std::string& trial) {
  return loadAsfAmc(root / "cmu/asf" / (trial.substr(0, trial.find('_')) + ".asf"),
                    root / "cmu/amc" / (trial + ".amc"));
}

inline Result<Clip> loadStanding(const std::filesystem::path& root) {
  return loadAsfAmc(root / kStandingAsf, root / kStandingAmc);
}

// Mid-step: the frame in [first, last] where the toes are farthest apart horizontally.
inline int midStepFrame(const Skeleton& s, const Motion& m, int first, int last) {
  const int l = s.findJoint("ltoes"), r = s.findJoint("rtoes");
  if (l < 0 || r < 0) return first;
  int best = first;
  double bestGap = -1.0;
  Pose pose;
  for (int f = first; f <= std::min(last, m.frameCount() - 1); ++f) {
    computePose(s, m.values.row(f).data(), pose);
    const Eigen::Vector3d d = pose.tip[static_cast<size_t>(l)] - pose.tip[static_cast<size_t>(r)];
    const double gap = std::hypot(d.x(), d.z());
    if (gap > bestGap) bestGap = gap, best = f;
  }
  return best;
}

// One clip at one frame, three-quarter front view, framed.
inline Scene singleScene(const Clip& clip, int frame, float aspect, const ClipSceneOptions& options = {}) {
  Scene scene;
  scene.camera.yawDegrees = frontYawDegrees(clip.skeleton, clip.motion, frame) + 35.0f;
  addClipFrame(scene, clip.skeleton, clip.motion, frame, options);
  frameScene(scene, aspect);
  return scene;
}

// Three clips overlaid (roots moved to the origin), like the paper's Figures 7-9: red, orange, yellow.
inline Scene overlaidScene(const std::vector<const Clip*>& clips, const std::vector<int>& frames, float aspect) {
  Scene scene;
  const glm::vec3 colours[3] = {kRed, kOrange, kYellow};
  for (size_t i = 0; i < clips.size(); ++i) {
    ClipSceneOptions o;
    o.colour = colours[i % 3];
    const glm::vec3 root = rootPosition(clips[i]->skeleton, clips[i]->motion, frames[i]);
    o.offset = glm::vec3(-root.x, 0.0f, -root.z);
    addClipFrame(scene, clips[i]->skeleton, clips[i]->motion, frames[i], o);
  }
  scene.camera.yawDegrees = frontYawDegrees(clips[0]->skeleton, clips[0]->motion, frames[0]) + 35.0f;
  frameScene(scene, aspect);
  return scene;
}

// Onion skin of a walk: 3 ghosts each side 20 frames apart, trails of the toes, foot contacts marked.
inline Scene onionScene(const Clip& clip, int frame, float aspect) {
  ClipSceneOptions o;
  o.onion = 3;
  o.onionStep = 20;
  o.contacts = true;
  o.trailFrames = 70;
  o.trailJoints = {clip.skeleton.findJoint("ltoes"), clip.skeleton.findJoint("rtoes")};
  Scene scene;
  scene.camera.yawDegrees = frontYawDegrees(clip.skeleton, clip.motion, frame) + 70.0f;  // from the side
  scene.camera.pitchDegrees = 16.0f;
  addClipFrame(scene, clip.skeleton, clip.motion, frame, o);
  frameScene(scene, aspect);
  return scene;
}

}  // namespace mm::render::golden
