// Which frame features DTW compares, and how they are computed (paper section 3.2/3.3).
//
// A feature set is written `com_acc,feet_acc:2,hands_acc`: comma-separated names, each with an optional weight
// after a colon (default 1). Names:
//   com_pos, com_vel, com_acc        whole-body centre of mass (physics)
//   angmom                           segment angular momentum (physics)
//   hands_pos/vel/acc, feet_pos/vel/acc   kinematic, in the root-heading frame (kinematic_features.h)
//   rotations                        joint rotations (rotation vectors of the local rotations)
// A FeatureExtractor maps each name to a function of (skeleton, motion) giving frames x dims; the physics features
// plug in through registerFeature (physics_dtw_features.cpp), so DTW does not depend on where a feature comes from.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/error.h"
#include "core/motion/kinematics.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm {

struct FeatureSpec {
  std::string name;
  double weight = 1.0;
};

struct FeatureSet {
  std::vector<FeatureSpec> features;
};

// Every name parseFeatureSet accepts, in a fixed order.
const std::vector<std::string>& knownFeatureNames();

// Parses `name[:weight],...`. Errors name the offending item with its 1-based column in `text`;
// `source` labels the error (e.g. "--features").
Result<FeatureSet> parseFeatureSet(std::string_view text, std::string_view source = "features");
std::string formatFeatureSet(const FeatureSet& set);

// One raw feature of one clip: frames x dims, with its weight.
struct FeatureBlock {
  std::string name;
  double weight = 1.0;
  RowMatrix values;
};

using FeatureFunction = std::function<Result<RowMatrix>(const Skeleton&, const Motion&)>;
// A feature computed from the clip's poses (kinematics.h poseTrack): extract() computes them once for all such
// features of a set.
using PoseFeatureFunction =
    std::function<Result<RowMatrix>(const Skeleton&, const Motion&, const std::vector<Pose>& poses)>;

class FeatureExtractor {
 public:
  // Replaces any function already registered under `name`.
  void registerFeature(const std::string& name, FeatureFunction fn);
  void registerPoseFeature(const std::string& name, PoseFeatureFunction fn);
  bool has(const std::string& name) const { return functions_.count(name) != 0 || poseFunctions_.count(name) != 0; }
  Result<RowMatrix> compute(const std::string& name, const Skeleton& skeleton, const Motion& motion) const;
  // Every feature of `set`, in order; the first failure is returned.
  Result<std::vector<FeatureBlock>> extract(const FeatureSet& set, const Skeleton& skeleton,
                                            const Motion& motion) const;

 private:
  Result<RowMatrix> computeWith(const std::string& name, const Skeleton& skeleton, const Motion& motion,
                                const std::vector<Pose>* poses) const;

  std::map<std::string, FeatureFunction> functions_;
  std::map<std::string, PoseFeatureFunction> poseFunctions_;
};

// com_pos, com_vel, com_acc (whole-body CoM, heading frame; com_pos relative to the root's floor point) and
// angmom (angular momentum of every body segment, heading frame) from physics_features.h.
void registerPhysicsFeatures(FeatureExtractor& extractor);

// The extractor with every feature of knownFeatureNames (kinematic and physics).
FeatureExtractor defaultFeatureExtractor();

}  // namespace mm
