// libFuzzer target for the command-line option parser: the real CLI11 app with every sub-command
// (app::addCommands), argv split from the input at NUL bytes (the first piece is a sub-command name picked by its
// first byte, so mutations reach every sub-command). No command runs: each sub-command's callback is replaced by
// a no-op after registration, so only parsing, conversions and checks (IsMember, ranges, ExistingFile) happen.
// Parse errors (CLI::ParseError) are the expected outcome for bad arguments; any other exception is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/commands.h"

namespace {

const char* const kCommands[] = {"manifest", "build", "synth", "table", "dtw", "features", "info", "--help", ""};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 4096) return 0;
  std::vector<std::string> args{"modemorph"};
  const std::string cmd = kCommands[data[0] % (sizeof kCommands / sizeof *kCommands)];
  if (!cmd.empty()) args.push_back(cmd);
  std::string cur;
  for (std::size_t i = 1; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(cur);
      cur.clear();
    } else {
      cur += static_cast<char>(data[i]);
    }
  }
  if (size > 1) args.push_back(cur);
  if (args.size() > 64) return 0;

  CLI::App app{"modemorph"};
  app.require_subcommand(0, 1);
  mm::app::CommandContext ctx;
  mm::app::addCommands(app, ctx);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) sub->callback([] {});
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError&) {
    // a usage error: what bad arguments should give
  }
  if (ctx.exitCode != 0) std::abort();  // a command ran
  return 0;
}
