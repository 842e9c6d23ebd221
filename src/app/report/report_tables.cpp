// Report sections on the shipped data sets: their settings, the paper's Tables 1-3 and Figures 3-6 (errors of
// truncated modes, the model against PCA; the same computation and files as `modemorph table`), and the
// full-rank reconstruction. Models are built once per run (ReportContext::model).
#include <sstream>

#include "app/report/report_sections.h"
#include "app/shared/table_plots.h"
#include "app/shared/terminal_progress.h"
#include "core/studies/alignment_study.h"
#include "core/studies/error_table.h"

namespace mm::app {
namespace {

std::string dims(const std::vector<int>& r) {
  std::string s;
  for (size_t k = 0; k < r.size(); ++k) {
    if (k) s += " x ";
    s += std::to_string(r[k]);
  }
  return s;
}

std::string clipsNote(const std::string& manifest, const MorphModel& m) {
  return manifest + " (" + std::to_string(m.manifest().cells.size()) + " clips)";
}

Result<SectionOutput> runSets(ReportContext& ctx) {
  SectionOutput out;
  std::ostringstream md;
  md << "| set | description | clips | frames | tensor (frame x dof x natural modes) | representation | "
        "alignment |\n|---|---|---:|---:|---|---|---|\n";
  for (const std::string& manifest : reportDataSets(ctx.quick())) {
    auto model = ctx.model(manifest);
    if (!model) return model.error();
    const MorphModel& m = **model;
    const Manifest& man = m.manifest();
    std::vector<int> t = {m.frameCount(), static_cast<int>(m.skeleton().dofCount())};
    for (const NaturalMode& nm : man.modes) t.push_back(static_cast<int>(nm.labels.size()));
    const std::string align = "`" + alignmentName(man.alignment) + "`";
    md << "| `" << man.name << "` | " << man.description << " | " << man.cells.size() << " | " << m.frameCount()
       << " at " << fixedNumber(man.fps, 0) << " Hz | " << dims(t) << " | " << toString(man.representation) << " | "
       << align << " |\n";
    out.data.push_back(clipsNote(manifest, m));
  }
  md << "\nEvery set: the Lee-Shin orientation filter (binomial mask of 5 taps), root moved to the origin and "
        "turned to face +Z, resampled from 120 Hz, and every clip time-aligned as the alignment column says (chosen "
        "per set by measuring, section \"Time alignment measured by key events\"; the timeline is as long as the "
        "set's reference clip, the first actor's first take of the first style). The error E is the paper's: the mean "
        "absolute difference "
        "of the rotation DOFs in degrees over every frame of every clip, where each difference is first wrapped to "
        "[-180, 180] degrees (the same rotation a turn away is no error; the paper's formula does not say so). The "
        "tables give the plain mean of the unwrapped differences beside it (\"unwrapped\"), \"=\" where the two "
        "agree to two decimals. Positions are compared over every joint "
        "origin and segment tip, in cm. \"Stored numbers\" count the core and all factor matrices.\n";
  out.markdown = md.str();
  return out;
}

struct SetTable {
  std::string manifest;
  ErrorTable table;
};

const ErrorRow* rowWithRank(const std::vector<const ErrorRow*>& rows, size_t index, int rank) {
  for (const ErrorRow* r : rows)
    if (r->ranks.size() > index && r->ranks[index] == rank) return r;
  return nullptr;
}

std::string e2(const ErrorRow* r) { return r ? fixedNumber(r->errors.meanDegrees, 2) : "-"; }

// Every set's error table computed and written (Markdown, CSV, Figures 3-6), with the command that makes them.
Result<std::vector<SetTable>> tablesOfEverySet(ReportContext& ctx, SectionOutput& out) {
  std::vector<SetTable> tables;
  for (const std::string& manifest : reportDataSets(ctx.quick())) {
    auto model = ctx.model(manifest);
    if (!model) return model.error();
    std::fprintf(stderr, "  tables of %s\n", dataSetName(manifest).c_str());
    auto t = computeErrorTable(**model, terminalProgress("  tables  "));
    if (!t) return t.error();
    const std::string set = t->dataSet;
    if (Status s = ctx.writeText(set + ".md", errorTableMarkdown(*t), out); !s) return s.error();
    if (Status s = ctx.writeText(set + ".csv", errorTableCsv(*t), out); !s) return s.error();
    const Status plots = writeErrorPlots(*t, ctx.settings().outDir, {});
    for (const std::string& name : errorPlotNames(*t)) ctx.recordWrite(name, !plots.ok(), out);
    if (!plots) return plots.error();
    out.commands.push_back(ctx.cli() + " table " + manifest + " --md " + ctx.outArg() + "/" + set + ".md --csv " +
                           ctx.outArg() + "/" + set + ".csv --plot " + ctx.outArg());
    out.data.push_back(clipsNote(manifest, **model));
    tables.push_back({manifest, std::move(t.value())});
  }
  return tables;
}

void tablesFileIndex(std::ostringstream& md, const ReportContext& ctx, const std::vector<SetTable>& tables) {
  md << "Full tables of every set (every row, Markdown and CSV) and Figures 3-6 of each:\n\n"
        "| set | tables | Fig. 3 data mode | Fig. 4 frame, DOF | Fig. 5 natural modes | Fig. 6 PCA |\n"
        "|---|---|---|---|---|---|\n";
  for (const SetTable& st : tables) {
    const std::string& set = st.table.dataSet;
    md << "| `" << set << "` | [md](" << ctx.link(set + ".md") << "), [csv](" << ctx.link(set + ".csv") << ")";
    for (const std::string& p : errorPlotNames(st.table)) md << " | [png](" << ctx.link(p) << ")";
    md << " |\n";
  }
}

void tablesMainSet(std::ostringstream& md, const ReportContext& ctx, const ErrorTable& main) {
  md << "\n### `" << main.dataSet << "` (the paper's Table 2, Figures 3-6)\n\n" << errorTableMarkdown(main) << "\n";
  const std::vector<std::string> plots = errorPlotNames(main);
  const char* alts[] = {"data mode", "frame and DOF modes", "natural modes", "model against PCA"};
  for (size_t i = 0; i < plots.size(); ++i) md << ctx.image(plots[i], alts[i]) << "\n";
}

// PCA with k components against the DOF mode truncated to k and the best model at PCA's stored size.
void tablesModelVsPca(std::ostringstream& md, const std::vector<SetTable>& tables) {
  md << "\n### The multi-linear model against PCA, every set\n\nE in degrees; the model column at PCA's size is the "
        "best frame x DOF truncation storing no more numbers (core + all factors) than PCA with k components "
        "(axes, scores and mean).\n\n| set | k | PCA E | PCA stored | DOF mode = k, E | model at PCA's size, E | "
        "model core | model stored |\n|---|---:|---:|---:|---:|---:|---|---:|\n";
  for (size_t i = 0; i < tables.size(); ++i) {
    const ErrorTable& t = tables[i].table;
    const std::vector<int> ks = i == 0 ? std::vector<int>{10, 5, 1} : std::vector<int>{5};
    for (int k : ks) {
      const ErrorRow* p = rowWithRank(t.section("pca"), 0, k);
      if (!p) continue;
      const ErrorRow* d = rowWithRank(t.section("dof", "frame-dof"), 1, k);
      const ErrorRow* b = bestAtSize(t, p->storedNumbers);
      md << "| `" << t.dataSet << "` | " << k << " | " << e2(p) << " | " << p->storedNumbers << " | " << e2(d) << " | "
         << e2(b) << " | " << (b ? dims(b->ranks) : "-") << " | " << (b ? std::to_string(b->storedNumbers) : "-")
         << " |\n";
    }
  }
}

// The paper's claim that few multi-linear components beat PCA, read on the main set.
void tablesPcaReading(std::ostringstream& md, const ErrorTable& main) {
  const ErrorRow* p5 = rowWithRank(main.section("pca"), 0, 5);
  const ErrorRow* d5 = rowWithRank(main.section("dof", "frame-dof"), 1, 5);
  const ErrorRow* b5 = p5 ? bestAtSize(main, p5->storedNumbers) : nullptr;
  md << "\n**A reading of the paper's claim** (\"especially for the approximations of motions by few components "
        "the reduction based on a multi-linear model can be considerably better than one obtained by PCA\"):\n\n"
        "- Counted per component, as in the paper's Figure 6 (the DOF mode truncated to k against k principal "
        "components), "
     << (p5 && d5 && p5->errors.meanDegrees <= d5->errors.meanDegrees + 0.005 ? "PCA is as good or better"
                                                                              : "the model is better here")
     << " (`" << main.dataSet << "`, k = 5: PCA " << e2(p5) << " against the model's " << e2(d5)
     << " degrees; the other sets in the table above). Truncating the DOF mode projects every frame onto a "
        "k-dimensional DOF subspace, which is what PCA does too, and PCA's subspace is the optimal one for that "
        "error (and it keeps a mean). The paper's opposite result cannot be reproduced with the definitions it "
        "gives.\n"
        "- Counted by what is stored, the model is far better: at the size of a 5-component PCA (which stores a "
        "score for every frame of every clip) it reaches "
     << e2(b5) << " instead of " << e2(p5) << " degrees on `" << main.dataSet
     << "`, because its frame mode "
        "compresses time and its natural modes share structure across clips. In this sense the claim holds.\n";
}

// The cost of truncating one component of each natural mode.
void tablesNaturalModes(std::ostringstream& md, const ErrorTable& main) {
  md << "\n**Natural modes** (`" << main.dataSet << "`): truncating one component costs";
  bool first = true;
  for (const ErrorRow& r : main.rows) {
    if (r.arrangement != "frame-dof" || r.mode == "frame" || r.mode == "dof" || r.mode == "frame+dof") continue;
    const auto rows = main.section(r.mode, "frame-dof");
    if (rows.size() < 2 || rows[1] != &r) continue;
    md << (first ? " " : ", ") << fixedNumber(r.errors.meanDegrees, 1) << " degrees (" << r.mode << ")";
    first = false;
  }
  md << ". The paper found the repetition mode cheapest to truncate; on HDM05 the takes of one actor differ "
        "(heights, steps, speeds) about as much as the actors do, and the style mode (two different actions) is "
        "the most expensive, as in the paper.\n";
}

// The main set's data mode beside the paper's Table 2.
void tablesAgainstPaper(std::ostringstream& md, const ErrorTable& main) {
  const auto data = main.section("data", "data");
  if (!data.empty())
    md << "\n**Against the paper's numbers** (Table 2, grabbing: 58 of 4340 data-mode components lossless, 1 "
          "component 8.6 degrees): a data mode as large as the number of cells ("
       << main.cells << ") is lossless, as it must be, and 1 component gives " << e2(data.back())
       << " degrees. Our style mode "
          "mixes a high grab and a deposit on the floor (HDM05 as we have it has no low or middle grab), which is "
          "harder to compress than the paper's three grab heights.\n";
}

Result<SectionOutput> runTables(ReportContext& ctx) {
  SectionOutput out;
  auto tables = tablesOfEverySet(ctx, out);
  if (!tables) return tables.error();
  const ErrorTable& main = tables->front().table;
  std::ostringstream md;
  tablesFileIndex(md, ctx, *tables);
  tablesMainSet(md, ctx, main);
  tablesModelVsPca(md, *tables);
  tablesPcaReading(md, main);
  tablesNaturalModes(md, main);
  tablesAgainstPaper(md, main);
  out.markdown = md.str();
  return out;
}

Result<SectionOutput> runReconstruction(ReportContext& ctx) {
  SectionOutput out;
  std::ostringstream md;
  md << "The lossless decomposition (no truncation) returns every clip: errors of the full-rank model over every "
        "frame of every cell.\n\n| set | E (degrees) | mean joint error (cm) | largest joint error (cm) | stored "
        "numbers |\n|---|---:|---:|---:|---:|\n";
  for (const std::string& manifest : reportDataSets(ctx.quick())) {
    auto model = ctx.model(manifest);
    if (!model) return model.error();
    const ModelErrors e = (*model)->errors();
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.1e | %.1e | %.1e | %zu", e.meanDegrees, e.meanCm, e.maxCm,
                  (*model)->storedNumbers());
    md << "| `" << (*model)->manifest().name << "` | " << buf << " |\n";
    out.commands.push_back(ctx.cli() + " build " + manifest + " -o /tmp/" + dataSetName(manifest) + ".mmm");
    out.data.push_back(clipsNote(manifest, **model));
  }
  md << "\nThe core tests check 1e-9 for both arrangements and the quaternion representation (`MorphModelTest.*`).\n";
  out.markdown = md.str();
  return out;
}

}  // namespace

std::vector<std::string> reportDataSets(bool quick) {
  if (quick) return {"tests/data/app-tiny-reach.toml"};
  return {"assets/datasets/hdm05-reach.toml", "assets/datasets/hdm05-classes.toml", "assets/datasets/hdm05-kick.toml",
          "assets/datasets/cmu-131-walks.toml", "assets/datasets/hdm05-reach-quat.toml"};
}

std::vector<std::string> alignmentDataSets(bool quick) {
  std::vector<std::string> sets = reportDataSets(quick);
  if (!quick) {
    sets.push_back("assets/datasets/hdm05-reach-sparse.toml");
    sets.push_back("assets/datasets/cmu-131-walks-quat.toml");
  }
  return sets;
}

std::string dataSetName(const std::string& manifest) { return std::filesystem::path(manifest).stem().string(); }

ReportSection setsSection() {
  return {"sets", "The data sets", "the table of data sets and their settings (no files)", runSets};
}

ReportSection tablesSection() {
  return {"tables", "Truncation errors and the model against PCA (the paper's Tables 1-3, Figures 3-6)",
          "<set>.md, <set>.csv and <set>_fig3..6_*.png of every set", runTables};
}

ReportSection reconstructionSection() {
  return {"reconstruction", "Reconstruction at full rank", "the full-rank errors of every set (no files)",
          runReconstruction};
}

}  // namespace mm::app
