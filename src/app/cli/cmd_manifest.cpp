// `modemorph manifest`: writes a data-set manifest from the data root's INDEX.tsv.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/shared/exit_codes.h"
#include "app/shared/manifest_toml.h"
#include "app/shared/terminal_progress.h"
#include "core/base/file_io.h"
#include "core/dataset/data_root.h"
#include "core/dataset/mocap_index.h"
#include "core/studies/alignment_study.h"

namespace mm::app {

namespace {

struct ManifestArgs {
  std::string database = "HDM05";
  std::vector<std::string> subjects;
  std::vector<std::string> styles;
  int repetitions = 0;
  std::string name;
  std::string representation = "euler";
  std::string arrangement = "frame-dof";
  std::string alignment = "auto";
  std::string dataRoot;
  std::string output;
  bool force = false;
  bool allowMissing = false;
};

// --alignment auto: the alignment whose key events spread least (core/studies/alignment_study.h), measured on
// the set's own clips, written into the manifest with what was measured.
int chooseManifestAlignment(Manifest& m) {
  auto st = studyAlignment(m, {1, 5, 10}, defaultAlignmentSearch(), terminalProgress("choosing the alignment"));
  if (!st) {
    std::fprintf(stderr, "modemorph manifest: choosing the alignment: %s\n", st.error().what().c_str());
    return kExitBadInput;
  }
  const AlignmentVariant& chosen = st->variants[static_cast<size_t>(st->chosen)];
  const auto spread = [&](int k) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", st->variants[static_cast<size_t>(k)].meanSpreadFraction);
    return std::string(text);
  };
  m.alignment = chosen.options;
  m.description += "; alignment chosen by the spread of " + std::to_string(st->commonEvents) +
                   " key events over the cells: " + spread(st->chosen) + " of the timeline (linear " + spread(1) +
                   ", the paper's " + spread(st->paper) + ")";
  std::fprintf(stderr, "alignment: %s (mean event spread %s; linear %s, the paper's %s)\n", chosen.name.c_str(),
               spread(st->chosen).c_str(), spread(1).c_str(), spread(st->paper).c_str());
  return kExitOk;
}

int runManifest(const ManifestArgs& a) {
  const std::filesystem::path root = a.dataRoot.empty() ? defaultDataRoot() : std::filesystem::path(a.dataRoot);
  auto index = readIndex(root);
  if (!index) {
    std::fprintf(stderr, "modemorph manifest: %s\n(set --data or MODEMORPH_DATA to the mocap folder)\n",
                 index.error().what().c_str());
    return kExitBadInput;
  }
  ManifestRequest req;
  req.name = a.name;
  req.database = a.database;
  req.subjects = a.subjects;
  req.styles = a.styles;
  req.repetitions = a.repetitions;
  req.representation = a.representation == "quaternion" ? Representation::kQuaternion : Representation::kEuler;
  req.arrangement = a.arrangement == "data" ? Arrangement::kData : Arrangement::kFrameDof;
  req.alignment = a.alignment == "linear" ? AlignmentMethod::kLinear
                  : a.alignment == "none" ? AlignmentMethod::kNone
                                          : AlignmentMethod::kDtw;
  req.allowMissing = a.allowMissing;
  auto m = manifestFromIndex(*index, req);
  if (!m) {
    std::fprintf(stderr, "modemorph manifest: %s\n", m.error().what().c_str());
    return kExitBadInput;
  }
  m->dataRoot = root;  // the clips the alignment is measured on (the written manifest names no root)
  if (a.alignment == "auto")
    if (int code = chooseManifestAlignment(*m); code != kExitOk) return code;
  const std::string text = writeManifest(*m);
  if (a.output.empty() || a.output == "-") {
    std::fputs(text.c_str(), stdout);
    return kExitOk;
  }
  WriteOptions w;
  w.force = a.force;
  w.inputs = {root / "INDEX.tsv"};
  if (Status s = writeFileAtomic(a.output, text, w); !s) {
    std::fprintf(stderr, "modemorph manifest: %s\n", s.error().what().c_str());
    return kExitWriteFailed;
  }
  std::printf("wrote %s: %zu cells (%zu actors x %zu styles x %zu repetitions)", a.output.c_str(), m->cells.size(),
              m->modes[0].labels.size(), m->modes[1].labels.size(), m->modes[2].labels.size());
  if (m->missingCellCount() > 0) std::printf(", %zu of them empty (estimated by the model)", m->missingCellCount());
  std::printf("\n");
  return kExitOk;
}

}  // namespace

void addManifestCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<ManifestArgs>();
  CLI::App* c = app.add_subcommand("manifest", "Write a data-set manifest (actor x style x repetition) from INDEX.tsv");
  c->add_option("--database", args->database, "HDM05 or CMU")->capture_default_str();
  c->add_option("--actors,--subjects", args->subjects, "Actors/subjects (default: all that have every style)")
      ->delimiter(',');
  c->add_option("--styles", args->styles, "Styles: HDM05 class (grabHighR) or INDEX style column")
      ->delimiter(',')
      ->required();
  c->add_option("--repetitions", args->repetitions, "First k takes of each actor and style (0: as many as all have)");
  c->add_option("--name", args->name, "Data set name");
  c->add_option("--representation", args->representation, "euler or quaternion")
      ->check(CLI::IsMember({"euler", "quaternion"}))
      ->capture_default_str();
  c->add_option("--arrangement", args->arrangement, "data (frames*dofs in one mode) or frame-dof")
      ->check(CLI::IsMember({"data", "frame-dof"}))
      ->capture_default_str();
  c->add_option("--alignment", args->alignment,
                "auto (measure and keep the alignment whose key events spread least: linear, or DTW with one of a "
                "few feature sets on each style's own timeline), dtw (the paper's: every clip onto the reference "
                "take), linear or none")
      ->check(CLI::IsMember({"auto", "dtw", "linear", "none"}))
      ->capture_default_str();
  c->add_option("--data", args->dataRoot, "Data root (default: $MODEMORPH_DATA or ../shared/mocap)");
  c->add_option("-o,--output", args->output, "Output .toml (default: standard output)");
  c->add_flag("--force", args->force, "Allow replacing an input file");
  c->add_flag("--allow-missing", args->allowMissing,
              "Actors with fewer takes than asked get empty cells (estimated by tensor completion) instead of an "
              "error; with --repetitions 0, as many repetitions as the actor with the most takes has");
  c->callback([args, &ctx] { ctx.exitCode = runManifest(*args); });
}

}  // namespace mm::app
