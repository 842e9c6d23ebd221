// The report section on time alignment (beyond the paper): for every set, how far the key events of the hands,
// feet and head (core/align/key_events.h) spread over the aligned cells, after linear time normalisation and
// after the set's own alignment, with E of the data mode at a few ranks (core/studies/alignment_study.h).
#include <cstdio>

#include "app/report/report_sections.h"
#include "app/shared/terminal_progress.h"
#include "core/studies/alignment_study.h"

namespace mm::app {

namespace {

Result<SectionOutput> runAlignment(ReportContext& ctx) {
  SectionOutput out;
  std::string md =
      "A good time warp puts corresponding moments on the same frame: the frame where a hand is highest, where a "
      "foot is fastest. Per set, every observed cell's aligned clip gives its key events (the highest, lowest and "
      "fastest frame of each hand, foot and the head; first foot landing and last lift-off where a foot leaves "
      "the floor), and the table gives the standard deviation of each event's frame over the cells, as a "
      "fraction of the timeline, for linear time normalisation, for the set's own alignment and for DTW on a few "
      "other feature sets (the variant whose events spread least is marked), with E of the data mode truncated "
      "to ranks 1, 5 and 10. Smaller spreads mean better-aligned events.\n\n";
  for (const std::string& manifest : reportDataSets(ctx.quick())) {
    auto model = ctx.model(manifest);
    if (!model) return model.error();
    std::fprintf(stderr, "  alignment study of %s\n", dataSetName(manifest).c_str());
    auto study =
        studyAlignment((*model)->manifest(), {1, 5, 10}, candidateAlignmentFeatures(), terminalProgress("  alignment"));
    if (!study) return study.error();
    const std::string file = "alignment-" + dataSetName(manifest) + ".md";
    const std::string text = alignmentStudyMarkdown(*study);
    if (Status s = ctx.writeText(file, text, out); !s) return s.error();
    out.commands.push_back(ctx.cli() + " table " + manifest + " --md " + ctx.outArg() + "/" + dataSetName(manifest) +
                           ".md --alignment-md " + ctx.outArg() + "/" + file);
    out.data.push_back(manifest);
    md += text + "\n";
  }
  out.markdown = md;
  return out;
}

}  // namespace

ReportSection alignmentSection() {
  return {"alignment", "Time alignment measured by key events (beyond the paper)",
          "alignment-<set>.md: the spread of key events over the aligned cells, linear against the set's alignment",
          runAlignment};
}

}  // namespace mm::app
