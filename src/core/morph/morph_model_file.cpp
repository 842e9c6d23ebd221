// MorphModel::save / load: the model file of tensor/tucker_file.h with a metadata text that holds what synthesis needs:
//   modemorph-morph 1 | name= | representation= | arrangement= | fps= | frames= | reference= | seed= |
//   [decomposition=hosvd|st-hosvd|hooi: the stored Tucker model is truncated, not lossless] |
//   [estimated=linear cell indices] | asf-bytes=N followed by the reference skeleton as ASF text.
// Version 2 (sparse data sets) adds the `estimated=` line (the cells filled by completion, may be empty); version 1
// files (no such line, every cell observed) still load.
// Version 3 (usable synthesis, clip_synthesis.h) adds `source-fps=` and per observed cell `cell-warp=<cell> <frame
// of its clip at each timeline frame>`, `cell-seconds=<cell> <its clip's duration at the source rate>`,
// `cell-contacts=<cell> <one 0/1 string per foot point>`, `cell-contact-y=<cell> <height per foot point>` and
// `cell-bones=<cell> <offset x y z per joint> <tip x y z per joint>`; older files load without them (synthesis then
// says what it cannot do).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/io/asf.h"
#include "core/io/skeleton_builder.h"
#include "core/morph/detail/morph_model_data.h"
#include "core/morph/morph_model.h"
#include "core/tensor/tucker_file.h"

namespace mm {

namespace {

constexpr const char* kMagicLine = "modemorph-morph 3";
constexpr const char* kMagicLineV2 = "modemorph-morph 2";
constexpr const char* kMagicLineV1 = "modemorph-morph 1";

std::string formatDoubles(const Eigen::VectorXd& v) {
  std::string s;
  char buf[32];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", v[i]);
    if (i) s += ' ';
    s += buf;
  }
  return s;
}

std::string formatVector(const std::vector<double>& v) {
  return formatDoubles(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
}

// The version-3 lines of every observed cell that has its traits.
void writeCellTraits(std::ostringstream& meta, const MorphModelData& d) {
  meta << "\nsource-fps=" << formatDoubles(Eigen::VectorXd::Constant(1, d.sourceFps));
  for (size_t c = 0; c < d.warpTimes.size(); ++c) {
    if (d.warpTimes[c].empty()) continue;
    meta << "\ncell-warp=" << c << " " << formatVector(d.warpTimes[c]);
    if (c < d.cellSeconds.size()) meta << "\ncell-seconds=" << c << " " << formatVector({d.cellSeconds[c]});
    if (c < d.bones.size() && !d.bones[c].empty()) meta << "\ncell-bones=" << c << " " << formatVector(d.bones[c]);
    if (c < d.contacts.size() && !d.contacts[c].empty()) {
      meta << "\ncell-contacts=" << c;
      for (const std::vector<unsigned char>& point : d.contacts[c]) {
        meta << ' ';
        for (unsigned char b : point) meta << (b ? '1' : '0');
      }
      meta << "\ncell-contact-y=" << c << " " << formatVector(d.contactY[c]);
    }
  }
}

// "<cell> rest": the cell index (below `cells`) and the rest of the value.
bool splitCell(const std::string& value, size_t& cell, std::string_view& rest) {
  const size_t sp = value.find(' ');
  const std::string_view head(value.data(), sp == std::string::npos ? value.size() : sp);
  auto r = std::from_chars(head.data(), head.data() + head.size(), cell);
  if (r.ec != std::errc() || r.ptr != head.data() + head.size()) return false;
  rest = sp == std::string::npos ? std::string_view() : std::string_view(value).substr(sp + 1);
  return true;
}

struct CellLine {
  size_t cell;
  std::string key;
  std::string value;
  int line;
};

bool parseDoubles(std::string_view s, std::vector<double>& out);

// The version-3 cell lines into d (its modes, frames and skeleton known).
Status readCellTraits(const std::vector<CellLine>& lines, MorphModelData& d, const std::string& file) {
  const size_t cells = d.manifest.cellCount();
  const size_t joints = d.skeletons.empty() ? 0 : d.skeletons[0].joints.size();
  if (lines.empty()) return okStatus();
  d.warpTimes.assign(cells, {});
  d.contacts.assign(cells, {});
  d.contactY.assign(cells, {});
  d.bones.assign(cells, {});
  d.cellSeconds.assign(cells, 0.0);
  for (const CellLine& l : lines) {
    const auto bad = [&](const std::string& what) {
      return makeError(file, 0, 0, "model metadata line " + std::to_string(l.line) + ": " + l.key + ": " + what);
    };
    if (l.cell >= cells)
      return bad("cell " + std::to_string(l.cell) + " is outside the model's " + std::to_string(cells));
    std::vector<double> nums;
    if (l.key == "cell-contacts") {
      ContactMask mask;
      std::string_view rest = l.value;
      while (!rest.empty()) {
        const size_t sp = rest.find(' ');
        const std::string_view bits = rest.substr(0, sp);
        if (bits.size() != static_cast<size_t>(d.frames) || bits.find_first_not_of("01") != std::string_view::npos)
          return bad("expected one 0/1 string of " + std::to_string(d.frames) + " frames per foot point");
        std::vector<unsigned char> m;
        for (char b : bits) m.push_back(b == '1' ? 1 : 0);
        mask.push_back(std::move(m));
        rest = sp == std::string_view::npos ? std::string_view() : rest.substr(sp + 1);
      }
      d.contacts[l.cell] = std::move(mask);
      continue;
    }
    if (!parseDoubles(l.value, nums)) return bad("expected numbers");
    for (double v : nums)
      if (!std::isfinite(v)) return bad("expected finite numbers");
    if (l.key == "cell-warp") {
      if (nums.size() != static_cast<size_t>(d.frames)) return bad("expected one time per timeline frame");
      for (size_t t = 1; t < nums.size(); ++t)
        if (nums[t] < nums[t - 1] || nums[0] < 0.0) return bad("the times must be non-negative and increasing");
      d.warpTimes[l.cell] = std::move(nums);
    } else if (l.key == "cell-seconds") {
      if (nums.size() != 1 || !(nums[0] >= 0.0)) return bad("expected one duration in seconds");
      d.cellSeconds[l.cell] = nums[0];
    } else if (l.key == "cell-bones") {
      if (nums.size() != 6 * joints) return bad("expected an offset and a tip (6 numbers) per joint of the skeleton");
      d.bones[l.cell] = std::move(nums);
    } else {
      d.contactY[l.cell] = std::move(nums);
    }
  }
  for (size_t c = 0; c < cells; ++c)
    if (d.contacts[c].size() != d.contactY[c].size())
      return makeError(file, 0, 0, "cell " + std::to_string(c) + ": foot contacts and their heights do not match");
  return okStatus();
}

bool parseDoubles(std::string_view s, std::vector<double>& out) {
  out.clear();
  const char* p = s.data();
  const char* end = s.data() + s.size();
  while (p < end) {
    while (p < end && *p == ' ') ++p;
    if (p >= end) break;
    double v = 0;
    auto r = std::from_chars(p, end, v);
    if (r.ec != std::errc()) return false;
    out.push_back(v);
    p = r.ptr;
  }
  return true;
}

}  // namespace

Status MorphModel::save(const std::filesystem::path& path, const WriteOptions& options) const {
  const MorphModelData& d = *d_;
  auto asf = writeAsf(skeleton());
  if (!asf) return makeError(path.string(), 0, 0, "cannot store the skeleton: " + asf.error().message);
  StoredModel s;
  s.model = d.full;
  for (size_t k = 0; k < d.modeNames.size(); ++k) {
    ModeInfo m;
    m.name = d.modeNames[k];
    const int t = d.technicalModes();
    if (static_cast<int>(k) >= t) {
      m.kind = ModeKind::Natural;
      m.labels = d.manifest.modes[k - static_cast<size_t>(t)].labels;
    } else if (m.name == "dof") {
      m.labels = d.codec->names();
    }
    s.modes.push_back(std::move(m));
  }
  std::ostringstream meta;
  meta << kMagicLine << "\nname=" << d.manifest.name << "\nrepresentation=" << toString(d.manifest.representation)
       << "\narrangement=" << toString(d.manifest.arrangement)
       << "\nfps=" << formatDoubles(Eigen::VectorXd::Constant(1, d.fps)) << "\nframes=" << d.frames << "\nreference=";
  for (size_t k = 0; k < d.manifest.reference.size(); ++k) meta << (k ? " " : "") << d.manifest.reference[k];
  if (!d.decomposition.empty()) meta << "\ndecomposition=" << d.decomposition;
  meta << "\nseed=" << formatDoubles(d.seed) << "\nestimated=";
  bool firstEstimated = true;
  for (size_t i = 0; i < d.estimated.size(); ++i)
    if (d.estimated[i]) {
      meta << (firstEstimated ? "" : " ") << i;
      firstEstimated = false;
    }
  writeCellTraits(meta, d);
  meta << "\nasf-bytes=" << asf->size() << "\n" << *asf;
  s.metadata = meta.str();
  return saveModelFile(path, s, options);
}

Result<MorphModel> MorphModel::load(const std::filesystem::path& path) {
  auto stored = loadModelFile(path);
  if (!stored) return stored.error();
  const std::string file = path.string();
  const std::string& meta = stored->metadata;
  auto bad = [&](int line, const std::string& what) {
    return makeError(file, 0, 0, "model metadata line " + std::to_string(line) + ": " + what);
  };
  MorphModel model;
  MorphModelData& d = *model.d_;
  size_t pos = 0;
  int line = 0;
  std::string asfText;
  std::vector<double> estimated;
  std::vector<CellLine> cellLines;  // read once the modes (and so the cell count) are known
  while (pos < meta.size()) {
    const size_t nl = meta.find('\n', pos);
    const std::string l = meta.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    pos = nl == std::string::npos ? meta.size() : nl + 1;
    ++line;
    if (line == 1) {
      if (l != kMagicLine && l != kMagicLineV2 && l != kMagicLineV1)
        return bad(line, "expected '" + std::string(kMagicLine) + "': not a modemorph morph model");
      continue;
    }
    const size_t eq = l.find('=');
    if (eq == std::string::npos) return bad(line, "expected key=value");
    const std::string key = l.substr(0, eq), value = l.substr(eq + 1);
    std::vector<double> nums;
    if (key == "name") d.manifest.name = value;
    else if (key == "representation")
      d.manifest.representation = value == "quaternion" ? Representation::kQuaternion : Representation::kEuler;
    else if (key == "decomposition") d.decomposition = value;
    else if (key == "arrangement")
      d.manifest.arrangement = value == "data" ? Arrangement::kData : Arrangement::kFrameDof;
    else if (key == "estimated") {
      if (!parseDoubles(value, estimated)) return bad(line, "estimated: expected cell indices");
    } else if (key == "fps" || key == "frames" || key == "reference" || key == "seed") {
      if (!parseDoubles(value, nums)) return bad(line, key + ": expected numbers");
      if (key == "fps" && nums.size() == 1) d.fps = nums[0];
      else if (key == "frames" && nums.size() == 1) d.frames = static_cast<int>(nums[0]);
      else if (key == "reference")
        for (double v : nums) d.manifest.reference.push_back(static_cast<int>(v));
      else if (key == "seed") d.seed = Eigen::Map<Eigen::VectorXd>(nums.data(), static_cast<Eigen::Index>(nums.size()));
      else return bad(line, key + ": expected one number");
    } else if (key == "source-fps") {
      if (!parseDoubles(value, nums) || nums.size() != 1 || !(nums[0] > 0.0))
        return bad(line, "source-fps: expected a rate");
      d.sourceFps = nums[0];
    } else if (key == "cell-warp" || key == "cell-bones" || key == "cell-contacts" || key == "cell-contact-y" ||
               key == "cell-seconds") {
      size_t cell = 0;
      std::string_view rest;
      if (!splitCell(value, cell, rest)) return bad(line, key + ": expected a cell index first");
      cellLines.push_back({cell, key, std::string(rest), line});
    } else if (key == "asf-bytes") {
      size_t n = 0;
      auto r = std::from_chars(value.data(), value.data() + value.size(), n);
      if (r.ec != std::errc() || n > meta.size() - pos) return bad(line, "asf-bytes: the skeleton is truncated");
      asfText = meta.substr(pos, n);
      pos = meta.size();
    } else {
      return bad(line, "unknown key '" + key + "'");
    }
  }
  auto raw = parseAsf(asfText, file + " (embedded skeleton)");
  if (!raw) return raw.error();
  auto sk = buildSkeleton(*raw);
  if (!sk) return sk.error();
  d.manifest.fps = d.fps;
  const int t = d.manifest.arrangement == Arrangement::kData ? 1 : 2;
  if (stored->modes.size() < static_cast<size_t>(t)) return makeError(file, 0, 0, "the model has too few modes");
  for (size_t k = 0; k < stored->modes.size(); ++k) {
    d.modeNames.push_back(stored->modes[k].name);
    if (static_cast<int>(k) >= t) d.manifest.modes.push_back({stored->modes[k].name, stored->modes[k].labels});
  }
  auto codec = DofCodec::make(*sk, d.manifest.representation);
  if (!codec) return codec.error();
  d.codec.emplace(std::move(*codec));
  const TensorDims dims = stored->model.dims();
  const Eigen::Index technical = t == 1 ? dims[0] : dims[0] * dims[1];
  if (d.frames <= 0 || technical != static_cast<Eigen::Index>(d.frames) * d.codec->width())
    return makeError(file, 0, 0, "the model's technical modes do not match its skeleton and frame count");
  if (d.seed.size() != sk->dofCount())
    return makeError(file, 0, 0, "the model's seed frame does not match its skeleton");
  d.estimated.assign(d.manifest.cellCount(), false);
  for (double v : estimated) {
    if (!(v >= 0.0 && v < static_cast<double>(d.estimated.size())) || v != std::floor(v))
      return makeError(file, 0, 0, "the model's estimated cells name a cell outside its modes");
    d.estimated[static_cast<size_t>(v)] = true;
  }
  d.completion.missingCells = static_cast<int>(estimated.size());
  d.skeletons = {std::move(*sk)};
  if (Status st = readCellTraits(cellLines, d, file); !st) return st.error();
  d.referenceCell = 0;
  d.full = std::move(stored->model);
  if (Status s = model.setRanks(model.fullRanks()); !s) return s.error();
  return model;
}

}  // namespace mm
