// `modemorph render` driven in-process through the CLI11 app: files written, numbering, exit codes.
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

// Runs `modemorph render ARGS...`; returns the exit code (kExitUsage when CLI11 rejects the line).
int run(std::vector<std::string> args) {
  args.insert(args.begin(), "render");
  return test::runModemorph(args);
}

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / ("modemorph-render-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string asf() { return (test::dataRoot() / "cmu/asf/35.asf").string(); }
std::string amc() { return (test::dataRoot() / "cmu/amc/35_01.amc").string(); }

TEST(RenderCommand, WritesOnePngOfTheRequestedSize) {
  MM_REQUIRE_DATA();
  const fs::path out = tempDir() / "one.png";
  ASSERT_EQ(run({asf(), amc(), "--frame", "40", "-o", out.string(), "--size", "160x90", "--onion", "1"}), kExitOk);
  auto img = render::readPng(out);
  ASSERT_TRUE(img.ok()) << img.error().what();
  EXPECT_EQ(img->width, 160);
  EXPECT_EQ(img->height, 90);
  fs::remove_all(out.parent_path());
}

TEST(RenderCommand, NumbersTheFilesOfARange) {
  MM_REQUIRE_DATA();
  const fs::path dir = tempDir();
  ASSERT_EQ(run({amc(), "--frames", "10:30:10", "-o", (dir / "shot.png").string(), "--size", "64x48", "--follow",
                 "--camera", "90,10", "--contacts", "--trail", "lhand"}),
            kExitOk);
  for (const char* name : {"shot_0001.png", "shot_0002.png", "shot_0003.png"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  EXPECT_FALSE(fs::exists(dir / "shot_0004.png"));
  fs::remove_all(dir);
}

TEST(RenderCommand, BadArgumentsAndInputsHaveDistinctExitCodes) {
  MM_REQUIRE_DATA();
  const std::string out = (tempDir() / "x.png").string();
  EXPECT_EQ(run({asf(), amc(), "--size", "wide", "-o", out}), kExitUsage);
  EXPECT_EQ(run({asf(), amc(), "--camera", "1", "-o", out}), kExitUsage);
  EXPECT_EQ(run({asf(), amc(), "--frames", "5", "-o", out}), kExitUsage);
  EXPECT_EQ(run({asf(), amc(), "--frame", "100000", "-o", out}), kExitBadInput);
  EXPECT_EQ(run({asf(), amc(), "--trail", "nosuchjoint", "-o", out}), kExitBadInput);
  EXPECT_EQ(run({asf(), "/nonexistent/missing.amc", "-o", out}), kExitBadInput);
  EXPECT_EQ(run({asf(), amc(), "-o", "/nonexistent-dir/x.png", "--size", "32x32"}), kExitWriteFailed);
  EXPECT_EQ(run({asf(), amc(), "-o", amc(), "--size", "32x32"}), kExitWriteFailed);  // never overwrites an input
  fs::remove_all(fs::path(out).parent_path());
}

// --mark
TEST(RenderCommand, MarksFlightOnAHopAndRejectsUnknownMarks) {
  MM_REQUIRE_DATA();
  const fs::path dir = tempDir();
  const std::string hopAsf = (test::dataRoot() / "hdm05/asf/HDM_bd.asf").string();
  const std::string hopAmc =
      (test::dataRoot() / "hdm05/amc/hopBothLegs1hops/HDM_bd_hopBothLegs1hops_001_120.amc").string();
  ASSERT_EQ(run({hopAsf, hopAmc, "--frames", "0:80:40", "-o", (dir / "hop.png").string(), "--size", "96x64", "--mark",
                 "flight,contacts"}),
            kExitOk);
  EXPECT_TRUE(fs::exists(dir / "hop_0001.png"));
  EXPECT_EQ(run({hopAsf, hopAmc, "-o", (dir / "x.png").string(), "--mark", "jumps"}), kExitUsage);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mm::app
