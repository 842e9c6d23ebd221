// `modemorph features` driven through the real CLI11 parser: outputs, exit codes, errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/shared/exit_codes.h"
#include "core/base/file_io.h"
#include "support/test_data.h"

namespace mm::app {
namespace {

namespace fs = std::filesystem;

// Parses and runs `args` (without the program name); returns the exit code (usage errors: kExitUsage).
int run(std::vector<std::string> args) {
  CLI::App app{"modemorph"};
  CommandContext ctx;
  addCommands(app, ctx);
  std::reverse(args.begin(), args.end());  // CLI11 takes a reversed vector
  try {
    app.parse(args);
  } catch (const CLI::ParseError&) {
    return kExitUsage;
  }
  return ctx.exitCode;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "modemorph_cmd_features_test";
  fs::create_directories(dir);
  return dir / name;
}

TEST(CmdFeatures, WritesCsvAndPlotForAPairedAmc) {
  MM_REQUIRE_DATA();
  const fs::path amc = test::dataRoot() / "hdm05" / "amc" / "hopBothLegs1hops" / "HDM_bd_hopBothLegs1hops_001_120.amc";
  const fs::path csv = scratch("hop.csv"), png = scratch("hop.png");
  fs::remove(csv);
  fs::remove(png);
  ASSERT_EQ(run({"features", amc.string(), "-o", csv.string(), "--plot", png.string(), "--mass", "80"}), kExitOk);
  const Result<std::string> text = readFile(csv);
  ASSERT_TRUE(text);
  EXPECT_EQ(text->rfind("frame,time,com_x", 0), 0u);
  EXPECT_EQ(std::count(text->begin(), text->end(), '\n'), 83);  // header + 82 frames
  EXPECT_NE(text->find(",1\n"), std::string::npos);             // some frame in flight
  EXPECT_GT(fs::file_size(png), 1000u);
}

TEST(CmdFeatures, ExplicitSkeletonWorksToo) {
  MM_REQUIRE_DATA();
  const fs::path root = test::dataRoot() / "cmu";
  const fs::path csv = scratch("49.csv");
  EXPECT_EQ(
      run({"features", (root / "asf" / "49.asf").string(), (root / "amc" / "49_18.amc").string(), "-o", csv.string()}),
      kExitOk);
}

TEST(CmdFeatures, BadInputsGiveTheirExitCodes) {
  const fs::path csv = scratch("bad.csv");
  EXPECT_EQ(run({"features", "/nonexistent/x.amc", "-o", csv.string()}), kExitUsage);
  // An AMC whose skeleton cannot be found from the mocap layout.
  const fs::path lone = scratch("lonely_01.amc");
  ASSERT_TRUE(writeFileAtomic(lone, ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 0 0 0 0\n"));
  EXPECT_EQ(run({"features", lone.string(), "-o", csv.string()}), kExitBadInput);
  EXPECT_EQ(run({"features", lone.string()}), kExitUsage);  // -o is required
}

}  // namespace
}  // namespace mm::app
