#include "render/png.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <string>

namespace mm::render {

namespace {
void appendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<size_t>(size));
}
}  // namespace

Status writePng(const std::filesystem::path& path, const Image& image, const WriteOptions& options) {
  if (image.width <= 0 || image.height <= 0) return makeError(path.string(), 0, 0, "cannot write an empty image");
  std::string bytes;
  if (!stbi_write_png_to_func(appendBytes, &bytes, image.width, image.height, 3, image.pixels.data(), image.width * 3))
    return makeError(path.string(), 0, 0, "PNG encoding failed");
  return writeFileAtomic(path, bytes, options);
}

Result<Image> readPng(const std::filesystem::path& path) {
  auto data = readFile(path);
  if (!data) return data.error();
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(data->data()),
                                            static_cast<int>(data->size()), &w, &h, &n, 3);
  if (!px) return makeError(path.string(), 0, 0, std::string("not a readable PNG: ") + stbi_failure_reason());
  Image img;
  img.width = w;
  img.height = h;
  img.pixels.assign(px, px + static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
  stbi_image_free(px);
  return img;
}

}  // namespace mm::render
