// Which source cells a blend draws on, how they are named and coloured: shared by the GUI's overlay, the
// command-line render and the report, so that all three show the same originals in the same colours.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <glm/vec3.hpp>

#include "core/morph/morph_model.h"

namespace mm::app {

// Cells whose weight product is not zero (the originals the synthetic motion blends), largest weight first.
std::vector<int> blendedCells(const MorphModel& model, const std::vector<Eigen::VectorXd>& weights);
// The labels of a cell, one per natural mode ("bd grabHighR 1"), or "?" when no manifest cell has that index.
std::string cellName(const MorphModel& model, int cell);

// Colour of the k-th original in the overlay (paper Figures 7-9: red, orange, then others).
glm::vec3 originalColour(int k);

// At most this many originals are drawn beside the synthesized figure.
inline constexpr int kMaxOverlay = 5;

}  // namespace mm::app
