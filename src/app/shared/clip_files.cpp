#include "app/shared/clip_files.h"

#include <algorithm>

#include "core/io/bvh.h"
#include "core/io/bvh_convert.h"

namespace mm::app {

Result<Clip> loadClipFile(const std::filesystem::path& first, const std::optional<std::filesystem::path>& second,
                          double fps) {
  if (lowerExtension(first) == ".bvh") {
    auto bvh = loadBvh(first);
    if (!bvh) return bvh.error();
    Clip c;
    c.skeleton = std::move(bvh->skeleton);
    c.motion = std::move(bvh->motion);
    if (c.motion.name.empty()) c.motion.name = first.stem().string();
    return c;
  }
  auto clip = loadAnyClip(first, second, fps);
  if (clip && clip->motion.name.empty()) clip->motion.name = (second ? *second : first).stem().string();
  return clip;
}

const ManifestCell* manifestCellAt(const Manifest& manifest, long cell) {
  for (const ManifestCell& c : manifest.cells)
    if (!c.missing && manifest.linearIndex(c.at) == cell) return &c;
  return nullptr;
}

std::vector<int> cellLabels(const Manifest& manifest, long cell) {
  std::vector<int> at(manifest.modes.size(), 0);
  for (size_t m = 0; m < manifest.modes.size(); ++m) {
    const long n = std::max<long>(1, static_cast<long>(manifest.modes[m].labels.size()));
    at[m] = static_cast<int>(cell % n);
    cell /= n;
  }
  return at;
}

Result<Clip> loadCellClip(const Manifest& manifest, int cell) {
  if (cell < 0 || static_cast<size_t>(cell) >= manifest.cellCount()) return makeError("no such cell");
  const ManifestCell* found = manifestCellAt(manifest, cell);
  if (!found)
    return makeError("cell " + manifest.describe(cellLabels(manifest, cell)) +
                     " has no clip in the manifest (it is estimated by completion)");
  const ManifestCell& c = *found;
  if (c.skeleton.empty()) return loadClipFile(manifest.resolve(c.motion), std::nullopt, manifest.sourceFps);
  return loadClipFile(manifest.resolve(c.skeleton), manifest.resolve(c.motion), manifest.sourceFps);
}

Result<std::vector<std::filesystem::path>> exportClip(const std::filesystem::path& path, const Skeleton& skeleton,
                                                      const Motion& motion) {
  const std::string ext = lowerExtension(path);
  std::vector<std::filesystem::path> written;
  if (ext == ".amc") {
    if (skeleton.convention != EulerConvention::kFirstInnermost)
      return makeError(path.string(), 0, 0, "this model's skeleton is BVH-form: export as .bvh");
    std::filesystem::path asf = path;
    asf.replace_extension(".asf");
    if (Status st = saveAsf(asf, skeleton); !st) return st.error();
    written.push_back(asf);
    if (Status st = saveAmc(path, skeleton, motion); !st) return st.error();
    written.push_back(path);
    return written;
  }
  if (ext == ".bvh") {
    if (skeleton.convention == EulerConvention::kFirstOutermost) {
      if (Status st = saveBvh(path, skeleton, motion); !st) return st.error();
    } else {
      auto bvh = asfToBvh(skeleton, motion);
      if (!bvh) return bvh.error();
      if (Status st = saveBvh(path, bvh->skeleton, bvh->motion); !st) return st.error();
    }
    written.push_back(path);
    return written;
  }
  return makeError(path.string(), 0, 0, "unknown export format '" + ext + "': use a path ending in .amc or .bvh");
}

DropPlan planDrop(const std::vector<std::filesystem::path>& paths) {
  DropPlan plan;
  std::vector<std::filesystem::path> asfs, amcs;
  for (const auto& p : paths) {
    const std::string ext = lowerExtension(p);
    if (ext == ".toml" || ext == ".mmm") {
      plan.manifests.push_back(p);
    } else if (ext == ".asf") {
      asfs.push_back(p);
    } else if (ext == ".amc") {
      amcs.push_back(p);
    } else if (ext == ".bvh") {
      plan.clips.emplace_back(p, std::nullopt);
    } else {
      plan.ignored.push_back(p);
    }
  }
  if (asfs.size() == 1) {
    for (const auto& amc : amcs) plan.clips.emplace_back(asfs[0], amc);
    if (amcs.empty()) plan.clips.emplace_back(asfs[0], std::nullopt);
  } else {
    for (const auto& amc : amcs) plan.clips.emplace_back(amc, std::nullopt);  // paired ASF found by name
    for (const auto& asf : asfs) plan.clips.emplace_back(asf, std::nullopt);
  }
  return plan;
}

}  // namespace mm::app
