// Manifests as TOML files (toml++). Every error names the file, the line and column of the offending value
// and what was expected. Cell paths are relative to the data root unless absolute.
//
//   name = "hdm05-reach"
//   representation = "euler"        # or "quaternion"
//   arrangement = "frame-dof"       # or "data"
//   fps = 30
//   source_fps = 120
//   body_mass = 75
//   reference = ["bd", "grabHighR", "1"]
//   [[mode]]  name = "actor"   labels = ["bd", "bk"]     (one table per natural mode, in order)
//   [alignment]  method = "dtw"  features = "com_acc,feet_acc:2,hands_acc"  algorithm = "imdtw"  radius = 8  window = 4
//   [preprocess] filter = true  filter_width = 5  normalize = true
//   [[cell]]  at = ["bd", "grabHighR", "1"]  motion = "hdm05/amc/..."  skeleton = "hdm05/asf/HDM_bd.asf"
// Sparse data sets: a combination of labels with no [[cell]], or [[cell]] at = [...] missing = true, is an empty
// cell that the model estimates by low-rank completion, tuned by (all optional)
//   [completion] ranks = [4, 2, 3]  tolerance = 1e-5  max_iterations = 500  center = false
// (ranks: one per natural mode, or frames, dofs and then one per natural mode; default: core/morph/morph_completion.h).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "core/base/error.h"
#include "core/dataset/manifest.h"

namespace mm::app {

// Parses and validates. `dataRoot` resolves relative paths (a `data_root` key in the file overrides it).
Result<Manifest> parseManifest(std::string_view text, const std::string& fileName,
                               const std::filesystem::path& dataRoot);
Result<Manifest> readManifest(const std::filesystem::path& path, const std::filesystem::path& dataRoot);

// Writes the manifest as TOML (cells by label, paths as stored).
std::string writeManifest(const Manifest& manifest);

}  // namespace mm::app
