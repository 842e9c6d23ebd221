#include "core/dataset/mocap_index.h"

#include <algorithm>
#include <charconv>
#include <map>

#include "core/base/file_io.h"
#include "core/motion/skeleton.h"

namespace mm {

namespace {

std::vector<std::string_view> splitTabs(std::string_view line) {
  std::vector<std::string_view> out;
  size_t start = 0;
  for (;;) {
    const size_t t = line.find('\t', start);
    out.push_back(line.substr(start, t == std::string_view::npos ? std::string_view::npos : t - start));
    if (t == std::string_view::npos) break;
    start = t + 1;
  }
  return out;
}

template <class T>
bool parseIndexNumber(std::string_view s, T& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

std::string IndexRow::folderClass() const {
  // hdm05/amc/<class>/<file>
  if (file.rfind("hdm05/amc/", 0) != 0) return "";
  const size_t a = std::string("hdm05/amc/").size();
  const size_t b = file.find('/', a);
  return b == std::string::npos ? "" : file.substr(a, b - a);
}

std::string IndexRow::skeletonFile() const {
  if (file.size() >= 4 && file.compare(file.size() - 4, 4, ".bvh") == 0) return "";
  if (iequals(database, "HDM05")) return "hdm05/asf/HDM_" + subject + ".asf";
  return "cmu/asf/" + subject + ".asf";
}

bool IndexRow::matchesStyle(std::string_view s) const {
  const std::string fc = folderClass();
  return (!fc.empty() && iequals(fc, s)) || iequals(style, s) || iequals(motionClass + "/" + style, s);
}

Result<MocapIndex> parseIndex(std::string_view text, const std::string& fileName) {
  MocapIndex index;
  int lineNo = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line[0] == '#') continue;
    const auto f = splitTabs(line);
    if (lineNo == 1 && !f.empty() && f[0] == "file") continue;  // header
    if (f.size() < 8)
      return makeError(fileName, lineNo, 1,
                       "expected 9 tab-separated columns (file, database, subject, motion_class, "
                       "style, repetition, frames, fps, description), found " +
                           std::to_string(f.size()));
    IndexRow r;
    r.file = f[0];
    r.database = f[1];
    r.subject = f[2];
    r.motionClass = f[3];
    r.style = f[4];
    r.line = lineNo;
    if (!parseIndexNumber(f[5], r.repetition) || !parseIndexNumber(f[6], r.frames) || !parseIndexNumber(f[7], r.fps))
      return makeError(fileName, lineNo, 0, "repetition, frames and fps must be numbers");
    if (f.size() > 8) r.description = f[8];
    index.rows.push_back(std::move(r));
  }
  return index;
}

Result<MocapIndex> readIndex(const std::filesystem::path& dataRoot) {
  const auto path = dataRoot / "INDEX.tsv";
  auto text = readFile(path);
  if (!text) return text.error();
  return parseIndex(*text, path.string());
}

Result<Manifest> manifestFromIndex(const MocapIndex& index, const ManifestRequest& req) {
  if (req.styles.empty()) return makeError("no styles given: name at least one (e.g. grabHighR,depositFloorR)");
  // rows[subject][style] = clips in take order
  std::map<std::string, std::vector<std::vector<const IndexRow*>>> bySubject;
  for (const IndexRow& r : index.rows) {
    if (!iequals(r.database, req.database)) continue;
    for (size_t s = 0; s < req.styles.size(); ++s) {
      if (!r.matchesStyle(req.styles[s])) continue;
      auto& v = bySubject[r.subject];
      v.resize(req.styles.size());
      v[s].push_back(&r);
    }
  }
  std::vector<std::string> subjects = req.subjects;
  if (subjects.empty())
    for (auto& [name, styles] : bySubject)
      if (std::all_of(styles.begin(), styles.end(), [](const auto& v) { return !v.empty(); })) subjects.push_back(name);
  if (subjects.empty()) return makeError("no subject of " + req.database + " has clips of every style requested");
  int reps = req.repetitions;
  for (const std::string& subj : subjects) {
    auto it = bySubject.find(subj);
    for (size_t s = 0; s < req.styles.size(); ++s) {
      const size_t have = it == bySubject.end() || it->second.size() <= s ? 0 : it->second[s].size();
      if (have == 0)
        return makeError("subject " + subj + " has no clip of style " + req.styles[s] + " in " + req.database);
      if (req.repetitions > 0 && have < static_cast<size_t>(req.repetitions) && !req.allowMissing)
        return makeError("subject " + subj + " has only " + std::to_string(have) + " takes of " + req.styles[s] +
                         ", fewer than the " + std::to_string(req.repetitions) + " repetitions asked for");
      if (req.repetitions == 0)
        reps = reps == 0          ? static_cast<int>(have)
               : req.allowMissing ? std::max(reps, static_cast<int>(have))
                                  : std::min(reps, static_cast<int>(have));
    }
  }
  Manifest m;
  m.name = req.name.empty() ? req.database + "-" + req.styles.front() : req.name;
  m.description = "Generated from INDEX.tsv by `modemorph manifest`";
  m.modes = {{"actor", subjects}, {"style", req.styles}, {"repetition", {}}};
  for (int k = 1; k <= reps; ++k) m.modes[2].labels.push_back(std::to_string(k));
  m.representation = req.representation;
  m.arrangement = req.arrangement;
  m.alignment.method = req.alignment;
  m.reference = {0, 0, 0};
  for (size_t a = 0; a < subjects.size(); ++a)
    for (size_t s = 0; s < req.styles.size(); ++s) {
      auto clips = bySubject[subjects[a]][s];
      std::stable_sort(clips.begin(), clips.end(),
                       [](const IndexRow* x, const IndexRow* y) { return x->repetition < y->repetition; });
      for (int k = 0; k < reps; ++k) {
        ManifestCell c;
        c.at = {static_cast<int>(a), static_cast<int>(s), k};
        if (static_cast<size_t>(k) >= clips.size()) {  // allowMissing: an empty cell
          c.missing = true;
          m.cells.push_back(std::move(c));
          continue;
        }
        c.motion = clips[static_cast<size_t>(k)]->file;
        c.skeleton = clips[static_cast<size_t>(k)]->skeletonFile();
        m.cells.push_back(std::move(c));
      }
    }
  if (Status s = m.validate(); !s) return s.error();
  return m;
}

}  // namespace mm
