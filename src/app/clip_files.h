// Clip files for the app: loading what the user drops (ASF/AMC pairs, AMC with its paired ASF, BVH), loading
// a manifest cell's original clip, and exporting a synthesized clip as AMC (+ its ASF) or BVH, atomically.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/clip_io.h"
#include "core/error.h"
#include "core/manifest.h"

namespace mm::app {

// ".bvh" through the BVH reader, everything else through loadAnyClip.
Result<Clip> loadClipFile(const std::filesystem::path& first, const std::optional<std::filesystem::path>& second,
                          double fps);
// The original (unaligned) clip of a manifest cell, at its source rate.
Result<Clip> loadCellClip(const Manifest& manifest, int cell);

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
