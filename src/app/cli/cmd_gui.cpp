// `modemorph gui [MANIFEST] [--frames N --screenshot out.png --size WxH --set mode=label:w,... --input script
// --offscreen]`.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/gui/gui_app.h"
#include "app/shared/exit_codes.h"

namespace mm::app {
namespace {

bool parseSize(const std::string& text, int& w, int& h) {
  char x = 0;
  return std::sscanf(text.c_str(), "%d%c%d", &w, &x, &h) == 3 && (x == 'x' || x == 'X') && w >= 64 && h >= 64 &&
         w <= 8192 && h <= 8192;
}

}  // namespace

void addGuiCommand(CLI::App& app, CommandContext& ctx) {
  auto options = std::make_shared<GuiOptions>();
  auto size = std::make_shared<std::string>("1280x720");
  auto manifest = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("gui", "Open the interactive app (the default when no command is given)");
  cmd->add_option("manifest", *manifest,
                  "Data set manifest (.toml) or model file (.mmm); default: assets/datasets/hdm05-reach.toml when the "
                  "data is present, "
                  "else the built-in walking set")
      ->check(inputFile());
  cmd->add_flag("--builtin", options->builtin, "Use the built-in walking data set");
  cmd->add_option("--frames", options->frames, "Headless: run N frames, then exit")->check(CLI::Range(1, 1000000));
  cmd->add_option("--screenshot", options->screenshot, "Headless: write the last frame as PNG");
  cmd->add_option("--size", *size, "Window or offscreen size, WxH");
  cmd->add_option("--set", options->sets, "Weights before the first frame: MODE=LABEL:W[,LABEL:W...] (repeatable)");
  cmd->add_option("--tab", options->tab, "Panel tab to open: morph, truncation, dtw, plots, files");
  cmd->add_option("--input", options->inputScript,
                  "Replay window events from a script (FRAME move|press|release|drag|scroll|key|drop ..., one a line)");
  cmd->add_flag("--offscreen", options->offscreen, "Render on OSMesa (no display needed)");
  cmd->callback([&ctx, options, size, manifest] {
    GuiOptions o = *options;
    o.manifest = *manifest;
    if (!parseSize(*size, o.width, o.height)) {
      std::fprintf(stderr, "modemorph gui: --size expects WxH between 64 and 8192, got '%s'\n", size->c_str());
      ctx.exitCode = kExitUsage;
      return;
    }
    if (!o.screenshot.empty() && o.frames <= 0) o.frames = 1;
    ctx.exitCode = runGui(o);
  });
}

int runDefaultGui() { return runGui(GuiOptions{}); }

}  // namespace mm::app
