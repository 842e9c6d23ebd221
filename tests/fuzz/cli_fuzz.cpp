// libFuzzer target for the command-line option parser: the real CLI11 app with every sub-command
// (app::addCommands), argv split from the input at NUL bytes (the first piece is a sub-command name picked by its
// first byte, so mutations reach every sub-command). No command runs: each sub-command gets a parse-complete
// callback that throws ParsedOnly, which CLI11 calls after the sub-command's options are converted, validated and
// checked for requirements and before its own callback (the command). The command callbacks are kept: they own the
// option targets (replacing them, as this harness first did, freed those targets: a use-after-free in the harness).
// Parse errors (CLI::ParseError) are the expected outcome for bad arguments; any other exception is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/cli/commands.h"

namespace {

struct ParsedOnly {};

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
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    sub->parse_complete_callback([] { throw ParsedOnly{}; });
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError&) {
    // a usage error: what bad arguments should give
  } catch (const ParsedOnly&) {
    // the arguments parsed; the command was not run
  }
  if (ctx.exitCode != 0) std::abort();  // a command ran
  return 0;
}
