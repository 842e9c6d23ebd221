// Writing a clip by the output's extension, converting the skeleton form when needed:
// ".amc" (ASF-form skeletons as they are; BVH-form ones through bvhToAsf) and ".bvh" (through asfToBvh for
// ASF-form skeletons). `asfPath`, when not empty, also receives the skeleton the AMC refers to.
#pragma once

#include <filesystem>

#include "core/base/error.h"
#include "core/base/file_io.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm {

Status exportClip(const std::filesystem::path& path, const Skeleton& skeleton, const Motion& motion,
                  const WriteOptions& options = {}, const std::filesystem::path& asfPath = {});

}  // namespace mm
