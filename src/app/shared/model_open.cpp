#include "app/shared/model_open.h"

#include "app/shared/manifest_toml.h"
#include "app/shared/terminal_progress.h"
#include "core/dataset/data_root.h"
#include "core/io/clip_io.h"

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
