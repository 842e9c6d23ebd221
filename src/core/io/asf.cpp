// ASF text -> RawAsf (syntax only). See asf.h.
#include "core/io/asf.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <optional>

#include "core/io/text/text_scan.h"

namespace mm {

namespace {

std::optional<Channel> channelFromToken(std::string_view t) {
  if (lowerEquals(t, "tx")) return Channel::kTx;
  if (lowerEquals(t, "ty")) return Channel::kTy;
  if (lowerEquals(t, "tz")) return Channel::kTz;
  if (lowerEquals(t, "rx")) return Channel::kRx;
  if (lowerEquals(t, "ry")) return Channel::kRy;
  if (lowerEquals(t, "rz")) return Channel::kRz;
  if (lowerEquals(t, "l")) return Channel::kL;
  return std::nullopt;
}

bool looksNumeric(std::string_view t) {
  if (t.empty()) return false;
  const char c = t[0];
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || lowerEquals(t, "inf");
}

enum class Section { kNone, kUnits, kSkip, kRoot, kBones, kHierarchy };

class AsfParser {
 public:
  AsfParser(std::string_view text, std::string file) : s_(text, file) { raw_.file = std::move(file); }

  Result<RawAsf> run() {
    bool any = false;
    while (s_.nextLine()) {
      std::string_view tok;
      if (!s_.nextToken(tok) || tok[0] == '#') continue;
      any = true;
      std::optional<Error> e = tok[0] == ':' ? section(tok) : item(tok);
      if (e) return *e;
    }
    raw_.lastLine = std::max(1, s_.lineNumber());
    if (!any)
      return s_.errorAt(1, 1, "empty file; expected an ASF skeleton (:version, :units, :root, :bonedata, :hierarchy)");
    if (inBone_)
      return s_.errorAt(raw_.lastLine, 1,
                        "file ends inside the bone block that begins on line " +
                            std::to_string(raw_.bones.back().line) + "; expected 'end'");
    if (raw_.hasHierarchy && !hierarchyEnded_)
      return s_.errorAt(raw_.lastLine, 1, "file ends inside :hierarchy; expected 'end'");
    return std::move(raw_);
  }

 private:
  using Err = std::optional<Error>;

  Err lineEnd() {
    std::string_view t;
    if (s_.nextToken(t)) return s_.error("unexpected '" + printable(t) + "'; expected the end of the line");
    return std::nullopt;
  }
  Err number(double& v, std::string_view what) {
    if (!s_.readDouble(v, what)) return s_.lastError();
    return std::nullopt;
  }
  Err vector3(Eigen::Vector3d& v, const std::string& what) {
    for (int i = 0; i < 3; ++i)
      if (Err e = number(v[i], "3 numbers for " + what)) return e;
    return lineEnd();
  }

  Err section(std::string_view tok) {
    if (inBone_)
      return s_.error("section " + printable(tok) + " inside the bone block that begins on line " +
                      std::to_string(raw_.bones.back().line) + "; expected 'end'");
    const std::string_view kw = tok.substr(1);
    std::string_view t;
    if (lowerEquals(kw, "version")) {
      if (s_.nextToken(t)) raw_.version = std::string(t);
      section_ = Section::kNone;
    } else if (lowerEquals(kw, "name")) {
      while (s_.nextToken(t)) {
        if (!raw_.name.empty()) raw_.name += ' ';
        raw_.name += t;
      }
      section_ = Section::kNone;
    } else if (lowerEquals(kw, "units")) {
      section_ = Section::kUnits;
    } else if (lowerEquals(kw, "root")) {
      section_ = Section::kRoot;
      raw_.rootLine = s_.lineNumber();
    } else if (lowerEquals(kw, "bonedata")) {
      section_ = Section::kBones;
    } else if (lowerEquals(kw, "hierarchy")) {
      if (raw_.hasHierarchy)
        return s_.error("second :hierarchy section (the first is on line " + std::to_string(raw_.hierarchyLine) + ")");
      raw_.hasHierarchy = true;
      raw_.hierarchyLine = s_.lineNumber();
      section_ = Section::kHierarchy;
    } else {
      section_ = Section::kSkip;  // :documentation and unknown keywords such as :namespace
    }
    return std::nullopt;
  }

  Err item(std::string_view tok) {
    switch (section_) {
      case Section::kSkip:
        return std::nullopt;
      case Section::kNone:
        return s_.error(quoted(tok) + " outside any section; expected a :keyword such as :units or :bonedata");
      case Section::kUnits:
        return unitsItem(tok);
      case Section::kRoot:
        return rootItem(tok);
      case Section::kBones:
        return boneItem(tok);
      case Section::kHierarchy:
        return hierarchyItem(tok);
    }
    return std::nullopt;
  }

  Err unitsItem(std::string_view tok) {
    if (lowerEquals(tok, "angle")) {
      std::string_view t;
      s_.nextToken(t);
      if (lowerEquals(t, "deg") || lowerEquals(t, "degree") || lowerEquals(t, "degrees")) raw_.degrees = true;
      else if (lowerEquals(t, "rad") || lowerEquals(t, "radian") || lowerEquals(t, "radians")) raw_.degrees = false;
      else return s_.error("angle unit '" + printable(t) + "'; expected deg or rad");
      return lineEnd();
    }
    double* target = lowerEquals(tok, "mass") ? &raw_.mass : lowerEquals(tok, "length") ? &raw_.length : nullptr;
    if (!target) return std::nullopt;  // other units (e.g. time) are not used
    if (Err e = number(*target, "a positive number for " + std::string(tok))) return e;
    if (*target <= 0.0) return s_.error(std::string(tok) + " unit must be positive");
    return lineEnd();
  }

  Err dofList(std::vector<Channel>& out, const std::string& what) {
    std::string_view t;
    while (s_.nextToken(t)) {
      std::optional<Channel> c = channelFromToken(t);
      if (!c) return s_.error("bad dof '" + printable(t) + "' in " + what + "; expected rx ry rz tx ty tz or l");
      for (Channel o : out)
        if (o == *c) return s_.error("dof '" + printable(t) + "' listed twice in " + what);
      out.push_back(*c);
    }
    return std::nullopt;
  }

  Err axisOrder(std::string& out) {
    std::string_view t;
    if (!s_.nextToken(t)) return s_.error("line ends early; expected an axis order such as XYZ");
    int order[3];
    if (!parseAxisOrder(t, order)) return s_.error("axis order '" + printable(t) + "'; expected a permutation of XYZ");
    out = std::string(t);
    return lineEnd();
  }

  Err rootItem(std::string_view tok) {
    if (lowerEquals(tok, "order")) {
      raw_.rootOrder.clear();
      return dofList(raw_.rootOrder, "the root order");
    }
    if (lowerEquals(tok, "axis")) return axisOrder(raw_.rootAxis);
    if (lowerEquals(tok, "position")) return vector3(raw_.rootPosition, "the root position");
    if (lowerEquals(tok, "orientation")) return vector3(raw_.rootOrientation, "the root orientation");
    return s_.error("unknown root field '" + printable(tok) + "'; expected order, axis, position or orientation");
  }

  Err boneItem(std::string_view tok) {
    if (!inBone_) {
      if (!lowerEquals(tok, "begin")) return s_.error(quoted(tok) + " in :bonedata; expected 'begin'");
      raw_.bones.emplace_back();
      raw_.bones.back().line = s_.lineNumber();
      inBone_ = true;
      return lineEnd();
    }
    RawAsfBone& b = raw_.bones.back();
    const std::string what = b.hasName ? "bone '" + b.name + "'" : "the bone on line " + std::to_string(b.line);
    if (lowerEquals(tok, "end")) {
      inBone_ = false;
      if (!b.hasName) return s_.error("bone block that begins on line " + std::to_string(b.line) + " has no name");
      return lineEnd();
    }
    if (lowerEquals(tok, "id")) {
      if (!s_.readInt(b.id, "an integer bone id")) return s_.lastError();
      return lineEnd();
    }
    if (lowerEquals(tok, "name")) {
      std::string_view t;
      if (!s_.nextToken(t)) return s_.error("line ends early; expected a bone name");
      b.name = std::string(t);
      b.hasName = true;
      b.nameLine = s_.lineNumber();
      b.nameColumn = s_.tokenColumn();
      return lineEnd();
    }
    if (lowerEquals(tok, "direction")) {
      b.hasDirection = true;
      return vector3(b.direction, "the direction of " + what);
    }
    if (lowerEquals(tok, "length")) {
      b.hasLength = true;
      if (Err e = number(b.length, "the length of " + what)) return e;
      return lineEnd();
    }
    if (lowerEquals(tok, "axis")) {
      for (int i = 0; i < 3; ++i)
        if (Err e = number(b.axis[i], "3 angles and an order for the axis of " + what)) return e;
      return axisOrder(b.axisOrder);
    }
    if (lowerEquals(tok, "dof")) {
      b.dofs.clear();
      return dofList(b.dofs, "the dof of " + what);
    }
    if (lowerEquals(tok, "limits")) return limits(b, what);
    if (lowerEquals(tok, "bodymass") || lowerEquals(tok, "cofmass")) return std::nullopt;
    return s_.error("unknown bone field '" + printable(tok) +
                    "'; expected id, name, direction, length, axis, dof, limits or end");
  }

  // Pairs "(lo hi)" on this line and on following lines that start with a number, up to one pair per dof.
  Err limits(RawAsfBone& b, const std::string& what) {
    b.limitsLine = s_.lineNumber();
    b.limits.clear();
    std::vector<double> v;
    const size_t want = 2 * std::max<size_t>(b.dofs.size(), 1);
    for (;;) {
      std::string_view t;
      while (v.size() < want && s_.nextToken(t)) {
        double x = 0.0;
        if (lowerEquals(t, "inf") || lowerEquals(t, "+inf")) x = std::numeric_limits<double>::infinity();
        else if (lowerEquals(t, "-inf")) x = -std::numeric_limits<double>::infinity();
        else if (!s_.parseDouble(t, x, "a limit of " + what)) return s_.lastError();
        v.push_back(x);
      }
      if (Err e = lineEnd()) return e;
      if (v.size() >= want) break;
      const TextScanner::Mark m = s_.mark();
      if (!s_.nextLine()) break;
      if (!looksNumeric(s_.peekToken())) {
        s_.reset(m);
        break;
      }
    }
    if (v.size() % 2 != 0) return s_.error("odd number of limit values for " + what + "; expected (min max) pairs");
    for (size_t i = 0; i + 1 < v.size(); i += 2) {
      if (v[i] > v[i + 1])
        return s_.error("limit (" + std::to_string(v[i]) + " " + std::to_string(v[i + 1]) + ") of " + what +
                        " has min > max");
      b.limits.emplace_back(v[i], v[i + 1]);
    }
    return std::nullopt;
  }

  Err hierarchyItem(std::string_view tok) {
    if (hierarchyEnded_) return s_.error(quoted(tok) + " after the hierarchy's 'end'; expected a new :section");
    if (!hierarchyBegun_) {
      if (!lowerEquals(tok, "begin")) return s_.error(quoted(tok) + " in :hierarchy; expected 'begin'");
      hierarchyBegun_ = true;
      return lineEnd();
    }
    if (lowerEquals(tok, "end")) {
      hierarchyEnded_ = true;
      return lineEnd();
    }
    RawAsfHierarchyEntry e;
    e.parent = std::string(tok);
    e.line = s_.lineNumber();
    e.columns.push_back(s_.tokenColumn());
    std::string_view t;
    while (s_.nextToken(t)) {
      e.children.emplace_back(t);
      e.columns.push_back(s_.tokenColumn());
    }
    raw_.hierarchy.push_back(std::move(e));
    return std::nullopt;
  }

  TextScanner s_;
  RawAsf raw_;
  Section section_ = Section::kNone;
  bool inBone_ = false, hierarchyBegun_ = false, hierarchyEnded_ = false;
};

}  // namespace

bool parseAxisOrder(std::string_view text, int order[3]) {
  if (text.size() != 3) return false;
  bool seen[3] = {false, false, false};
  for (int i = 0; i < 3; ++i) {
    const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(text[static_cast<size_t>(i)])));
    const int a = c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1;
    if (a < 0 || seen[a]) return false;
    seen[a] = true;
    order[i] = a;
  }
  return true;
}

Result<RawAsf> parseAsf(std::string_view text, std::string file) { return AsfParser(text, std::move(file)).run(); }

}  // namespace mm
