// RawAsf::validate and the hierarchy resolution shared with the skeleton builder.
#include <cmath>
#include <string>
#include <unordered_map>

#include "core/io/asf.h"
#include "core/io/text/text_scan.h"

namespace mm {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

constexpr int kRootIndex = -1;
constexpr int kUnknownBone = -2;

}  // namespace

Result<AsfTree> resolveHierarchy(const RawAsf& raw) {
  const std::string& f = raw.file;
  std::unordered_map<std::string, int> index;
  for (size_t i = 0; i < raw.bones.size(); ++i) index.emplace(lower(raw.bones[i].name), static_cast<int>(i));
  auto find = [&](const std::string& name) {
    if (lowerEquals(name, "root")) return kRootIndex;
    auto it = index.find(lower(name));
    return it == index.end() ? kUnknownBone : it->second;
  };
  if (!raw.hasHierarchy)
    return makeError(f, raw.lastLine, 1,
                     "no :hierarchy section; expected ':hierarchy' with 'begin', lines 'parent child ...' and 'end'");

  const size_t n = raw.bones.size();
  AsfTree tree;
  tree.parent.assign(n, kUnknownBone);
  std::vector<int> edgeLine(n, 0);
  std::vector<std::vector<int>> children(n + 1);  // children[n] = the root's
  for (const RawAsfHierarchyEntry& e : raw.hierarchy) {
    const int p = find(e.parent);
    if (p == kUnknownBone)
      return makeError(
          f, e.line, e.columns[0],
          "unknown bone '" + printable(e.parent) + "' in the hierarchy; expected root or a bone of :bonedata");
    for (size_t k = 0; k < e.children.size(); ++k) {
      const int c = find(e.children[k]);
      const int col = e.columns[k + 1];
      if (c == kUnknownBone)
        return makeError(
            f, e.line, col,
            "unknown bone '" + printable(e.children[k]) + "' in the hierarchy; expected a bone of :bonedata");
      if (c == kRootIndex)
        return makeError(f, e.line, col,
                         "cyclic hierarchy: root listed as the child of '" + printable(e.parent) +
                             "'; expected root only as a parent");
      if (c == p)
        return makeError(f, e.line, col, "cyclic hierarchy: bone '" + printable(e.parent) + "' is its own child");
      const size_t cu = static_cast<size_t>(c);
      if (tree.parent[cu] != kUnknownBone)
        return makeError(f, e.line, col,
                         "bone '" + printable(e.children[k]) + "' already has a parent (line " +
                             std::to_string(edgeLine[cu]) + "); expected one parent per bone");
      tree.parent[cu] = p;
      edgeLine[cu] = e.line;
      children[p == kRootIndex ? n : static_cast<size_t>(p)].push_back(c);
    }
  }
  // Depth-first from the root, with an explicit stack (deep chains must not overflow the call stack).
  std::vector<char> reached(n, 0);
  std::vector<std::pair<size_t, size_t>> stack;  // (node, next child); node n = root
  stack.emplace_back(n, 0);
  while (!stack.empty()) {
    auto& [node, next] = stack.back();
    if (next >= children[node].size()) {
      stack.pop_back();
      continue;
    }
    const int c = children[node][next++];
    reached[static_cast<size_t>(c)] = 1;
    tree.order.push_back(c);
    stack.emplace_back(static_cast<size_t>(c), 0);
  }
  for (size_t b = 0; b < n; ++b) {
    if (reached[b]) continue;
    // Follow the parents: either a loop (cyclic hierarchy) or a chain that ends without reaching root.
    size_t cur = b;
    std::string chain = raw.bones[b].name;
    for (size_t steps = 0; steps <= n && tree.parent[cur] >= 0; ++steps) {
      cur = static_cast<size_t>(tree.parent[cur]);
      if (chain.size() < 200) chain += " <- " + raw.bones[cur].name;
      if (cur == b)
        return makeError(f, edgeLine[b], 1,
                         "cyclic hierarchy: " + printable(chain, 200) + "; expected a tree with root at the top");
    }
    const RawAsfBone& bone = raw.bones[b];
    return makeError(f, bone.nameLine ? bone.nameLine : bone.line, bone.nameColumn ? bone.nameColumn : 1,
                     "bone '" + printable(bone.name) +
                         "' is not reachable from root in the hierarchy; expected it as "
                         "the child of root or of another bone");
  }
  return tree;
}

Status RawAsf::validate() const {
  std::unordered_map<std::string, int> seen;
  for (const RawAsfBone& b : bones) {
    const int line = b.nameLine ? b.nameLine : b.line;
    const int col = b.nameColumn ? b.nameColumn : 1;
    const std::string what = "bone '" + printable(b.name) + "'";
    if (!b.hasName) return makeError(file, b.line, 1, "bone without a name; expected 'name NAME'");
    if (lowerEquals(b.name, "root"))
      return makeError(file, line, col, "duplicate bone 'root': the root is defined by the :root section");
    auto [it, inserted] = seen.emplace(lower(b.name), line);
    if (!inserted)
      return makeError(file, line, col,
                       "duplicate bone '" + printable(b.name) + "' (first defined on line " +
                           std::to_string(it->second) + "); expected unique names");
    if (!std::isfinite(b.length) || b.length < 0.0)
      return makeError(file, line, col, what + " has a negative length; expected length >= 0");
    if (b.length > 0.0 && b.direction.squaredNorm() == 0.0)
      return makeError(file, line, col, what + " has direction 0 0 0; expected a non-zero direction");
    int order[3];
    if (!parseAxisOrder(b.axisOrder, order))
      return makeError(file, line, col, what + " has axis order '" + printable(b.axisOrder) + "'; expected XYZ-like");
    if (!b.limits.empty() && b.limits.size() != b.dofs.size())
      return makeError(file, b.limitsLine, 1,
                       what + " has " + std::to_string(b.limits.size()) + " limit pairs for " +
                           std::to_string(b.dofs.size()) + " dofs; expected one (min max) pair per dof");
  }
  int order[3];
  if (!parseAxisOrder(rootAxis, order))
    return makeError(file, rootLine, 1, "root axis '" + printable(rootAxis) + "'; expected XYZ-like");
  Result<AsfTree> tree = resolveHierarchy(*this);
  if (!tree) return tree.error();
  return okStatus();
}

}  // namespace mm
