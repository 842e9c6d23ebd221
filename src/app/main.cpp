// modemorph: morph human motion along its natural modes. The sub-commands live in cmd_*.cpp.
#include <cstdio>
#include <exception>

#include "app/cli/commands.h"
#include "app/shared/exit_codes.h"

int main(int argc, char** argv) {
  CLI::App app{"modemorph: multi-mode (tensor) representation, alignment and morphing of motion capture"};
  app.require_subcommand(0, 1);
  mm::app::CommandContext ctx;
  mm::app::addCommands(app, ctx);
  try {
    app.parse(argc, argv);
  } catch (const mm::app::InputFileError& e) {  // a missing input: bad input, not a usage error
    std::fprintf(stderr, "modemorph: %s\n", e.what());
    return mm::app::kExitBadInput;
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? mm::app::kExitOk : mm::app::kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "modemorph: internal error: %s\n", e.what());
    return mm::app::kExitInternal;
  }
  if (app.get_subcommands().empty()) {
    return mm::app::runDefaultGui();  // no command: the interactive app on the default data set
  }
  return ctx.exitCode;
}
