// Acclaim Skeleton File (ASF) reading and writing.
//
// parseAsf turns the text into a RawAsf: what the file says, in the file's own units, with the line and column
// of every item kept for errors. RawAsf::validate() checks it on its own (names, dofs, limits, hierarchy);
// buildSkeleton (skeleton_builder.h) turns a valid RawAsf into the project's Skeleton. writeAsf goes back.
//
// Sections: :version, :name, :units (mass, length, angle deg|rad), :documentation (skipped), :root (order, axis,
// position, orientation), :bonedata (begin/end blocks: id, name, direction, length, axis ax ay az ORDER, dof, limits,
// bodymass and cofmass ignored), :hierarchy (begin, "parent child ...", end). Unknown :keyword sections are skipped.
// Keywords and bone names are case-insensitive. `axis ax ay az XYZ`: the three numbers are the rotations about x,
// y and z; the order string says which is applied first (first letter innermost: XYZ gives Rz*Ry*Rx).
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/error.h"
#include "core/motion/skeleton.h"

namespace mm {

struct RawAsfBone {
  int id = 0;
  std::string name;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double length = 0.0;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // rotations about x, y, z (file's angle unit)
  std::string axisOrder = "XYZ";
  std::vector<Channel> dofs;
  std::vector<std::pair<double, double>> limits;  // one per dof when given (file's units; may be +-inf)
  int line = 0;                                   // line of `begin`
  int nameLine = 0, nameColumn = 0;
  int limitsLine = 0;  // 0 when no limits
  bool hasName = false, hasDirection = false, hasLength = false;
};

struct RawAsfHierarchyEntry {
  std::string parent;
  std::vector<std::string> children;
  int line = 0;
  std::vector<int> columns;  // column of the parent, then of each child
};

struct RawAsf {
  std::string file;
  std::string version;
  std::string name;
  double mass = 1.0;
  double length = 1.0;  // length unit: lengths in the file are in (1/length) inches
  bool degrees = true;  // angle unit
  // :root
  std::vector<Channel> rootOrder;  // e.g. TX TY TZ RX RY RZ
  std::string rootAxis = "XYZ";    // order of the orientation rotations
  Eigen::Vector3d rootPosition = Eigen::Vector3d::Zero();
  Eigen::Vector3d rootOrientation = Eigen::Vector3d::Zero();
  int rootLine = 0;
  std::vector<RawAsfBone> bones;
  bool hasHierarchy = false;
  int hierarchyLine = 0;
  std::vector<RawAsfHierarchyEntry> hierarchy;
  int lastLine = 0;  // number of lines read (for errors about the end of the file)

  // Checks names, dofs, limits and the hierarchy (present, acyclic, every bone reachable from root once).
  Status validate() const;
  // lengthToMetres = (1/length) * 0.0254.
  double lengthToMetres() const { return (1.0 / length) * 0.0254; }
};

// The hierarchy resolved to bone indices: parent[b] is a bone index or -1 for the root; `order` lists the bones
// depth-first from the root, parents before children, children in the order the hierarchy lists them.
struct AsfTree {
  std::vector<int> parent;
  std::vector<int> order;
};
// Resolves and checks the hierarchy of `raw` (part of validate()).
Result<AsfTree> resolveHierarchy(const RawAsf& raw);

// Parses ASF text (syntax only; call validate() or buildSkeleton afterwards). `file` names it in errors.
Result<RawAsf> parseAsf(std::string_view text, std::string file);

// Writes a Skeleton as ASF text: :units length 0.0254/lengthToMetres (so CMU's 0.45 comes back as 0.45), angle
// deg, bone axes written as XYZ angles, lengths and limits in the file's units, numbers in shortest round-trip
// form. Only an ASF-shaped skeleton can be written (each child sits at its parent's tip, all children of the root
// at one point, rest rotation on the root only, root axis identity, names without blanks); otherwise an Error.
Result<std::string> writeAsf(const Skeleton& skeleton);

// Parses "XYZ"-like axis order strings; false unless a permutation of x, y, z.
bool parseAxisOrder(std::string_view text, int order[3]);
// Rotation from angles about x, y, z (radians) in `order` (first letter innermost).
Eigen::Matrix3d eulerFirstInnermost(const Eigen::Vector3d& anglesXyz, const int order[3]);

}  // namespace mm
