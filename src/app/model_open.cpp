#include "app/model_open.h"

#include "app/manifest_toml.h"
#include "app/terminal_progress.h"
#include "core/clip_io.h"
#include "core/data_root.h"

namespace mm::app {

std::filesystem::path dataRootOr(const std::string& option) {
  return option.empty() ? defaultDataRoot() : std::filesystem::path(option);
}

bool isModelPath(const std::filesystem::path& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".mmm" || ext == ".toml";
}

Result<MorphModel> openModel(const std::filesystem::path& path, const std::string& dataRoot, bool quiet) {
  if (lowerExtension(path) == ".toml") {
    auto m = readManifest(path, dataRootOr(dataRoot));
    if (!m) return m.error();
    return buildMorphModel(*m, quiet ? ProgressFn{} : terminalProgress("building"));
  }
  return MorphModel::load(path);
}

}  // namespace mm::app
