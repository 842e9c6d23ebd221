// MorphModel::save / load: the model file of tensor/tucker_file.h with a metadata text that holds what synthesis needs:
//   modemorph-morph 1 | name= | representation= | arrangement= | fps= | frames= | reference= | seed= |
//   [decomposition=hosvd|st-hosvd|hooi: the stored Tucker model is truncated, not lossless] |
//   [estimated=linear cell indices] | asf-bytes=N followed by the reference skeleton as ASF text.
// Version 2 (sparse data sets) adds the `estimated=` line (the cells filled by completion, may be empty); version 1
// files (no such line, every cell observed) still load.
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

constexpr const char* kMagicLine = "modemorph-morph 2";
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
  while (pos < meta.size()) {
    const size_t nl = meta.find('\n', pos);
    const std::string l = meta.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    pos = nl == std::string::npos ? meta.size() : nl + 1;
    ++line;
    if (line == 1) {
      if (l != kMagicLine && l != kMagicLineV1)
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
  d.referenceCell = 0;
  d.full = std::move(stored->model);
  if (Status s = model.setRanks(model.fullRanks()); !s) return s.error();
  return model;
}

}  // namespace mm
