// Reading whole files and writing outputs safely: to a temporary file in the same folder, then renamed,
// so a failed write leaves any earlier file intact; an input is never overwritten unless allowed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/error.h"

namespace mm {

// Inputs larger than this are refused before any memory is spent (1 GiB).
inline constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t{1} << 30;

Result<std::string> readFile(const std::filesystem::path& path);

struct WriteOptions {
  bool force = false;                         // allow replacing an existing file that is one of `inputs`
  std::vector<std::filesystem::path> inputs;  // files this command read: never replaced unless `force`
};

// Writes `content` to `path` atomically (temporary file + rename).
Status writeFileAtomic(const std::filesystem::path& path, std::string_view content, const WriteOptions& options = {});

}  // namespace mm
