#include "app/gui/input_events.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/base/file_io.h"

namespace mm::app {

InputEvent InputEvent::cursor(double x, double y) {
  InputEvent e;
  e.kind = Kind::kCursor;
  e.x = x;
  e.y = y;
  return e;
}

InputEvent InputEvent::mouseButton(int button, bool pressed) {
  InputEvent e;
  e.kind = Kind::kButton;
  e.button = button;
  e.pressed = pressed;
  return e;
}

InputEvent InputEvent::scroll(double dy, double dx) {
  InputEvent e;
  e.kind = Kind::kScroll;
  e.x = dx;
  e.y = dy;
  return e;
}

InputEvent InputEvent::keyPress(InputKey key) {
  InputEvent e;
  e.kind = Kind::kKey;
  e.key = key;
  e.pressed = true;
  return e;
}

InputEvent InputEvent::drop(std::vector<std::filesystem::path> paths) {
  InputEvent e;
  e.kind = Kind::kDrop;
  e.paths = std::move(paths);
  return e;
}

namespace {

struct Word {
  std::string text;
  int column = 0;  // 1-based
};

std::vector<Word> split(const std::string& line) {
  std::vector<Word> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size() || line[i] == '#') break;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return out;
}

// A finite number (nan and inf are refused: every script number is a frame, a pixel or a wheel step).
bool toNumber(const std::string& s, double& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(out);
}

int buttonIndex(const std::string& s) {
  if (s == "left") return 0;
  if (s == "right") return 1;
  if (s == "middle") return 2;
  return -1;
}

// One line of a script, split into words, and its errors by line and column.
struct InputScriptLine {
  InputScriptLine(const std::string& l, const std::string& s, int n) : line(l), source(s), lineNo(n), w(split(l)) {}

  const std::string& line;
  const std::string& source;
  const int lineNo;
  const std::vector<Word> w;
  std::vector<double> nums;  // filled by numbers()

  Error fail(size_t word, const std::string& expected) const {
    const int column = word < w.size() ? w[word].column : static_cast<int>(line.size()) + 1;
    std::string message = "expected ";
    message += expected;
    message += ", got ";
    if (word < w.size()) {
      message += '\'';
      message += w[word].text;
      message += '\'';
    } else {
      message += "the end of the line";
    }
    return makeError(source, lineNo, column, message);
  }

  // Words from..from+count-1 as numbers, into `nums`, and nothing after them.
  Status numbers(size_t from, size_t count, const char* what) {
    nums.clear();
    for (size_t k = from; k < from + count; ++k) {
      double v = 0.0;
      if (k >= w.size() || !toNumber(w[k].text, v)) return fail(k, what);
      nums.push_back(v);
    }
    if (w.size() > from + count) return fail(from + count, "the end of the line");
    return okStatus();
  }
};

using ScriptedEvents = std::vector<ScriptedEvent>;

Status inputScriptMove(InputScriptLine& l, int f, ScriptedEvents& out) {
  if (Status st = l.numbers(2, 2, "a coordinate X Y in pixels"); !st) return st.error();
  out.push_back({f, InputEvent::cursor(l.nums[0], l.nums[1])});
  return okStatus();
}

Status inputScriptButton(const InputScriptLine& l, int f, bool pressed, ScriptedEvents& out) {
  const int b = l.w.size() > 2 ? buttonIndex(l.w[2].text) : -1;
  if (b < 0) return l.fail(2, "left, right or middle");
  if (l.w.size() > 3) return l.fail(3, "the end of the line");
  out.push_back({f, InputEvent::mouseButton(b, pressed)});
  return okStatus();
}

// A drag: move to the start, press, move to the end on the next frame, release on the one after.
Status inputScriptDrag(InputScriptLine& l, int f, ScriptedEvents& out) {
  const int b = l.w.size() > 2 ? buttonIndex(l.w[2].text) : -1;
  if (b < 0) return l.fail(2, "left, right or middle");
  if (Status st = l.numbers(3, 4, "X0 Y0 X1 Y1 in pixels"); !st) return st.error();
  out.push_back({f, InputEvent::cursor(l.nums[0], l.nums[1])});
  out.push_back({f, InputEvent::mouseButton(b, true)});
  out.push_back({f + 1, InputEvent::cursor(l.nums[2], l.nums[3])});
  out.push_back({f + 2, InputEvent::mouseButton(b, false)});
  return okStatus();
}

Status inputScriptScroll(InputScriptLine& l, int f, ScriptedEvents& out) {
  if (l.w.size() == 3) {
    if (Status st = l.numbers(2, 1, "a wheel offset DY"); !st) return st.error();
    out.push_back({f, InputEvent::scroll(l.nums[0])});
  } else {
    if (Status st = l.numbers(2, 2, "wheel offsets DY DX"); !st) return st.error();
    out.push_back({f, InputEvent::scroll(l.nums[0], l.nums[1])});
  }
  return okStatus();
}

Status inputScriptKey(const InputScriptLine& l, int f, ScriptedEvents& out) {
  static constexpr std::pair<const char*, InputKey> kKeys[] = {{"follow", InputKey::kFollow},
                                                               {"play", InputKey::kPlay},
                                                               {"back", InputKey::kStepBack},
                                                               {"forward", InputKey::kStepForward},
                                                               {"frame", InputKey::kFrameView}};
  bool found = false;
  for (const auto& [name, key] : kKeys) {
    if (l.w.size() == 3 && l.w[2].text == name) {
      out.push_back({f, InputEvent::keyPress(key)});
      found = true;
    }
  }
  if (!found) return l.fail(l.w.size() > 3 ? 3 : 2, "one key: follow, play, back, forward or frame");
  return okStatus();
}

// Relative paths are taken from the script's folder.
Status inputScriptDrop(const InputScriptLine& l, int f, const std::filesystem::path& baseDir, ScriptedEvents& out) {
  if (l.w.size() < 3) return l.fail(2, "one or more file paths");
  std::vector<std::filesystem::path> paths;
  for (size_t k = 2; k < l.w.size(); ++k) {
    std::filesystem::path p(l.w[k].text);
    paths.push_back(p.is_relative() && !baseDir.empty() ? baseDir / p : p);
  }
  out.push_back({f, InputEvent::drop(std::move(paths))});
  return okStatus();
}

// A line that is not blank: the frame number, then one event.
Status parseInputScriptLine(InputScriptLine& l, const std::filesystem::path& baseDir, ScriptedEvents& out) {
  double frame = 0.0;
  if (!toNumber(l.w[0].text, frame) || frame < 0 || frame > 1e7 || frame != static_cast<int>(frame))
    return l.fail(0, "a frame number (0 or more)");
  const int f = static_cast<int>(frame);
  if (l.w.size() < 2) return l.fail(1, "an event: move, press, release, drag, scroll, key or drop");
  const std::string& verb = l.w[1].text;
  if (verb == "move") return inputScriptMove(l, f, out);
  if (verb == "press" || verb == "release") return inputScriptButton(l, f, verb == "press", out);
  if (verb == "drag") return inputScriptDrag(l, f, out);
  if (verb == "scroll") return inputScriptScroll(l, f, out);
  if (verb == "key") return inputScriptKey(l, f, out);
  if (verb == "drop") return inputScriptDrop(l, f, baseDir, out);
  return l.fail(1, "an event: move, press, release, drag, scroll, key or drop");
}

}  // namespace

Result<std::vector<ScriptedEvent>> parseInputScript(std::string_view text, const std::string& source,
                                                    const std::filesystem::path& baseDir) {
  std::vector<ScriptedEvent> out;
  std::istringstream in{std::string(text)};
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    InputScriptLine l(line, source, lineNo);
    if (l.w.empty()) continue;
    if (Status st = parseInputScriptLine(l, baseDir, out); !st) return st.error();
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const ScriptedEvent& a, const ScriptedEvent& b) { return a.frame < b.frame; });
  return out;
}

Result<std::vector<ScriptedEvent>> readInputScript(const std::filesystem::path& file) {
  auto text = readFile(file);
  if (!text) return text.error();
  return parseInputScript(*text, file.string(), file.parent_path());
}

}  // namespace mm::app
