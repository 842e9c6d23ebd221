// Runs `modemorph ARGS...` in the test process (the app's commands, no new process) and returns its exit code:
// a CLI11 parse error is a usage error (exit 2), as in main.cpp.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/shared/exit_codes.h"

namespace mm::test {

inline int runModemorph(const std::vector<std::string>& args) {
  CLI::App app{"modemorph"};
  app::CommandContext ctx;
  app::addCommands(app, ctx);
  std::vector<const char*> argv = {"modemorph"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), const_cast<char**>(argv.data()));
  } catch (const CLI::ParseError&) {
    return app::kExitUsage;
  }
  return ctx.exitCode;
}

}  // namespace mm::test
