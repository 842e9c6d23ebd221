// Report sections on the studies beyond the paper (issue 9): sparse data sets completed by low-rank tensor
// completion (core/holdout_study.h) and the comparison of decompositions (core/decomposition_study.h).
//
// The seam: each study becomes one section here. Its run function builds the set's model (ctx.model), calls
// the study, writes its table (ctx.writeText, Markdown and CSV) and any plot (ctx.writeImage), and returns the
// Markdown with the command that reproduces it. Until a study is merged its section says so and writes nothing.
#include "app/report_sections.h"

namespace mm::app {
namespace {

Result<SectionOutput> notYetMerged(const std::string& what, const std::string& header, const std::string& branch) {
  SectionOutput out;
  out.markdown = "**Not measured yet.** " + what + " is being written on branch `" + branch + "` (`" + header +
                 "`); this section of the report is its place, and fills when that branch is merged and wired in "
                 "`src/app/report_studies.cpp`.\n";
  return out;
}

}  // namespace

ReportSection sparseSection() {
  return {"sparse", "Sparse data sets: hidden cells completed (beyond the paper)",
          "the error of each hidden cell against the real clip, beside averaging (pending: branch sparse)",
          [](ReportContext&) {
            return notYetMerged("Low-rank completion of missing cells, checked on hidden real cells",
                                "core/holdout_study.h", "sparse");
          }};
}

ReportSection decompositionSection() {
  return {"decomposition", "Decompositions and representations compared (beyond the paper)",
          "HOSVD, ST-HOSVD and HOOI at equal size; Euler against quaternions; foot skating (pending: branch decomp)",
          [](ReportContext&) {
            return notYetMerged("The comparison of truncated HOSVD, ST-HOSVD and HOOI, Euler against quaternions "
                                "and foot skating of blends",
                                "core/decomposition_study.h", "decomp");
          }};
}

}  // namespace mm::app
