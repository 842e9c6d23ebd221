// BVH reader: a token scanner over the bytes (line and column kept), the HIERARCHY parsed with an explicit stack
// (no recursion, so deep nesting cannot overflow), the MOTION section read line by line with std::from_chars.
#include <charconv>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/io/bvh.h"

namespace mm {
namespace {

constexpr int kMaxJoints = 10000;
constexpr long long kMaxFrames = 100'000'000;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Quotes a token for a message, cut short and with control bytes shown as '?'.
std::string quote(std::string_view t) {
  if (t.empty()) return "end of file";
  std::string out = "'";
  for (size_t i = 0; i < t.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(t[i]);
    out += (c < 32 || c >= 127) ? '?' : static_cast<char>(c);
  }
  if (t.size() > 40) out += "...";
  return out + "'";
}

class Scanner {
 public:
  Scanner(std::string_view text, const std::string& file) : s_(text), file_(file) {}

  // Skips white space including newlines; returns the next token ('{' and '}' stand alone), "" at the end.
  std::string_view next() {
    skip(true);
    return take();
  }
  // The next token on the current line, "" at the end of the line (the newline is not consumed).
  std::string_view nextOnLine() {
    skip(false);
    if (pos_ < s_.size() && s_[pos_] == '\n') return {};
    return take();
  }
  // Consumes the rest of the current line, which must be blank; false if it is not.
  bool endLine() {
    skip(false);
    if (pos_ >= s_.size()) return true;
    if (s_[pos_] != '\n') return false;
    newline();
    return true;
  }
  bool atEnd() {
    skip(true);
    return pos_ >= s_.size();
  }
  Error error(const std::string& message) const { return makeError(file_, tokLine_, tokCol_, message); }
  Error errorHere(const std::string& message) const {
    return makeError(file_, line_, static_cast<int>(pos_ - lineStart_) + 1, message);
  }
  int line() const { return tokLine_; }

 private:
  void skip(bool newlines) {
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (c == '\n') {
        if (!newlines) return;
        newline();
      } else if (isBlank(c)) {
        ++pos_;
      } else {
        return;
      }
    }
  }
  void newline() {
    ++pos_;
    ++line_;
    lineStart_ = pos_;
  }
  std::string_view take() {
    tokLine_ = line_;
    tokCol_ = static_cast<int>(pos_ - lineStart_) + 1;
    const size_t start = pos_;
    if (pos_ < s_.size() && (s_[pos_] == '{' || s_[pos_] == '}')) return s_.substr(pos_++, 1);
    while (pos_ < s_.size() && !isSpace(s_[pos_]) && s_[pos_] != '{' && s_[pos_] != '}') ++pos_;
    return s_.substr(start, pos_ - start);
  }

  std::string_view s_;
  const std::string& file_;
  size_t pos_ = 0;
  size_t lineStart_ = 0;
  int line_ = 1;
  int tokLine_ = 1;
  int tokCol_ = 1;
};

// A finite double filling the whole token; a leading '+' is allowed.
bool parseNumber(std::string_view t, double& out) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return ec == std::errc() && p == t.data() + t.size() && std::isfinite(out);
}

// The HIERARCHY's joints and End Sites still open (innermost last), and each joint's End Site.
struct BvhOpenJoints {
  struct Open {
    int joint;  // index of the joint, or of the End Site's joint
    bool endSite;
    int line;  // where it opened
    bool hasOffset = false;
  };
  std::vector<Open> stack;
  std::vector<Eigen::Vector3d> endSite;  // per joint; NaN-free zero when none
  std::vector<bool> hasEndSite;
};

struct Parser {
  Scanner sc;
  const BvhReadOptions& opt;
  size_t textSize;
  Clip clip;

  Result<Ok> expect(std::string_view word, const char* what) {
    const std::string_view t = sc.next();
    if (!iequals(t, word)) return sc.error(std::string("expected ") + what + ", found " + quote(t));
    return Ok{};
  }
  Result<double> number(const char* what) {
    const std::string_view t = sc.next();
    double v = 0;
    if (!parseNumber(t, v)) return sc.error(std::string("expected ") + what + " (a finite number), found " + quote(t));
    return v;
  }
  Result<std::string> jointName() {
    std::string name(sc.nextOnLine());
    if (name.empty() || name == "{" || name == "}") return sc.error("expected a joint name, found " + quote(name));
    for (std::string_view more = sc.nextOnLine(); !more.empty() && more != "{"; more = sc.nextOnLine()) {
      name += ' ';
      name += more;  // names with spaces: the rest of the line up to '{'
    }
    return name;
  }
  Status channels(Joint& j);
  Status hierarchy();
  Status openJoint(BvhOpenJoints& h, int parent);
  Status hierarchyEntry(BvhOpenJoints& h);
  Status offset(BvhOpenJoints& h, const std::string& where);
  Status openEndSite(BvhOpenJoints& h, const std::string& where);
  void setTips(const BvhOpenJoints& h);
  Status motion();
};

Status Parser::channels(Joint& j) {
  if (!j.channels.empty()) return sc.error("second CHANNELS line in joint '" + j.name + "'");
  const std::string_view t = sc.next();
  int n = -1;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
  if (ec != std::errc() || p != t.data() + t.size() || n < 0 || n > 6)
    return sc.error("expected the channel count (0 to 6) after CHANNELS, found " + quote(t));
  static constexpr std::string_view kNames[6] = {"Xposition", "Yposition", "Zposition",
                                                 "Xrotation", "Yrotation", "Zrotation"};
  static constexpr Channel kChannels[6] = {Channel::kTx, Channel::kTy, Channel::kTz,
                                           Channel::kRx, Channel::kRy, Channel::kRz};
  for (int k = 0; k < n; ++k) {
    const std::string_view c = sc.next();
    int found = -1;
    for (int i = 0; i < 6; ++i)
      if (iequals(c, kNames[i])) found = i;
    if (found < 0)
      return sc.error("expected a channel name (Xposition Yposition Zposition Xrotation Yrotation Zrotation; " +
                      std::to_string(n) + " declared), found " + quote(c));
    for (Channel have : j.channels)
      if (have == kChannels[found]) return sc.error("channel " + quote(c) + " listed twice in joint '" + j.name + "'");
    j.channels.push_back(kChannels[found]);
  }
  return Ok{};
}

Status Parser::hierarchy() {
  if (auto s = expect("HIERARCHY", "'HIERARCHY' at the start of a BVH file"); !s) return s;
  if (auto s = expect("ROOT", "'ROOT' after HIERARCHY"); !s) return s;
  BvhOpenJoints h;
  if (auto s = openJoint(h, -1); !s) return s;
  while (!h.stack.empty())
    if (auto s = hierarchyEntry(h); !s) return s;
  setTips(h);
  Skeleton& sk = clip.skeleton;
  sk.convention = EulerConvention::kFirstOutermost;
  sk.lengthToMetres = opt.lengthToMetres;
  sk.sourceAnglesInDegrees = true;
  sk.assignDofIndices();
  return Ok{};
}

// A joint's name and '{' (ROOT or JOINT already read).
Status Parser::openJoint(BvhOpenJoints& h, int parent) {
  Skeleton& sk = clip.skeleton;
  const int line = sc.line();
  auto name = jointName();
  if (!name) return name.error();
  if (sk.findJoint(*name) >= 0) return sc.error("duplicate joint name '" + *name + "'");
  if (sk.jointCount() >= kMaxJoints) return sc.error("more than " + std::to_string(kMaxJoints) + " joints");
  if (auto s = expect("{", "'{' after the joint name"); !s) return s;
  Joint j;
  j.name = std::move(*name);
  j.parent = parent;
  sk.joints.push_back(std::move(j));
  h.endSite.emplace_back(Eigen::Vector3d::Zero());
  h.hasEndSite.push_back(false);
  h.stack.push_back({sk.jointCount() - 1, false, line});
  return Ok{};
}

// The next entry of the innermost open joint or End Site: OFFSET, CHANNELS, JOINT, End Site or its '}'.
Status Parser::hierarchyEntry(BvhOpenJoints& h) {
  Skeleton& sk = clip.skeleton;
  BvhOpenJoints::Open& top = h.stack.back();
  const std::string_view t = sc.next();
  const std::string where =
      top.endSite ? "End Site of '" + sk.joints[top.joint].name + "'" : "joint '" + sk.joints[top.joint].name + "'";
  if (t.empty())
    return sc.errorHere("file ends inside " + where + " opened on line " + std::to_string(top.line) + ": expected '}'");
  if (iequals(t, "MOTION") || iequals(t, "ROOT"))
    return sc.error("found " + quote(t) + " while " + where + " (opened on line " + std::to_string(top.line) +
                    ") is still open: expected '}'");
  if (iequals(t, "OFFSET")) return offset(h, where);
  if (iequals(t, "CHANNELS") && !top.endSite) return channels(sk.joints[top.joint]);
  if (iequals(t, "JOINT") && !top.endSite) {
    if (!top.hasOffset) return sc.error("expected OFFSET in " + where + " before its first JOINT");
    return openJoint(h, top.joint);
  }
  if (iequals(t, "End") && !top.endSite) return openEndSite(h, where);
  if (t == "}") {
    if (!top.hasOffset) return sc.error("expected OFFSET in " + where + " before its '}'");
    h.stack.pop_back();
    return Ok{};
  }
  return sc.error(std::string("expected ") +
                  (top.endSite ? "OFFSET or '}'" : "OFFSET, CHANNELS, JOINT, End Site or '}'") + " in " + where +
                  ", found " + quote(t));
}

// The three coordinates after OFFSET, of the innermost joint or End Site.
Status Parser::offset(BvhOpenJoints& h, const std::string& where) {
  BvhOpenJoints::Open& top = h.stack.back();
  if (top.hasOffset) return sc.error("second OFFSET in " + where);
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    auto x = number("an OFFSET coordinate");
    if (!x) return x.error();
    v[k] = *x * opt.lengthToMetres;
  }
  top.hasOffset = true;
  if (top.endSite) {
    h.endSite[top.joint] = v;
  } else {
    clip.skeleton.joints[top.joint].offset = v;
  }
  return Ok{};
}

// 'Site' and '{' after End, at most once per joint.
Status Parser::openEndSite(BvhOpenJoints& h, const std::string& where) {
  const int joint = h.stack.back().joint;
  const int line = sc.line();
  if (auto s = expect("Site", "'Site' after 'End'"); !s) return s;
  if (auto s = expect("{", "'{' after 'End Site'"); !s) return s;
  if (h.hasEndSite[joint]) return sc.error("second End Site in " + where);
  h.hasEndSite[joint] = true;
  h.stack.push_back({joint, true, line});
  return Ok{};
}

// Tips: the End Site, else the common offset of the children.
void Parser::setTips(const BvhOpenJoints& h) {
  Skeleton& sk = clip.skeleton;
  for (int j = 0; j < sk.jointCount(); ++j) {
    Joint& joint = sk.joints[static_cast<size_t>(j)];
    if (h.hasEndSite[static_cast<size_t>(j)]) {
      joint.tip = h.endSite[static_cast<size_t>(j)];
      continue;
    }
    const std::vector<int> kids = sk.children(j);
    if (kids.empty()) continue;
    joint.tip = sk.joints[static_cast<size_t>(kids[0])].offset;
    for (int k : kids)
      if ((sk.joints[static_cast<size_t>(k)].offset - joint.tip).norm() > 1e-12) joint.tip.setZero();
  }
}

Status Parser::motion() {
  if (auto s = expect("MOTION", "'MOTION' after the hierarchy"); !s) return s;
  if (auto s = expect("Frames:", "'Frames:'"); !s) return s;
  const int framesLine = sc.line();
  const std::string_view ft = sc.next();
  long long frames = -1;
  const auto [p, ec] = std::from_chars(ft.data(), ft.data() + ft.size(), frames);
  if (ec != std::errc() || p != ft.data() + ft.size() || frames < 0 || frames > kMaxFrames)
    return sc.error("expected the frame count (0 to " + std::to_string(kMaxFrames) + ") after 'Frames:', found " +
                    quote(ft));
  // Without channels a frame costs no byte of the file, so a declared count would make a motion of any length
  // (and everything built on it) out of nothing.
  if (clip.skeleton.dofCount() == 0 && frames > 0)
    return sc.error("the skeleton has no channels, so its " + std::to_string(frames) +
                    " frames move nothing: expected 'Frames: 0' or CHANNELS in the hierarchy");
  if (auto s = expect("Frame", "'Frame Time:'"); !s) return s;
  if (auto s = expect("Time:", "'Time:' after 'Frame'"); !s) return s;
  auto period = number("the frame time in seconds");
  if (!period) return period.error();
  if (*period <= 0) return sc.error("expected a positive frame time");
  if (!sc.endLine()) return sc.errorHere("expected the end of the line after the frame time");

  const Skeleton& sk = clip.skeleton;
  const int dofs = sk.dofCount();

  // Per value: scale to radians/metres, and the offset that absolute positions subtract.
  std::vector<double> scale(static_cast<size_t>(dofs)), shift(static_cast<size_t>(dofs), 0.0);
  for (const Joint& j : sk.joints)
    for (size_t k = 0; k < j.channels.size(); ++k) {
      const size_t d = static_cast<size_t>(j.firstDof) + k;
      const Channel c = j.channels[k];
      scale[d] = isRotation(c) ? std::numbers::pi / 180.0 : opt.lengthToMetres;
      if (isTranslation(c) && opt.positions == BvhPositions::kAbsolute) shift[d] = j.offset[channelAxis(c)];
    }
  Motion& m = clip.motion;
  m.values.resize(dofs == 0 ? frames : 0, dofs);
  std::vector<double> values;
  // Each value takes at least two bytes, so the text bounds what a declared frame count may reserve.
  values.reserve(std::min(static_cast<size_t>(frames) * static_cast<size_t>(dofs), textSize / 2));
  for (long long f = 0; f < frames && dofs > 0; ++f) {
    if (sc.atEnd())
      return sc.errorHere("file ends after " + std::to_string(f) + " frames; 'Frames:' on line " +
                          std::to_string(framesLine) + " declares " + std::to_string(frames));
    for (int d = 0; d < dofs; ++d) {
      const std::string_view t = sc.nextOnLine();
      if (t.empty())
        return sc.errorHere("frame " + std::to_string(f + 1) + " has " + std::to_string(d) + " values, expected " +
                            std::to_string(dofs) + " (one per channel)");
      double v = 0;
      if (!parseNumber(t, v))
        return sc.error("expected a finite number (value " + std::to_string(d + 1) + " of frame " +
                        std::to_string(f + 1) + "), found " + quote(t));
      values.push_back(v * scale[static_cast<size_t>(d)] - shift[static_cast<size_t>(d)]);
    }
    if (!sc.endLine())
      return sc.errorHere("frame " + std::to_string(f + 1) + " has more than " + std::to_string(dofs) +
                          " values, expected " + std::to_string(dofs) + " (one per channel)");
  }
  if (!sc.atEnd())
    return sc.errorHere("unexpected data after the " + std::to_string(frames) + " frames declared on line " +
                        std::to_string(framesLine) + ": expected the end of the file");
  if (dofs > 0) m.values = Eigen::Map<const RowMatrix>(values.data(), frames, dofs);
  const double fps = 1.0 / *period;
  const double rounded = std::round(fps);
  m.fps = (rounded > 0 && std::abs(fps - rounded) <= 1e-4 * fps) ? rounded : fps;  // 0.00833333 s -> 120 Hz
  return Ok{};
}

}  // namespace

Result<Clip> parseBvh(std::string_view text, const std::string& fileName, const BvhReadOptions& options) {
  if (!(options.lengthToMetres > 0) || !std::isfinite(options.lengthToMetres))
    return makeError(fileName, 0, 0, "the BVH length unit must be a positive number of metres");
  Parser p{Scanner(text, fileName), options, text.size(), {}};
  if (auto s = p.hierarchy(); !s) return s.error();
  if (auto s = p.motion(); !s) return s.error();
  const std::string stem = std::filesystem::path(fileName).stem().string();
  p.clip.skeleton.name = stem;
  p.clip.motion.name = stem;
  return std::move(p.clip);
}

Result<Clip> loadBvh(const std::filesystem::path& path, const BvhReadOptions& options) {
  auto text = readFile(path);
  if (!text) return text.error();
  return parseBvh(*text, path.string(), options);
}

}  // namespace mm
