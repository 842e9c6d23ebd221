#include "app/shared/manifest_toml.h"

#include <toml++/toml.h>

#include <algorithm>
#include <sstream>

#include "core/base/file_io.h"

namespace mm::app {

namespace {

struct Reader {
  std::string file;

  Error at(const toml::node& n, const std::string& what) const {
    const auto& s = n.source();
    return makeError(file, static_cast<int>(s.begin.line), static_cast<int>(s.begin.column), what);
  }
  Error top(const std::string& what) const { return makeError(file, 0, 0, what); }

  template <class T>
  Status get(const toml::table& t, std::string_view key, T& out, const char* expected) const {
    const toml::node* n = t.get(key);
    if (!n) return okStatus();
    if constexpr (std::is_same_v<T, std::string>) {
      if (!n->is_string()) return at(*n, std::string(key) + ": expected " + expected);
      out = n->as_string()->get();
    } else if constexpr (std::is_same_v<T, bool>) {
      if (!n->is_boolean()) return at(*n, std::string(key) + ": expected " + expected);
      out = n->as_boolean()->get();
    } else if constexpr (std::is_same_v<T, int>) {
      if (!n->is_integer()) return at(*n, std::string(key) + ": expected " + expected);
      const int64_t v = n->as_integer()->get();
      if (v < -1000000000 || v > 1000000000) return at(*n, std::string(key) + ": value out of range");
      out = static_cast<int>(v);
    } else {
      if (!n->is_number()) return at(*n, std::string(key) + ": expected " + expected);
      out = n->value<double>().value_or(0.0);
    }
    return okStatus();
  }

  Result<std::vector<std::string>> strings(const toml::node& n, const std::string& key) const {
    const toml::array* a = n.as_array();
    if (!a) return at(n, key + ": expected an array of strings");
    std::vector<std::string> out;
    for (const toml::node& e : *a) {
      if (e.is_string()) out.push_back(e.as_string()->get());
      else if (e.is_integer()) out.push_back(std::to_string(e.as_integer()->get()));
      else return at(e, key + ": expected a string");
    }
    return out;
  }

  // Label names -> indices into the modes.
  Result<std::vector<int>> labels(const toml::node& n, const Manifest& m, const std::string& key) const {
    auto names = strings(n, key);
    if (!names) return names.error();
    if (names->size() != m.modes.size())
      return at(n, key + ": expected " + std::to_string(m.modes.size()) + " labels (one per mode), found " +
                       std::to_string(names->size()));
    std::vector<int> at_(m.modes.size());
    for (size_t k = 0; k < m.modes.size(); ++k) {
      const auto& ls = m.modes[k].labels;
      const auto it = std::find(ls.begin(), ls.end(), (*names)[k]);
      if (it == ls.end())
        return at(n, key + ": '" + (*names)[k] + "' is not a label of mode '" + m.modes[k].name + "'");
      at_[k] = static_cast<int>(it - ls.begin());
    }
    return at_;
  }
};

Status parseEnum(const Reader& r, const toml::table& t, std::string_view key, std::initializer_list<const char*> names,
                 int& out) {
  std::string s;
  if (Status st = r.get(t, key, s, "a string"); !st) return st;
  if (s.empty()) return okStatus();
  int i = 0;
  std::string list;
  for (const char* n : names) {
    if (s == n) {
      out = i;
      return okStatus();
    }
    list += (i ? ", " : "") + std::string("'") + n + "'";
    ++i;
  }
  return r.at(*t.get(key), std::string(key) + ": expected one of " + list + ", found '" + s + "'");
}

// toml++ 3.x (Debian 12) reaches __builtin_unreachable on some non-ASCII characters outside strings (its table
// in is_non_ascii_horizontal_whitespace misses them; found by manifest_fuzz: U+03AF in a bare key). TOML allows
// non-ASCII only inside strings and comments, so such a byte is refused here first, by line and column.
Status asciiOutsideStrings(std::string_view t, const std::string& file) {
  enum class S { Code, Comment, Basic, Literal, MlBasic, MlLiteral } s = S::Code;
  int line = 1, col = 1;
  for (size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    const std::string_view three = t.substr(i, 3);
    size_t skip = 0;  // further bytes consumed by this token
    switch (s) {
      case S::Code:
        if (static_cast<unsigned char>(c) >= 0x80)
          return makeError(file, line, col,
                           "a non-ASCII character outside a string or comment; TOML keys and values are ASCII "
                           "(put names in quotes)");
        if (c == '#') s = S::Comment;
        else if (three == "\"\"\"") s = S::MlBasic, skip = 2;
        else if (three == "'''") s = S::MlLiteral, skip = 2;
        else if (c == '"') s = S::Basic;
        else if (c == '\'') s = S::Literal;
        break;
      case S::Comment:
        if (c == '\n') s = S::Code;
        break;
      case S::Basic:
        if (c == '\\' && i + 1 < t.size() && t[i + 1] != '\n') skip = 1;
        else if (c == '"' || c == '\n') s = S::Code;
        break;
      case S::Literal:
        if (c == '\'' || c == '\n') s = S::Code;
        break;
      case S::MlBasic:
        if (c == '\\' && i + 1 < t.size() && t[i + 1] != '\n') skip = 1;
        else if (three == "\"\"\"") s = S::Code, skip = 2;
        break;
      case S::MlLiteral:
        if (three == "'''") s = S::Code, skip = 2;
        break;
    }
    if (c == '\n') {
      ++line;
      col = 1;
    } else {
      col += 1 + static_cast<int>(skip);
    }
    i += skip;
  }
  return okStatus();
}

// The document, or the parser's first syntax error by line and column.
Result<toml::table> parseTomlText(std::string_view text, const std::string& fileName) {
  toml::table doc;
  try {
    doc = toml::parse(text, fileName);
  } catch (const toml::parse_error& e) {
    return makeError(fileName, static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column),
                     std::string("TOML syntax: ") + std::string(e.description()));
  }
  return doc;
}

#define MM_TRY(expr) \
  if (Status s_ = (expr); !s_) return s_.error()

// The top-level keys: name, description, data root, representation, arrangement and rates.
Status parseManifestHeader(const Reader& r, const toml::table& doc, Manifest& m) {
  std::string root;
  MM_TRY(r.get(doc, "name", m.name, "a string"));
  MM_TRY(r.get(doc, "description", m.description, "a string"));
  MM_TRY(r.get(doc, "data_root", root, "a string"));
  if (!root.empty())
    m.dataRoot = std::filesystem::path(root).is_absolute() ? std::filesystem::path(root)
                                                           : std::filesystem::path(r.file).parent_path() / root;
  int rep = 0, arr = 1;
  MM_TRY(parseEnum(r, doc, "representation", {"euler", "quaternion"}, rep));
  MM_TRY(parseEnum(r, doc, "arrangement", {"data", "frame-dof"}, arr));
  m.representation = static_cast<Representation>(rep);
  m.arrangement = static_cast<Arrangement>(arr);
  MM_TRY(r.get(doc, "fps", m.fps, "a number"));
  MM_TRY(r.get(doc, "source_fps", m.sourceFps, "a number"));
  MM_TRY(r.get(doc, "body_mass", m.bodyMass, "a number (kg)"));
  return okStatus();
}

// The [[mode]] tables, and a bound on the cells they span.
Status parseManifestModes(const Reader& r, const toml::table& doc, Manifest& m) {
  const toml::node* modes = doc.get("mode");
  if (!modes || !modes->is_array_of_tables())
    return r.top("expected [[mode]] tables, one per natural mode (name = \"actor\", labels = [...])");
  for (const toml::node& mn : *modes->as_array()) {
    const toml::table& t = *mn.as_table();
    NaturalMode nm;
    MM_TRY(r.get(t, "name", nm.name, "a string"));
    if (nm.name.empty()) return r.at(mn, "mode: expected name = \"...\"");
    const toml::node* labels = t.get("labels");
    if (!labels) return r.at(mn, "mode '" + nm.name + "': expected labels = [...]");
    auto ls = r.strings(*labels, "labels");
    if (!ls) return ls.error();
    nm.labels = std::move(*ls);
    if (nm.labels.size() > kMaxManifestCells)
      return r.at(*labels, "labels: too many (limit " + std::to_string(kMaxManifestCells) + ")");
    m.modes.push_back(std::move(nm));
  }
  if (m.cellCount() > kMaxManifestCells)
    return r.top("the modes span " + std::to_string(m.cellCount()) + " cells; the limit is " +
                 std::to_string(kMaxManifestCells));
  return okStatus();
}

// The optional [alignment] and [preprocess] tables.
Status parseManifestSettings(const Reader& r, const toml::table& doc, Manifest& m) {
  if (const toml::table* a = doc["alignment"].as_table()) {
    int method = 0;
    MM_TRY(parseEnum(r, *a, "method", {"dtw", "linear", "none"}, method));
    m.alignment.method = static_cast<AlignmentMethod>(method);
    MM_TRY(r.get(*a, "features", m.alignment.features, "a string like \"com_acc,feet_acc:2\""));
    MM_TRY(r.get(*a, "algorithm", m.alignment.algorithm, "\"exact\" or \"imdtw\""));
    MM_TRY(r.get(*a, "radius", m.alignment.radius, "an integer"));
    MM_TRY(r.get(*a, "window", m.alignment.window, "an integer"));
    int reference = static_cast<int>(m.alignment.reference);
    MM_TRY(parseEnum(r, *a, "reference", {"take", "style", "mean"}, reference));
    m.alignment.reference = static_cast<AlignmentReference>(reference);
    MM_TRY(r.get(*a, "max_run", m.alignment.maxRun, "an integer"));
    MM_TRY(r.get(*a, "centre_window", m.alignment.centreWindow, "true or false"));
    MM_TRY(r.get(*a, "smooth", m.alignment.smooth, "an integer"));
  }
  if (const toml::table* p = doc["preprocess"].as_table()) {
    MM_TRY(r.get(*p, "filter", m.preprocess.filter, "true or false"));
    MM_TRY(r.get(*p, "filter_width", m.preprocess.filterWidth, "an integer"));
    MM_TRY(r.get(*p, "normalize", m.preprocess.normalize, "true or false"));
  }
  return okStatus();
}

// The reference cell: its labels, or the first label of every mode.
Status parseManifestReference(const Reader& r, const toml::table& doc, Manifest& m) {
  if (const toml::node* ref = doc.get("reference")) {
    auto at = r.labels(*ref, m, "reference");
    if (!at) return at.error();
    m.reference = *at;
  } else {
    m.reference.assign(m.modes.size(), 0);
  }
  return okStatus();
}

// The optional [completion] table of sparse data sets.
Status parseManifestCompletion(const Reader& r, const toml::table& doc, Manifest& m) {
  const toml::node* cn = doc.get("completion");
  if (!cn) return okStatus();
  const toml::table* c = cn->as_table();
  if (!c) return r.at(*cn, "completion: expected a table ([completion] ranks = [...], tolerance, max_iterations)");
  if (const toml::node* rn = c->get("ranks")) {
    const toml::array* a = rn->as_array();
    if (!a) return r.at(*rn, "completion.ranks: expected an array of integers");
    for (const toml::node& e : *a) {
      if (!e.is_integer() || e.as_integer()->get() < 1 || e.as_integer()->get() > 1000000)
        return r.at(e, "completion.ranks: expected integers of at least 1");
      m.completion.ranks.push_back(static_cast<int>(e.as_integer()->get()));
    }
  }
  MM_TRY(r.get(*c, "tolerance", m.completion.tolerance, "a number"));
  MM_TRY(r.get(*c, "max_iterations", m.completion.maxIterations, "an integer"));
  MM_TRY(r.get(*c, "center", m.completion.center, "true or false"));
  return okStatus();
}

// The [[cell]] tables: labels, motion and skeleton paths, or missing = true.
Status parseManifestCells(const Reader& r, const toml::table& doc, Manifest& m) {
  const toml::node* cells = doc.get("cell");
  if (!cells || !cells->is_array_of_tables()) return r.top("expected [[cell]] tables (at = [...], motion = \"...\")");
  for (const toml::node& cn : *cells->as_array()) {
    const toml::table& t = *cn.as_table();
    ManifestCell c;
    c.line = static_cast<int>(cn.source().begin.line);
    const toml::node* at = t.get("at");
    if (!at) return r.at(cn, "cell: expected at = [one label per mode]");
    auto idx = r.labels(*at, m, "at");
    if (!idx) return idx.error();
    c.at = *idx;
    std::string motion, skeleton;
    MM_TRY(r.get(t, "motion", motion, "a path"));
    MM_TRY(r.get(t, "skeleton", skeleton, "a path"));
    MM_TRY(r.get(t, "missing", c.missing, "true or false"));
    if (c.missing && !motion.empty())
      return r.at(cn, "cell: a cell with missing = true names no motion (the model estimates it)");
    if (!c.missing && motion.empty())
      return r.at(cn, "cell: expected motion = \"path/to/clip.amc\" (or missing = true for an empty cell)");
    c.motion = motion;
    c.skeleton = skeleton;
    m.cells.push_back(std::move(c));
  }
  return okStatus();
}

#undef MM_TRY

}  // namespace

Result<Manifest> parseManifest(std::string_view text, const std::string& fileName,
                               const std::filesystem::path& dataRoot) {
  Reader r{fileName};
  if (Status st = asciiOutsideStrings(text, fileName); !st) return st.error();
  auto doc = parseTomlText(text, fileName);
  if (!doc) return doc.error();
  Manifest m;
  m.file = fileName;
  m.dataRoot = dataRoot;
  for (auto step : {parseManifestHeader, parseManifestModes, parseManifestSettings, parseManifestReference,
                    parseManifestCompletion, parseManifestCells})
    if (Status s = step(r, *doc, m); !s) return s.error();
  if (Status s = m.validate(); !s) return s.error();
  return m;
}

Result<Manifest> readManifest(const std::filesystem::path& path, const std::filesystem::path& dataRoot) {
  auto text = readFile(path);
  if (!text) return text.error();
  return parseManifest(*text, path.string(), dataRoot);
}

namespace {
toml::array labelArray(const Manifest& m, const std::vector<int>& at) {
  toml::array a;
  for (size_t k = 0; k < at.size(); ++k) a.push_back(m.modes[k].labels[static_cast<size_t>(at[k])]);
  return a;
}
}  // namespace

std::string writeManifest(const Manifest& m) {
  std::ostringstream out;
  toml::table head;
  head.insert("name", m.name);
  if (!m.description.empty()) head.insert("description", m.description);
  head.insert("representation", toString(m.representation));
  head.insert("arrangement", toString(m.arrangement));
  head.insert("fps", m.fps);
  head.insert("source_fps", m.sourceFps);
  head.insert("body_mass", m.bodyMass);
  head.insert("reference", labelArray(m, m.reference));
  out << head << "\n";
  for (const NaturalMode& nm : m.modes) {
    toml::array labels;
    for (const auto& l : nm.labels) labels.push_back(l);
    out << "\n[[mode]]\n" << toml::table{{"name", nm.name}, {"labels", labels}} << "\n";
  }
  toml::table align{{"method", toString(m.alignment.method)},
                    {"features", m.alignment.features},
                    {"algorithm", m.alignment.algorithm},
                    {"radius", m.alignment.radius},
                    {"window", m.alignment.window},
                    {"reference", toString(m.alignment.reference)},
                    {"max_run", m.alignment.maxRun},
                    {"centre_window", m.alignment.centreWindow},
                    {"smooth", m.alignment.smooth}};
  out << "\n[alignment]\n" << align << "\n";
  toml::table pre{{"filter", m.preprocess.filter},
                  {"filter_width", m.preprocess.filterWidth},
                  {"normalize", m.preprocess.normalize}};
  out << "\n[preprocess]\n" << pre << "\n";
  const CompletionSettings defaults;
  if (!m.completion.ranks.empty() || m.completion.tolerance != defaults.tolerance ||
      m.completion.maxIterations != defaults.maxIterations || m.completion.center != defaults.center) {
    toml::array ranks;
    for (int x : m.completion.ranks) ranks.push_back(x);
    toml::table c{{"tolerance", m.completion.tolerance}, {"max_iterations", m.completion.maxIterations}};
    if (!ranks.empty()) c.insert("ranks", ranks);
    if (m.completion.center) c.insert("center", true);
    out << "\n[completion]\n" << c << "\n";
  }
  for (const ManifestCell& c : m.cells) {
    toml::table t{{"at", labelArray(m, c.at)}};
    if (c.missing) t.insert("missing", true);
    else t.insert("motion", c.motion.generic_string());
    if (!c.skeleton.empty()) t.insert("skeleton", c.skeleton.generic_string());
    out << "\n[[cell]]\n" << t << "\n";
  }
  return out.str();
}

}  // namespace mm::app
