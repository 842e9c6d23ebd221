#include "app/gui/playback.h"

#include <algorithm>
#include <cmath>

namespace mm::app {
namespace {

double lastFrame(const Playback& p) { return std::max(0, p.frameCount - 1); }

// Wraps into [0, frameCount) when looping (a clip of n frames loops with period n - 1 frames between its
// first and last sample, so the last frame and the first are the same instant of a cycle), else clamps.
void settle(Playback& p) {
  const double last = lastFrame(p);
  if (last <= 0.0) {
    p.position = 0.0;
    return;
  }
  if (p.loop) {
    p.position = std::fmod(p.position, last);
    if (p.position < 0.0) p.position += last;
    return;
  }
  if (p.position >= last) {
    p.position = last;
    if (p.speed > 0.0) p.playing = false;
  } else if (p.position <= 0.0) {
    p.position = 0.0;
    if (p.speed < 0.0) p.playing = false;
  }
}

}  // namespace

int Playback::frame() const {
  const int f = static_cast<int>(std::floor(position + 1e-9));
  return std::clamp(f, 0, std::max(0, frameCount - 1));
}

double Playback::fraction() const {
  const double last = lastFrame(*this);
  return last > 0.0 ? position / last : 0.0;
}

void setClip(Playback& p, int frameCount, double fps) {
  p.frameCount = std::max(1, frameCount);
  p.fps = fps > 0.0 ? fps : 30.0;
  p.position = std::clamp(p.position, 0.0, lastFrame(p));
}

void advance(Playback& p, double seconds) {
  if (!p.playing || seconds <= 0.0) return;
  p.position += seconds * p.fps * p.speed;
  settle(p);
}

void step(Playback& p, int frames) {
  p.playing = false;
  p.position = std::floor(p.position + 1e-9) + frames;
  const bool wasLoop = p.loop;
  if (!wasLoop) p.position = std::clamp(p.position, 0.0, lastFrame(p));
  settle(p);
  p.playing = false;
}

void scrub(Playback& p, double frame) { p.position = std::clamp(frame, 0.0, lastFrame(p)); }

void togglePlay(Playback& p) {
  if (!p.playing && !p.loop && p.speed > 0.0 && p.position >= lastFrame(p)) p.position = 0.0;
  p.playing = !p.playing;
}

}  // namespace mm::app
