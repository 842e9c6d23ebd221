// Weight vectors over a mode's labels from the command line: "mean", "bd" (one label), or "bd:0.5,tr:0.5"
// (labels not named get 0; weights need not sum to one: anything else extrapolates).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/error.h"

namespace mm::app {

Result<Eigen::VectorXd> parseWeights(const std::string& spec, const std::string& modeName,
                                     const std::vector<std::string>& labels);

}  // namespace mm::app
