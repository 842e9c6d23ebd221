// PNG files through Debian's stb (libstb): written atomically (temporary file + rename), read for tests.
#pragma once

#include <filesystem>

#include "core/base/error.h"
#include "core/base/file_io.h"
#include "core/plot/image.h"

namespace mm::render {

Status writePng(const std::filesystem::path& path, const Image& image, const WriteOptions& options = {});
Result<Image> readPng(const std::filesystem::path& path);

}  // namespace mm::render
