#include "app/commands.h"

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
  addCompareCommand(app, ctx);  // decomp
#ifdef MODEMORPH_HAS_GUI
  addGuiCommand(app, ctx);
#endif
}

}  // namespace mm::app
