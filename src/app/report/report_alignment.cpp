// The report section on time alignment (beyond the paper): for every set, how far the key events of the hands,
// feet and head (core/align/key_events.h) spread over the aligned cells, after linear time normalisation and
// after the paper's alignment and the chosen one, with E of the data mode at a few ranks
// (core/studies/alignment_study.h).
#include <cstdio>

#include "app/report/report_sections.h"
#include "app/shared/terminal_progress.h"
#include "core/studies/alignment_study.h"

namespace mm::app {

namespace {

Result<SectionOutput> runAlignment(ReportContext& ctx) {
  SectionOutput out;
  std::string md =
      "A good time warp puts corresponding moments on the same frame: the frame where a hand reaches the top of "
      "its path, where a foot is fastest. Per set, every observed cell's aligned clip gives its key events (each "
      "hand, foot and the head entering and leaving the top or bottom quarter of its height range, its fastest "
      "frame, the first foot landing and last lift-off), and the tables give the standard deviation of each "
      "event's frame over the cells of a style, as a fraction of the timeline, averaged over the events every "
      "variant has, with the feature distance of the aligned cells (the paper's distance and features, each cell "
      "against its style's mean at the same frame) and E of the data mode truncated to ranks 1, 5 and 10. The rows: no "
      "alignment (frame k of "
      "every clip at frame k), linear time normalisation, the paper's alignment (every clip onto the reference "
      "take with `com_acc,feet_acc:2,hands_acc`), and DTW with the feature set of the chosen alignment (of the "
      "candidate with the least spread when the paper's is kept) onto the reference take, onto each style's own "
      "take and onto a template averaged from the style's takes (DTW barycenter averaging), each style's "
      "timeline then stretched linearly onto the reference's length. `modemorph manifest` tries five "
      "feature sets, each onto the reference take, per style and as mean template, and writes the least spread "
      "whose E is at every rank within 1% of the paper's (the shipped manifests are written so: "
      "scripts/regenerate-manifests.sh). The candidates limit the path's slope to 1/3..3 (`max_run 2`), centre "
      "the feature windows on their frame and average the warp times over 5 frames; "
      "tests/core/morph/known_warp_test.cpp checks on takes with known warps that this lands every moving frame "
      "within 1 frame of the truth. Each set's full table (every variant and event): "
      "alignment-<set>.md.\n\n";
  for (const std::string& manifest : alignmentDataSets(ctx.quick())) {
    auto model = ctx.model(manifest);
    if (!model) return model.error();
    std::fprintf(stderr, "  alignment study of %s\n", dataSetName(manifest).c_str());
    auto study =
        studyAlignment((*model)->manifest(), {1, 5, 10}, defaultAlignmentSearch(), terminalProgress("  alignment"));
    if (!study) return study.error();
    const std::string file = "alignment-" + dataSetName(manifest) + ".md";
    const std::string text = alignmentStudyMarkdown(*study);
    if (Status s = ctx.writeText(file, text, out); !s) return s.error();
    out.commands.push_back(ctx.cli() + " table " + manifest + " --md " + ctx.outArg() + "/" + dataSetName(manifest) +
                           ".md --alignment-md " + ctx.outArg() + "/" + file);
    out.data.push_back(manifest);
    md += alignmentSummaryMarkdown(*study) + "\n";
  }
  out.markdown = md;
  return out;
}

}  // namespace

ReportSection alignmentSection() {
  return {"alignment", "Time alignment measured by key events (beyond the paper)",
          "alignment-<set>.md: the spread of key events over the aligned cells for no alignment, linear, the paper's "
          "alignment and the candidates, and the choice",
          runAlignment};
}

}  // namespace mm::app
