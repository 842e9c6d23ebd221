#include "render/png.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

namespace mm::render {
namespace {

TEST(Png, RoundTrip) {
  Image img(7, 3, {10, 20, 30});
  img.set(6, 2, {255, 0, 128});
  const auto path = std::filesystem::temp_directory_path() / ("modemorph-png-" + std::to_string(::getpid()) + ".png");
  ASSERT_TRUE(writePng(path, img).ok());
  auto back = readPng(path);
  ASSERT_TRUE(back.ok()) << back.error().what();
  EXPECT_EQ(back->width, 7);
  EXPECT_EQ(back->height, 3);
  EXPECT_EQ(back->pixels, img.pixels);
  std::filesystem::remove(path);
}

TEST(Png, GarbageIsAnError) {
  const auto path = std::filesystem::temp_directory_path() / ("modemorph-bad-" + std::to_string(::getpid()) + ".png");
  ASSERT_TRUE(writeFileAtomic(path, "not a png").ok());
  auto r = readPng(path);
  EXPECT_FALSE(r.ok());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace mm::render
