#include "app/gui/scene_view.h"

#include <algorithm>
#include <cmath>

#include "app/gui/model_view.h"
#include "app/shared/blend_cells.h"
#include "render/scene_builder.h"

namespace mm::app {
namespace {

glm::vec3 toGlm(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

// Adds (or reuses) the next figure and drawn record; returns the figure.
render::Figure& addFigure(AppState& state, size_t& used, int cell, const Skeleton& skeleton, const Motion& motion,
                          int frame, glm::vec3 colour, glm::vec3 offset) {
  if (state.scene.figures.size() <= used) state.scene.figures.emplace_back();
  if (state.drawn.size() <= used) state.drawn.emplace_back();
  render::Figure& fig = state.scene.figures[used];
  DrawnFigure& d = state.drawn[used];
  ++used;
  frame = std::clamp(frame, 0, std::max(0, motion.frameCount() - 1));
  d.cell = cell;
  d.frame = frame;
  computePose(skeleton, motion.values.row(frame).data(), d.pose);
  fig.colour = colour;
  fig.offset = offset;
  fig.opacity = 1.0f;
  render::sizeFigure(fig, 1.75);
  render::figureFromPose(skeleton, d.pose, fig);
  return fig;
}

// Frame of a clip at the playback's time (looping over the clip's own length).
int frameAt(const Playback& p, const Motion& m) {
  if (m.frameCount() <= 1) return 0;
  const double t = p.position / p.fps;
  const double f = std::fmod(t * m.fps, static_cast<double>(m.frameCount() - 1));
  return static_cast<int>(f);
}

void frameCamera(AppState& state, const Skeleton& skeleton, const Motion& motion, float aspect) {
  glm::vec3 lo(1e9f), hi(-1e9f);
  Pose pose;
  for (int f = 0; f < motion.frameCount(); f += 4) {
    computePose(skeleton, motion.values.row(f).data(), pose);
    for (const auto& p : pose.origin) {
      lo = glm::min(lo, toGlm(p));
      hi = glm::max(hi, toGlm(p));
    }
  }
  if (lo.x > hi.x) return;
  lo.y = std::min(lo.y, 0.0f);
  // A three-quarter front view of where the motion goes (walks), else the camera's current angle.
  if (motion.frameCount() > 1) {
    computePose(skeleton, motion.values.row(0).data(), pose);
    const glm::vec3 a = toGlm(pose.origin[0]);
    computePose(skeleton, motion.values.row(motion.frameCount() - 1).data(), pose);
    glm::vec3 d = toGlm(pose.origin[0]) - a;
    d.y = 0.0f;
    if (glm::length(d) > 0.3f) {
      d = glm::normalize(d);
      const glm::vec3 eye = glm::normalize(glm::vec3(d.z, 0.0f, -d.x) + 0.7f * d);
      state.options.camera.yawDegrees = glm::degrees(std::atan2(eye.x, eye.z));
    }
  }
  render::frameBox(state.options.camera, lo, hi, aspect, 1.25f);
  state.options.framed = true;
}

}  // namespace

void buildScene(AppState& state, float aspect) {
  size_t used = 0;
  state.scene.trails.clear();
  state.scene.markers.clear();
  const MorphModel* model = state.view.model();
  const ViewOptions& opt = state.options;
  const float gap = opt.sideBySide ? opt.spacing : 0.0f;
  DtwView& dtw = state.dtw;

  if (state.activeTab == AppState::Tab::kDtw && dtw.computed && dtw.showInScene && !dtw.path.empty() && dtw.a &&
      dtw.b) {
    const size_t k = std::min(dtw.path.size() - 1, static_cast<size_t>(std::max(0.0, dtw.pathPosition)));
    addFigure(state, used, dtw.a->cell, dtw.a->skeleton, dtw.a->motion, dtw.path[k][0], render::kRed,
              glm::vec3(-0.5f * opt.spacing, 0, 0));
    addFigure(state, used, dtw.b->cell, dtw.b->skeleton, dtw.b->motion, dtw.path[k][1], render::kBlue,
              glm::vec3(0.5f * opt.spacing, 0, 0));
  } else if (model && state.view.synthesizedOk) {
    const int frame = state.playback.frame();
    int slot = 0;
    if (state.view.showSynthesized) {
      addFigure(state, used, -1, model->skeleton(), state.view.synthesized, frame, render::kYellow, glm::vec3(0.0f));
      ++slot;
      if (opt.markFlight) {  // flight phases of the synthesized motion, found once per synthesis
        ModelView& v = state.view;
        if (v.flightFor != v.synthesisCount) {
          auto track = render::flightTrack(model->skeleton(), v.synthesized);
          v.flight = track ? std::move(*track) : render::FlightTrack{};
          v.flightFor = v.synthesisCount;
        }
        render::addFlightMarker(state.scene, v.flight, frame, glm::vec3(0.0f));
      }
      if (opt.trails && !state.view.trail.points.empty()) state.scene.trails.push_back(state.view.trail);
    }
    if (state.view.showBlended) {
      int k = 0;
      for (int cell : blendedCells(*model, state.view.weights)) {
        if (k >= kMaxOverlay) break;
        if (!state.view.showCell[static_cast<size_t>(cell)]) {
          ++k;
          continue;
        }
        addFigure(state, used, cell, model->cellSkeleton(cell), model->alignedClip(cell), frame, originalColour(k),
                  glm::vec3(gap * static_cast<float>(slot), 0, 0));
        ++k;
        ++slot;
      }
    }
  }
  for (size_t i = 0; i < state.clips.size(); ++i) {
    const LoadedClip& c = state.clips[i];
    if (!c.visible || c.motion.frameCount() == 0) continue;
    addFigure(state, used, -2 - static_cast<int>(i), c.skeleton, c.motion, frameAt(state.playback, c.motion),
              render::kGreen, glm::vec3(-1.0f - static_cast<float>(i), 0, 0));
  }
  state.drawn.resize(used);
  state.scene.figures.resize(used);
  if (opt.onionSkin && model && state.view.synthesizedOk && state.view.showSynthesized &&
      state.activeTab != AppState::Tab::kDtw) {
    render::addOnionSkin(state.scene, model->skeleton(), state.view.synthesized, state.playback.frame(), 3, 6,
                         render::kYellow);
  }

  if (!state.drawn.empty()) {
    const DrawnFigure& first = state.drawn.front();
    if (!opt.framed && model && state.view.synthesizedOk) {
      frameCamera(state, model->skeleton(), state.view.synthesized, aspect);
    }
    if (opt.follow) state.options.camera.follow(toGlm(first.pose.origin[0]) + state.scene.figures[0].offset);
  }
  state.scene.camera = state.options.camera;
}

}  // namespace mm::app
