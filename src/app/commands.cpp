#include "app/commands.h"

namespace mm::app {

void addCommands(CLI::App& app, CommandContext& ctx) {
  addInfoCommand(app, ctx);
}

}  // namespace mm::app
