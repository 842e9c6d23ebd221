#include "app/report/report.h"

#include <chrono>
#include <cstdio>
#include <set>
#include <sstream>

#include "app/report/report_sections.h"
#include "app/shared/exit_codes.h"
#include "app/shared/manifest_toml.h"
#include "app/shared/terminal_progress.h"
#include "core/base/file_io.h"
#include "core/dataset/mocap_index.h"
#include "render/png.h"

namespace mm::app {
namespace fs = std::filesystem;

ReportContext::ReportContext(ReportSettings settings) : settings_(std::move(settings)) {}
ReportContext::~ReportContext() = default;

fs::path ReportContext::markdownPath() const {
  if (!settings_.markdown.empty()) return settings_.markdown;
  fs::path out = settings_.outDir.lexically_normal();
  if (out.filename().empty()) out = out.parent_path();  // "docs/results/" -> "docs/results"
  return out.parent_path() / "results.md";
}

void ReportContext::recordWrite(const std::string& name, bool failed, SectionOutput& out) {
  if (failed) writeFailed_ = true;
  else out.files.push_back(name);
}

Status ReportContext::writeText(const std::string& name, const std::string& content, SectionOutput& out) {
  Status s = writeFileAtomic(settings_.outDir / name, content);
  recordWrite(name, !s.ok(), out);
  return s;
}

Status ReportContext::writeImage(const std::string& name, const Image& image, SectionOutput& out) {
  Status s = render::writePng(settings_.outDir / name, image);
  recordWrite(name, !s.ok(), out);
  return s;
}

std::string ReportContext::link(const std::string& name) const {
  const fs::path base = fs::absolute(markdownPath()).parent_path().lexically_normal();
  const fs::path target = (fs::absolute(settings_.outDir) / name).lexically_normal();
  return target.lexically_relative(base).generic_string();
}

std::string ReportContext::image(const std::string& name, const std::string& alt) const {
  std::string s = "![";
  s += alt;
  s += "](";
  s += link(name);
  s += ")";
  return s;
}

std::string ReportContext::dataArg() const {
  const fs::path def = (settings_.sourceDir / ".." / "shared" / "mocap").lexically_normal();
  std::error_code ec;
  if (fs::equivalent(def, settings_.dataRoot, ec)) return "../shared/mocap";
  return settings_.dataRoot.string();
}

std::string ReportContext::outArg() const {
  std::error_code ec;
  const fs::path rel = fs::relative(settings_.outDir, settings_.sourceDir, ec);
  if (!ec && !rel.empty() && rel.native()[0] != '.') return rel.generic_string();
  return settings_.outDir.string();
}

Result<const MorphModel*> ReportContext::model(const std::string& manifest) {
  if (auto it = models_.find(manifest); it != models_.end()) return it->second.get();
  auto m = readManifest(settings_.sourceDir / manifest, settings_.dataRoot);
  if (!m) return m.error();
  auto built = buildMorphModel(*m, terminalProgress("  building"));
  if (!built) return built.error();
  auto owned = std::make_unique<MorphModel>(std::move(built.value()));
  const MorphModel* p = owned.get();
  models_[manifest] = std::move(owned);
  return p;
}

Result<MorphModel> ReportContext::freshModel(const std::string& manifest) const {
  auto m = readManifest(settings_.sourceDir / manifest, settings_.dataRoot);
  if (!m) return m.error();
  return buildMorphModel(*m, terminalProgress("  building"));
}

std::string shellBlock(const std::vector<std::string>& commands) {
  std::string s = "```sh\n";
  for (const std::string& c : commands) {
    s += c;
    s += '\n';
  }
  s += "```\n";
  return s;
}

std::string fixedNumber(double value, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, value);
  return buf;
}

std::vector<ReportSection> reportSections() {
  return {setsSection(),           comSection(),    dtwSection(),          tablesSection(), blendsSection(),
          reconstructionSection(), sparseSection(), decompositionSection(), alignmentSection()};
}

namespace {

std::string sectionBegin(const std::string& name) { return "<!-- section: " + name + " -->"; }
std::string sectionEnd(const std::string& name) { return "<!-- end: " + name + " -->"; }

// The text of each section of an earlier results.md, by name (markers included).
std::map<std::string, std::string> earlierSections(const fs::path& markdown) {
  std::map<std::string, std::string> out;
  auto text = readFile(markdown);
  if (!text) return out;
  const std::string& t = *text;
  const std::string open = "<!-- section: ";
  for (size_t at = t.find(open); at != std::string::npos; at = t.find(open, at + 1)) {
    const size_t nameEnd = t.find(" -->", at);
    if (nameEnd == std::string::npos) break;
    const std::string name = t.substr(at + open.size(), nameEnd - at - open.size());
    const std::string close = sectionEnd(name);
    const size_t end = t.find(close, nameEnd);
    if (end == std::string::npos) continue;
    out[name] = t.substr(at, end + close.size() - at);
  }
  return out;
}

std::string runGit(const fs::path& dir, const std::string& args) {
  const std::string cmd = "git -C '" + dir.string() + "' " + args + " 2>/dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return "";
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  ::pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// FNV-1a 64 of a file: identifies the data root's INDEX.tsv in the header.
std::string fileDigest(const std::string& text) {
  unsigned long long h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", h);
  return buf;
}

std::string renderSection(const ReportSection& s, const SectionOutput& out, double seconds, const ReportContext& ctx) {
  std::ostringstream o;
  o << sectionBegin(s.name) << "\n## " << s.title << "\n\n" << out.markdown;
  if (!out.commands.empty()) o << "\n**Reproduce** (each figure or table on its own):\n\n" << shellBlock(out.commands);
  o << "\nThis section alone: `" << ctx.cli() << " report --out " << ctx.outArg() << " --only " << s.name << "` ("
    << fixedNumber(seconds, 1) << " s in the last run).";
  if (!out.data.empty()) {
    o << " Data read:";
    for (size_t i = 0; i < out.data.size(); ++i) o << (i ? ", " : " ") << '`' << out.data[i] << '`';
    o << '.';
  }
  o << "\n" << sectionEnd(s.name);
  return o.str();
}

std::string header(const ReportContext& ctx, const std::vector<ReportSection>& sections, double seconds, bool all) {
  const ReportSettings& st = ctx.settings();
  std::ostringstream o;
  o << "<!-- Generated by `modemorph report`: do not edit by hand. The prose lives in src/app/report/report_*.cpp. "
       "-->\n"
    << "# Measured results\n\n"
    << "Every table and figure here was made from the real clips of the data root by `modemorph report`, which "
       "writes this file and the folder [`"
    << ctx.link("") << "`](" << ctx.link("") << ") in one run:\n\n"
    << shellBlock({ctx.cli() + " report --out " + ctx.outArg() + (st.quick ? " --quick" : "") +
                   (ctx.dataArg() == "../shared/mocap" ? "" : " --data " + ctx.dataArg())});
  const std::string rev = runGit(st.sourceDir, "rev-parse --short=12 HEAD");
  const std::string dirty = runGit(st.sourceDir, "status --porcelain --untracked-files=no -- src assets tests");
  o << "\n- Source revision: `" << (rev.empty() ? "unknown" : rev) << "`"
    << (dirty.empty() ? "" : " with uncommitted changes to the sources") << ".\n";
  auto index = readFile(st.dataRoot / "INDEX.tsv");
  auto rows = readIndex(st.dataRoot);
  o << "- Data root: `" << ctx.dataArg()
    << "`; its `INDEX.tsv`: " << (rows ? std::to_string(rows->rows.size()) + " clips" : std::string("unreadable"))
    << (index ? ", FNV-1a 64 `" + fileDigest(*index) + "`" : std::string()) << ".\n";
  o << "- " << (st.quick ? "**Quick run** (small data sets and images, for tests): not the full results. " : "")
    << (all ? "Whole report: " + fixedNumber(seconds, 0) + " s"
            : std::string("Last run: only some sections (") + fixedNumber(seconds, 0) +
                  " s); the others are from an earlier run")
    << " on the 2-core development machine.\n\nSections:\n\n";
  for (const ReportSection& s : sections) o << "- " << s.title << " (`" << s.name << "`): " << s.writes << "\n";
  return o.str();
}

// Creates the output folder and checks that a file can be written into it (nothing is left behind).
Status checkWritable(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return makeError(dir.string() + ": cannot create the output folder: " + ec.message());
  const fs::path probe = dir / ".report-write-check";
  if (Status s = writeFileAtomic(probe, "probe\n"); !s) return s;
  fs::remove(probe, ec);
  return okStatus();
}

}  // namespace

int runReport(const ReportSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<ReportSection> sections = reportSections();
  std::set<std::string> chosen(settings.only.begin(), settings.only.end());
  for (const std::string& name : chosen) {
    bool known = false;
    for (const ReportSection& s : sections) known = known || s.name == name;
    if (!known) {
      std::string names;
      for (const ReportSection& s : sections) names += (names.empty() ? "" : ", ") + s.name;
      std::fprintf(stderr, "modemorph report: --only: no section '%s' (sections: %s)\n", name.c_str(), names.c_str());
      return kExitUsage;
    }
  }
  ReportContext ctx(settings);
  if (Status s = checkWritable(settings.outDir); !s) {
    std::fprintf(stderr, "modemorph report: cannot write the report into %s: %s\n", settings.outDir.string().c_str(),
                 s.error().what().c_str());
    return kExitWriteFailed;
  }
  std::map<std::string, std::string> texts = earlierSections(ctx.markdownPath());
  int exitCode = kExitOk;
  std::vector<std::string> failed;
  int done = 0;
  const int total = chosen.empty() ? static_cast<int>(sections.size()) : static_cast<int>(chosen.size());
  for (const ReportSection& s : sections) {
    if (!chosen.empty() && !chosen.count(s.name)) continue;
    ++done;
    std::fprintf(stderr, "[%d/%d] %s: %s\n", done, total, s.name.c_str(), s.writes.c_str());
    const auto t0 = std::chrono::steady_clock::now();
    ctx.clearWriteFailed();
    Result<SectionOutput> out = s.run(ctx);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!out) {
      std::fprintf(stderr, "modemorph report: section '%s' failed: %s\n", s.name.c_str(), out.error().what().c_str());
      failed.push_back(s.name);
      if (exitCode == kExitOk) exitCode = ctx.writeFailed() ? kExitWriteFailed : kExitBadInput;
      continue;
    }
    std::fprintf(stderr, "[%d/%d] %s: %zu file(s) in %.1f s\n", done, total, s.name.c_str(), out->files.size(),
                 seconds);
    texts[s.name] = renderSection(s, *out, seconds, ctx);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!failed.empty()) {
    std::string names;
    for (const std::string& n : failed) names += (names.empty() ? "" : ", ") + n;
    std::fprintf(stderr, "modemorph report: %zu section(s) failed (%s); %s left as it was\n", failed.size(),
                 names.c_str(), ctx.markdownPath().string().c_str());
    return exitCode;
  }
  std::string md = header(ctx, sections, seconds, chosen.empty());
  for (const ReportSection& s : sections) {
    md += "\n";
    auto it = texts.find(s.name);
    if (it != texts.end()) md += it->second;
    else
      md += sectionBegin(s.name) + "\n## " + s.title + "\n\nNot generated yet: run `" + ctx.cli() + " report --out " +
            ctx.outArg() + " --only " + s.name + "`.\n" + sectionEnd(s.name);
    md += "\n";
  }
  if (Status st = writeFileAtomic(ctx.markdownPath(), md); !st) {
    std::fprintf(stderr, "modemorph report: %s\n", st.error().what().c_str());
    return kExitWriteFailed;
  }
  std::fprintf(stderr, "wrote %s (%zu sections) in %.0f s\n", ctx.markdownPath().string().c_str(), sections.size(),
               seconds);
  return kExitOk;
}

}  // namespace mm::app
