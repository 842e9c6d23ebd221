#include "app/shared/builtin_dataset.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"

namespace mm::app {
namespace {

using Eigen::Vector3d;
constexpr Channel kRot[] = {Channel::kRx, Channel::kRy, Channel::kRz};

int addJoint(Skeleton& s, const std::string& name, int parent, const Vector3d& tip, bool rotates = true) {
  Joint j;
  j.name = name;
  j.parent = parent;
  j.offset = parent <= 0 ? Vector3d::Zero() : s.joints[static_cast<size_t>(parent)].tip;
  j.tip = tip;
  if (rotates) j.channels.assign(std::begin(kRot), std::end(kRot));
  s.joints.push_back(j);
  return static_cast<int>(s.joints.size()) - 1;
}

void setRot(const Skeleton& s, double* frame, const char* joint, double rx, double ry, double rz) {
  const int j = s.findJoint(joint);
  if (j < 0) return;
  const int d = s.joints[static_cast<size_t>(j)].firstDof;
  frame[d] = rx;
  frame[d + 1] = ry;
  frame[d + 2] = rz;
}

}  // namespace

Skeleton walkerSkeleton(double k) {
  Skeleton s;
  s.name = "walker";
  s.convention = EulerConvention::kFirstInnermost;
  s.lengthToMetres = 0.0254 * 0.45;  // like HDM05: length unit 0.45 inch
  Joint root;
  root.name = "root";
  root.channels = {Channel::kTx, Channel::kTy, Channel::kTz, Channel::kRx, Channel::kRy, Channel::kRz};
  s.joints.push_back(root);
  for (int side = 0; side < 2; ++side) {
    const double x = side == 0 ? 1.0 : -1.0;  // left is +X when facing +Z
    const std::string p = side == 0 ? "l" : "r";
    const int hip = addJoint(s, p + "hipjoint", 0, Vector3d(0.09 * x, -0.06, 0.0) * k, false);
    const int femur = addJoint(s, p + "femur", hip, Vector3d(0, -0.43, 0) * k);
    const int tibia = addJoint(s, p + "tibia", femur, Vector3d(0, -0.42, 0) * k);
    const int foot = addJoint(s, p + "foot", tibia, Vector3d(0, -0.06, 0.12) * k);
    addJoint(s, p + "toes", foot, Vector3d(0, 0, 0.05) * k, false);
  }
  const int lower = addJoint(s, "lowerback", 0, Vector3d(0, 0.12, 0) * k);
  const int upper = addJoint(s, "upperback", lower, Vector3d(0, 0.12, 0) * k);
  const int thorax = addJoint(s, "thorax", upper, Vector3d(0, 0.13, 0) * k);
  const int neck = addJoint(s, "lowerneck", thorax, Vector3d(0, 0.09, 0) * k);
  addJoint(s, "head", neck, Vector3d(0, 0.13, 0) * k);
  for (int side = 0; side < 2; ++side) {
    const double x = side == 0 ? 1.0 : -1.0;
    const std::string p = side == 0 ? "l" : "r";
    // ASF bones chain tip to origin: each clavicle starts at the thorax's segment end.
    Joint clav;
    clav.name = p + "clavicle";
    clav.parent = thorax;
    clav.offset = s.joints[static_cast<size_t>(thorax)].tip;
    clav.tip = Vector3d(0.17 * x, 0.02, 0.0) * k;
    s.joints.push_back(clav);
    const int c = static_cast<int>(s.joints.size()) - 1;
    const int hum = addJoint(s, p + "humerus", c, Vector3d(0, -0.29, 0) * k);
    const int rad = addJoint(s, p + "radius", hum, Vector3d(0, -0.22, 0) * k);
    const int wrist = addJoint(s, p + "wrist", rad, Vector3d(0, -0.03, 0) * k, false);
    addJoint(s, p + "hand", wrist, Vector3d(0, -0.08, 0) * k, false);
  }
  s.assignDofIndices();
  return s;
}

Motion walkerMotion(const Skeleton& s, const WalkParams& w, int frames) {
  Motion m;
  m.fps = kBuiltinSourceFps;
  m.values = RowMatrix::Zero(frames, s.dofCount());
  const double stride = 2.2 * 0.85 * std::sin(w.hipSwing) * (s.joints[2].tip.norm() / 0.43);
  Pose pose;
  for (int f = 0; f < frames; ++f) {
    double* row = m.values.row(f).data();
    const double t = f / kBuiltinSourceFps;
    const double phi = 2.0 * std::numbers::pi * w.pace * t + w.phase;
    for (int side = 0; side < 2; ++side) {
      const double sgn = side == 0 ? 1.0 : -1.0;  // the right side is half a cycle later
      const double ph = phi + (side == 0 ? 0.0 : std::numbers::pi);
      const double hip = -w.hipSwing * std::sin(ph);  // forward is negative rx
      const double knee = 0.08 + w.kneeLift * std::pow(std::max(0.0, std::cos(ph + 0.35)), 2.0);
      const double ankle = -0.15 * std::sin(ph + 0.8);
      const double arm = w.armSwing * std::sin(ph);  // opposite to the leg
      const double elbow = -(0.25 + 0.5 * w.armSwing * std::max(0.0, -std::sin(ph)));
      const char* l = side == 0 ? "l" : "r";
      setRot(s, row, (std::string(l) + "femur").c_str(), hip, 0.0, 0.0);
      setRot(s, row, (std::string(l) + "tibia").c_str(), knee, 0.0, 0.0);
      setRot(s, row, (std::string(l) + "foot").c_str(), ankle, 0.0, 0.0);
      setRot(s, row, (std::string(l) + "humerus").c_str(), arm, 0.0, sgn * 0.12);
      setRot(s, row, (std::string(l) + "radius").c_str(), elbow, 0.0, 0.0);
    }
    setRot(s, row, "lowerback", w.lean, 0.0, 0.0);
    setRot(s, row, "thorax", 0.0, 0.12 * w.armSwing * std::sin(phi), 0.0);
    row[4] = 0.06 * w.hipSwing * std::sin(phi);  // root: tx ty tz rx ry rz; a little yaw with the hips
    row[2] = stride * w.pace * t;                // forward along +Z
    computePose(s, row, pose);
    double lowest = 1e9;
    for (size_t j = 0; j < pose.tip.size(); ++j) lowest = std::min({lowest, pose.tip[j].y(), pose.origin[j].y()});
    row[1] = -lowest + 0.02;  // toes on the floor (joint spheres have a radius)
  }
  return m;
}

std::vector<NaturalMode> builtinModes() {
  return {{"actor", {"tall", "short"}}, {"style", {"walk", "march"}}, {"repetition", {"1", "2"}}};
}

std::vector<BuiltinCell> builtinCells() {
  std::vector<BuiltinCell> cells;
  for (int rep = 0; rep < 2; ++rep) {
    for (int style = 0; style < 2; ++style) {
      for (int actor = 0; actor < 2; ++actor) {
        BuiltinCell c;
        c.at = {actor, style, rep};
        WalkParams& w = c.params;
        w.boneScale = actor == 0 ? 1.08 : 0.9;
        w.pace = actor == 0 ? 0.85 : 1.0;
        w.hipSwing = style == 0 ? 0.42 : 0.85;
        w.kneeLift = style == 0 ? 0.85 : 1.6;
        w.armSwing = style == 0 ? 0.3 : 0.9;
        w.lean = style == 0 ? 0.04 : -0.04;
        const double r = rep == 0 ? 1.0 : 0.95;
        w.hipSwing *= r;
        w.armSwing *= 2.0 - r;
        w.phase = rep == 0 ? 0.0 : 0.25;
        cells.push_back(c);
      }
    }
  }
  return cells;
}

Result<Manifest> writeBuiltinDataset(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return makeError(dir.string(), 0, 0, "cannot create the built-in data set folder: " + ec.message());
  Manifest m;
  m.name = "builtin-walk";
  m.description = "Procedurally generated walks (2 actors x 2 styles x 2 repetitions), built in";
  m.dataRoot = dir;
  m.modes = builtinModes();
  m.reference = {0, 0, 0};
  m.representation = Representation::kEuler;
  m.arrangement = Arrangement::kFrameDof;
  m.fps = 30.0;
  m.sourceFps = kBuiltinSourceFps;
  m.alignment.method = AlignmentMethod::kLinear;
  m.preprocess.filter = false;
  for (const BuiltinCell& c : builtinCells()) {
    const std::string actor = m.modes[0].labels[static_cast<size_t>(c.at[0])];
    const std::string style = m.modes[1].labels[static_cast<size_t>(c.at[1])];
    const std::string rep = m.modes[2].labels[static_cast<size_t>(c.at[2])];
    const Skeleton skeleton = walkerSkeleton(c.params.boneScale);
    const std::filesystem::path asf = "walker_" + actor + ".asf";
    const std::filesystem::path amc = "walker_" + actor + "_" + style + "_" + rep + ".amc";
    if (Status st = saveAsf(dir / asf, skeleton); !st) return st.error();
    Motion motion = walkerMotion(skeleton, c.params);
    motion.name = amc.stem().string();
    if (Status st = saveAmc(dir / amc, skeleton, motion); !st) return st.error();
    ManifestCell cell;
    cell.at = c.at;
    cell.motion = amc;
    cell.skeleton = asf;
    m.cells.push_back(cell);
  }
  if (Status st = m.validate(); !st) return st.error();
  return m;
}

std::filesystem::path builtinDatasetDir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    return std::filesystem::path(x) / "modemorph" / "builtin-walk";
  if (const char* h = std::getenv("HOME"); h && *h)
    return std::filesystem::path(h) / ".cache" / "modemorph" / "builtin-walk";
  return std::filesystem::temp_directory_path() / "modemorph-builtin-walk";
}

}  // namespace mm::app
