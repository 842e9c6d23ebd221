// Opening a model for the commands that synthesise (synth, render, report): a saved model file (.mmm) or a
// manifest (.toml) built on the spot (with its aligned originals, so errors and original clips are known).
#pragma once

#include <filesystem>
#include <string>

#include "core/base/error.h"
#include "core/morph/morph_model.h"

namespace mm::app {

// The data root of a command: `option` when given, else $MODEMORPH_DATA or ../shared/mocap.
std::filesystem::path dataRootOr(const std::string& option);

// True for a path the model commands accept (.mmm or .toml).
bool isModelPath(const std::filesystem::path& path);

// A model from a .mmm file, or built from a .toml manifest (progress bar on standard error unless `quiet`).
Result<MorphModel> openModel(const std::filesystem::path& path, const std::string& dataRoot, bool quiet);

}  // namespace mm::app
