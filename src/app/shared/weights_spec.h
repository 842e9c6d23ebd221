// Weight vectors over a mode's labels from the command line: "mean", "bd" (one label), or "bd:0.5,tr:0.5"
// (labels not named get 0; weights need not sum to one: anything else extrapolates).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/dataset/manifest.h"

namespace mm::app {

Result<Eigen::VectorXd> parseWeights(const std::string& spec, const std::string& modeName,
                                     const std::vector<std::string>& labels);

// `--weights` assignments "mode=spec", each possibly several joined by ';' ("style=a:0.5,b:0.5;actor=bd"), into
// `byMode` (a later one replaces an earlier one of the same mode). An item without '=' is a usage error.
Status splitWeightAssignments(const std::vector<std::string>& assignments, std::map<std::string, std::string>& byMode);

// One weight vector per natural mode of a model, in mode order: the spec named for that mode, else "mean".
// A non-empty spec for a mode the model lacks is an error naming the mode.
Result<std::vector<Eigen::VectorXd>> modeWeights(const std::vector<NaturalMode>& modes,
                                                 const std::map<std::string, std::string>& byMode);

}  // namespace mm::app
