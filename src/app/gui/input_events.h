// Window input as plain events, one layer under both the GLFW callbacks and scripted runs: the window's
// callbacks (gui_input.cpp) turn what GLFW reports into InputEvents, a script (`modemorph gui --input FILE`) or
// a test produces the same events, and one handler (processInput, gui_input.h) applies them to the app: camera
// orbit (left drag), pan (right or middle drag), zoom (wheel), keys (follow, play, step, frame view) and dropped
// files. Pure data and parsing here (no GLFW, no ImGui).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/error.h"

namespace mm::app {

enum class InputKey { kFollow, kPlay, kStepBack, kStepForward, kFrameView };

struct InputEvent {
  enum class Kind { kCursor, kButton, kScroll, kKey, kDrop };
  Kind kind = Kind::kCursor;
  double x = 0.0, y = 0.0;           // kCursor: window coordinates (origin top left); kScroll: wheel offsets (y = up)
  int button = 0;                    // kButton: 0 left, 1 right, 2 middle
  bool pressed = false;              // kButton
  InputKey key = InputKey::kFollow;  // kKey (pressed)
  std::vector<std::filesystem::path> paths;  // kDrop

  static InputEvent cursor(double x, double y);
  static InputEvent mouseButton(int button, bool pressed);
  static InputEvent scroll(double dy, double dx = 0.0);
  static InputEvent keyPress(InputKey key);
  static InputEvent drop(std::vector<std::filesystem::path> paths);
};

// Where the pointer is and which buttons drag the camera (a drag starts only when pressed over the 3D view).
struct PointerState {
  double x = 0.0, y = 0.0;
  bool known = false;  // a cursor position arrived
  bool down[3] = {false, false, false};
  bool dragging[3] = {false, false, false};
};

// Events of one frame and the pointer they move.
struct InputQueue {
  std::vector<InputEvent> events;  // filled by the callbacks or a script, consumed once a frame
  PointerState pointer;
};

// A scripted event: applied before frame `frame` (0-based) of a run.
struct ScriptedEvent {
  int frame = 0;
  InputEvent event;
};

// Parses an input script, one event a line ('#' starts a comment), FRAME VERB ARGS:
//   12 move X Y            cursor to window coordinates (pixels, origin top left)
//   12 press left|right|middle     12 release left|right|middle
//   12 drag left|right|middle X0 Y0 X1 Y1   move + press at FRAME, move at FRAME+1, release at FRAME+2
//   12 scroll DY [DX]      wheel (positive DY zooms in)
//   12 key follow|play|back|forward|frame
//   12 drop PATH [PATH...] files dropped on the window (relative paths: from `baseDir`)
// Errors name `source`:line:column. Events come out sorted by frame (stable).
Result<std::vector<ScriptedEvent>> parseInputScript(std::string_view text, const std::string& source,
                                                    const std::filesystem::path& baseDir = {});
// Reads and parses a script file (relative drop paths resolve beside it).
Result<std::vector<ScriptedEvent>> readInputScript(const std::filesystem::path& file);

}  // namespace mm::app
