#include "app/commands.h"

namespace mm::app {

void addCommands(CLI::App& app, CommandContext& ctx) {
  (void)app;
  (void)ctx;
}

}  // namespace mm::app
