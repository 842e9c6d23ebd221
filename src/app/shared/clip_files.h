// Clip files for the app: loading what the user drops (ASF/AMC pairs, AMC with its paired ASF, BVH), loading
// a manifest cell's original clip, and exporting a synthesized clip as AMC (+ its ASF) or BVH, atomically.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/dataset/manifest.h"
#include "core/io/clip_io.h"

namespace mm::app {

// ".bvh" through the BVH reader, everything else through loadAnyClip.
Result<Clip> loadClipFile(const std::filesystem::path& first, const std::optional<std::filesystem::path>& second,
                          double fps);
// The original (unaligned) clip of a cell, at its source rate. `cell` is the model's linear cell index (mode 0
// fastest, as MorphModel::alignedClip takes it), not a position in manifest.cells (a manifest may list its cells
// in any order and leave some out: those have no clip and give an error).
Result<Clip> loadCellClip(const Manifest& manifest, int cell);
// The manifest cell at a linear index, or null when the manifest leaves that cell empty.
const ManifestCell* manifestCellAt(const Manifest& manifest, long cell);
// The label index per natural mode of a linear cell index (mode 0 fastest).
std::vector<int> cellLabels(const Manifest& manifest, long cell);

// Writes the clip by the path's extension: ".amc" (and the skeleton as "<stem>.asf" beside it) or ".bvh".
// Returns the paths written.
Result<std::vector<std::filesystem::path>> exportClip(const std::filesystem::path& path, const Skeleton& skeleton,
                                                      const Motion& motion);

// Groups dropped paths into loads: each ".toml" is a manifest, an ".asf" with ".amc"s pairs with them, an ".amc"
// alone finds its ASF, a ".bvh" stands alone. Unknown extensions are reported in `ignored`.
struct DropPlan {
  std::vector<std::filesystem::path> manifests;
  std::vector<std::pair<std::filesystem::path, std::optional<std::filesystem::path>>> clips;  // (first, second)
  std::vector<std::filesystem::path> ignored;
};
DropPlan planDrop(const std::vector<std::filesystem::path>& paths);

}  // namespace mm::app
