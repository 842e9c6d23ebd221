// Playback of a clip (pure logic, no GL): play, pause, loop, speed, frame step and scrubbing over a clip of
// `frameCount` frames at `fps`. Time is kept in frames (a double), so a speed change never jumps.
#pragma once

namespace mm::app {

struct Playback {
  int frameCount = 1;
  double fps = 30.0;
  double position = 0.0;  // frames, in [0, frameCount - 1]
  double speed = 1.0;     // 1 = real time; negative plays backwards
  bool playing = true;
  bool loop = true;

  // The frame to show (position rounded down, clamped).
  int frame() const;
  // Position in [0, 1] over the clip (0 for a single frame).
  double fraction() const;
};

// Sets the clip length (keeps the position inside it).
void setClip(Playback& p, int frameCount, double fps);
// Advances by `seconds` of wall time when playing. At an end: wraps when looping, else stops there.
void advance(Playback& p, double seconds);
// Steps `frames` whole frames (negative backwards) and pauses; wraps when looping, else clamps.
void step(Playback& p, int frames);
// Jumps to a frame (clamped) without changing play state.
void scrub(Playback& p, double frame);
void togglePlay(Playback& p);

}  // namespace mm::app
