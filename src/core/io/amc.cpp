// AMC text -> RawAmc, the hot path of loading clips. See amc.h.
#include "core/io/amc.h"

#include <algorithm>
#include <charconv>
#include <cstring>

#include "core/io/text/text_scan.h"

namespace mm {

namespace {

class AmcParser {
 public:
  AmcParser(std::string_view text, std::string file, int maxFrames)
      : s_(text, file), maxFrames_(std::clamp(maxFrames, 0, kMaxAmcFrames)) {
    raw_.file = std::move(file);
    // Generous estimates (reserving touches no pages): real AMC values take about 9 bytes, lines about 26.
    raw_.values.reserve(text.size() / 4 + 16);
    raw_.lines.reserve(text.size() / 16 + 16);
  }

  Result<RawAmc> run() {
    while (s_.nextLine()) {
      std::string_view tok;
      if (!s_.nextToken(tok)) continue;
      const char c = tok[0];
      if (c == '#') continue;
      if (c == ':') {
        header(tok);
        continue;
      }
      if (c >= '0' && c <= '9') {
        if (!frameNumber(tok)) return error_;
        continue;
      }
      if (raw_.frames.empty())
        return s_.error("bone line '" + printable(tok) + "' before the first frame number; expected a frame number");
      if (!boneLine(tok)) return error_;
    }
    raw_.lastLine = std::max(1, s_.lineNumber());
    if (raw_.frames.empty())
      return s_.errorAt(raw_.lastLine, 1, "no frames; expected a frame number line (1) followed by bone lines");
    return std::move(raw_);
  }

 private:
  void header(std::string_view tok) {
    if (lowerEquals(tok, ":fully-specified")) raw_.fullySpecified = true;
    else if (lowerEquals(tok, ":degrees")) raw_.degrees = true;
    else if (lowerEquals(tok, ":radians")) raw_.degrees = false;
    // other :keywords carry nothing we use
  }

  bool frameNumber(std::string_view tok) {
    int n = 0;
    auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), n);
    if (ec != std::errc() || ptr != tok.data() + tok.size()) {
      error_ = s_.error(quoted(tok) + " is not a frame number; expected an integer from 0 to 2147483647");
      return false;
    }
    std::string_view extra;
    if (s_.nextToken(extra)) {
      std::string msg = "unexpected '";
      msg += printable(extra);
      msg += "' after frame number ";
      msg += std::to_string(n);
      msg += "; expected the number alone on its line";
      error_ = s_.error(std::move(msg));
      return false;
    }
    if (raw_.frames.size() >= static_cast<size_t>(maxFrames_)) {
      error_ = s_.error("frame " + std::to_string(n) + " is one too many: the limit is " + std::to_string(maxFrames_) +
                        " frames per clip (split the file into shorter clips)");
      return false;
    }
    RawAmcFrame f;
    f.number = n;
    f.line = s_.lineNumber();
    f.firstLine = static_cast<std::uint32_t>(raw_.lines.size());
    raw_.frames.push_back(f);
    predicted_ = frameStart_;
    previous_ = -1;
    return true;
  }

  int intern(std::string_view name) {
    // Lines usually come in the same order every frame: try the bone that followed the previous one last time.
    const size_t count = raw_.boneNames.size();
    if (predicted_ >= 0 && raw_.boneNames[static_cast<size_t>(predicted_)] == name) return predicted_;
    for (size_t i = 0; i < count; ++i)
      if (iequals(raw_.boneNames[i], name)) return static_cast<int>(i);
    raw_.boneNames.emplace_back(name);
    raw_.boneNameLine.push_back(s_.lineNumber());
    raw_.boneNameColumn.push_back(s_.tokenColumn());
    successor_.push_back(-1);
    return static_cast<int>(count);
  }

  bool boneLine(std::string_view name) {
    const int bone = intern(name);
    if (previous_ < 0) frameStart_ = bone;
    else successor_[static_cast<size_t>(previous_)] = bone;
    previous_ = bone;
    predicted_ = successor_[static_cast<size_t>(bone)];

    RawAmcLine l;
    l.bone = bone;
    l.line = s_.lineNumber();
    l.column = s_.tokenColumn();
    l.first = static_cast<std::uint32_t>(raw_.values.size());
    for (;;) {
      double v;
      const int r = s_.nextDouble(v, "a number");
      if (r == 0) break;
      if (r < 0) {
        error_ = s_.lastError();
        error_.message += " (a value of bone " + quoted(name) + ")";
        return false;
      }
      raw_.values.push_back(v);
    }
    if (raw_.values.size() > 0xffffffffu) {
      error_ = s_.error("too many values in one file");
      return false;
    }
    l.count = static_cast<std::uint32_t>(raw_.values.size() - l.first);
    raw_.lines.push_back(l);
    ++raw_.frames.back().lineCount;
    return true;
  }

  TextScanner s_;
  RawAmc raw_;
  Error error_;
  std::vector<int> successor_;
  int maxFrames_ = kMaxAmcFrames;
  int predicted_ = -1, previous_ = -1, frameStart_ = -1;
};

}  // namespace

Result<RawAmc> parseAmc(std::string_view text, std::string file, int maxFrames) {
  return AmcParser(text, std::move(file), maxFrames).run();
}

}  // namespace mm
