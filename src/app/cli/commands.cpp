#include "app/cli/commands.h"

#include <filesystem>
#include <system_error>

namespace mm::app {

void addCommands(CLI::App& app, CommandContext& ctx) {
  addManifestCommand(app, ctx);
  addModelCommands(app, ctx);
  addTableCommand(app, ctx);
  addDtwCommand(app, ctx);
  addFeaturesCommand(app, ctx);
  addInfoCommand(app, ctx);
  addRenderCommand(app, ctx);
  addConvertCommand(app, ctx);
  addPreprocessCommand(app, ctx);
  addReportCommand(app, ctx);
  addCompareCommand(app, ctx);
  addHoldoutCommand(app, ctx);
  addGuiCommand(app, ctx);
}

CLI::Validator inputFile() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        std::error_code ec;
        const auto status = std::filesystem::status(path, ec);
        if (!std::filesystem::exists(status)) throw InputFileError(path + ": cannot open: file does not exist");
        if (std::filesystem::is_directory(status)) throw InputFileError(path + ": is a folder, expected a file");
        return {};
      },
      "FILE");
}

}  // namespace mm::app
