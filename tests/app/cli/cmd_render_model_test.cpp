// `modemorph render MODEL --weights ...` driven in-process: a blend of the tiny test set rendered to PNG, the
// frame range numbered, and distinct exit codes for bad weights, options meant for clips, and missing originals.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/shared/exit_codes.h"
#include "render/png.h"
#include "support/run_command.h"
#include "support/test_data.h"

namespace mm::app {
namespace {

namespace fs = std::filesystem;

int run(std::vector<std::string> args) {
  args.insert(args.begin(), "render");
  args.push_back("--data");
  args.push_back(test::dataRoot().string());
  return test::runModemorph(args);
}

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / ("modemorph-render-model-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string tiny() { return test::fixture("app-tiny-reach.toml").string(); }

TEST(RenderModelCommand, WritesTheBlendWithItsOriginals) {
  MM_REQUIRE_DATA();
  const fs::path dir = tempDir();
  ASSERT_EQ(run({tiny(), "--weights", "style=grabHighR:0.5,depositFloorR:0.5;actor=bd", "--frame", "30",
                 "--with-originals", "--size", "96x64", "--samples", "0", "-o", (dir / "blend.png").string()}),
            kExitOk);
  auto img = render::readPng(dir / "blend.png");
  ASSERT_TRUE(img.ok()) << img.error().what();
  EXPECT_EQ(img->width, 96);
  ASSERT_EQ(run({tiny(), "--weights", "actor=bk", "--weights", "style=depositFloorR", "--frames", "0:20:10", "--size",
                 "64x48", "--samples", "0", "-o", (dir / "range.png").string()}),
            kExitOk);
  for (const char* name : {"range_0001.png", "range_0002.png", "range_0003.png"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  fs::remove_all(dir);
}

TEST(RenderModelCommand, BadWeightsAndOptionsHaveDistinctExitCodes) {
  MM_REQUIRE_DATA();
  const fs::path dir = tempDir();
  const std::string out = (dir / "x.png").string();
  EXPECT_EQ(run({tiny(), "--weights", "style", "-o", out}), kExitUsage);          // no mode=
  EXPECT_EQ(run({tiny(), "--onion", "2", "-o", out}), kExitUsage);                // for clips only
  EXPECT_EQ(run({tiny(), "--weights", "style=walk", "-o", out}), kExitBadInput);  // unknown label
  EXPECT_EQ(run({tiny(), "--weights", "mood=happy", "-o", out}), kExitBadInput);  // unknown mode
  EXPECT_EQ(run({tiny(), "--frame", "1000", "-o", out}), kExitBadInput);          // outside the clip
  EXPECT_EQ(run({tiny(), "--size", "32x32", "-o", tiny()}), kExitWriteFailed);    // never over an input
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mm::app
