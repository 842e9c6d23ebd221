// Each sub-command registers itself on the CLI11 app; its callback stores the exit code in `exitCode`.
#pragma once

#include <CLI/CLI.hpp>

namespace mm::app {

struct CommandContext {
  int exitCode = 0;
};

// Registers every sub-command (commands.cpp).
void addCommands(CLI::App& app, CommandContext& ctx);

void addManifestCommand(CLI::App& app, CommandContext& ctx);
void addModelCommands(CLI::App& app, CommandContext& ctx);  // build, synth
void addTableCommand(CLI::App& app, CommandContext& ctx);
void addDtwCommand(CLI::App& app, CommandContext& ctx);
void addFeaturesCommand(CLI::App& app, CommandContext& ctx);
// One function per sub-command (cmd_<name>.cpp).
void addInfoCommand(CLI::App& app, CommandContext& ctx);  // modemorph info
// `modemorph render`: PNG screenshots of a clip, offscreen (cmd_render.cpp).
void addRenderCommand(CLI::App& app, CommandContext& ctx);
void addConvertCommand(CLI::App& app, CommandContext& ctx);  // cmd_convert.cpp
void addPreprocessCommand(CLI::App& app, CommandContext& ctx);
// `modemorph report`: every table and figure of docs/results.md (cmd_report.cpp, report.h).
void addReportCommand(CLI::App& app, CommandContext& ctx);
void addCompareCommand(CLI::App& app, CommandContext& ctx);  // cmd_compare.cpp
void addHoldoutCommand(CLI::App& app, CommandContext& ctx);  // cmd_holdout.cpp
void addGuiCommand(CLI::App& app, CommandContext& ctx);
// The app on the default data set (`modemorph` without a command).
int runDefaultGui();

// A missing input file (or a folder given as one) is bad input (exit 1), not a usage error: `inputFile()` replaces
// CLI::ExistingFile on every file argument and throws InputFileError (a CLI::ParseError, so parsing stops there),
// which main() prints naming the file and turns into kExitBadInput.
class InputFileError : public CLI::ParseError {
 public:
  explicit InputFileError(std::string message) : CLI::ParseError("InputFileError", std::move(message), 1) {}
};
CLI::Validator inputFile();

}  // namespace mm::app
