// Weights of the natural modes' labels for synthesis (pure logic): interpolation keeps each mode's weights
// summing to one (moving one slider rescales the others), extrapolation leaves them free; presets; the
// `--set style=grabHighR:0.5,depositFloorR:0.5` script syntax.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/error.h"

namespace mm::app {

enum class WeightMode { kInterpolate, kExtrapolate };

// Sets w[index] = value. Interpolation: the other weights are rescaled so the sum stays one (when they sum to
// zero they share the rest equally); extrapolation: the others are untouched.
void setWeight(Eigen::VectorXd& w, int index, double value, WeightMode mode);
// Rescales to sum one (equal weights when the sum is ~0).
void normalize(Eigen::VectorXd& w);

Eigen::VectorXd oneHot(int n, int index);
Eigen::VectorXd meanWeights(int n);
// Halfway between labels a and b (0.5 each; 1 when a == b).
Eigen::VectorXd halfway(int n, int a, int b);

// One scripted assignment: mode name, then label -> weight pairs.
struct WeightScript {
  std::string mode;
  std::vector<std::pair<std::string, double>> values;
};
// Parses "style=grabHighR:0.5,depositFloorR:0.5"; errors name the column.
Result<WeightScript> parseWeightScript(std::string_view text);

// Applies a script to weights of a mode with the given labels (labels not listed get 0). Unknown labels are an
// error naming them.
Status applyWeightScript(const WeightScript& script, const std::vector<std::string>& labels, Eigen::VectorXd& w);

}  // namespace mm::app
