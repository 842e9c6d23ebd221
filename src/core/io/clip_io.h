// Loading and saving clips by path: ASF skeletons, ASF/AMC pairs, AMC output, and the one dispatch point by file
// extension (loadAnyClip) that the command line uses. Formats plug in there.
#pragma once

#include <filesystem>
#include <optional>

#include "core/base/error.h"
#include "core/base/file_io.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm {

struct Clip {
  Skeleton skeleton;
  Motion motion;                       // 0 frames when only a skeleton was loaded
  std::filesystem::path skeletonFile;  // where each part was read from ("" when built in memory)
  std::filesystem::path motionFile;
};

Result<Skeleton> loadAsf(const std::filesystem::path& path);
Result<Motion> loadAmc(const std::filesystem::path& path, const Skeleton& skeleton, double fps = 120.0);
Result<Clip> loadAsfAmc(const std::filesystem::path& asfPath, const std::filesystem::path& amcPath, double fps = 120.0);

// Refuses a motion that does not fit the skeleton or holds non-finite values; writes atomically.
Status saveAmc(const std::filesystem::path& path, const Skeleton& skeleton, const Motion& motion,
               const WriteOptions& options = {});
Status saveAsf(const std::filesystem::path& path, const Skeleton& skeleton, const WriteOptions& options = {});

// The ASF of an AMC in the mocap layout: HDM_<actor>_*.amc -> <db>/asf/HDM_<actor>.asf, <subject>_<trial>.amc ->
// <db>/asf/<subject>.asf, looked for beside the AMC and in an `asf` folder of each ancestor folder.
Result<std::filesystem::path> pairedAsf(const std::filesystem::path& amcPath);

// Loads a clip by extension: "x.asf" (skeleton only, or with `second` = its AMC), "x.amc" (its ASF found by
// pairedAsf, or given as `second`), "x.bvh" (alone; its own frame rate, centimetres: loadBvh).
// Other extensions: an "unsupported extension" error.
Result<Clip> loadAnyClip(const std::filesystem::path& first, const std::optional<std::filesystem::path>& second,
                         double fps = 120.0);

// Lower-case extension with the dot (".amc"), for dispatch.
std::string lowerExtension(const std::filesystem::path& path);

}  // namespace mm
