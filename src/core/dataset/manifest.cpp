#include "core/dataset/manifest.h"

#include <algorithm>
#include <set>

namespace mm {

size_t Manifest::cellCount() const {
  size_t n = modes.empty() ? 0 : 1;
  for (const NaturalMode& m : modes) n *= m.labels.size();
  return n;
}

long Manifest::linearIndex(const std::vector<int>& at) const {
  if (at.size() != modes.size()) return -1;
  long idx = 0, stride = 1;
  for (size_t k = 0; k < modes.size(); ++k) {
    if (at[k] < 0 || static_cast<size_t>(at[k]) >= modes[k].labels.size()) return -1;
    idx += at[k] * stride;
    stride *= static_cast<long>(modes[k].labels.size());
  }
  return idx;
}

std::string Manifest::describe(const std::vector<int>& at) const {
  std::string s;
  for (size_t k = 0; k < modes.size() && k < at.size(); ++k) {
    if (k) s += ", ";
    s += modes[k].name + "=";
    s += (at[k] >= 0 && static_cast<size_t>(at[k]) < modes[k].labels.size())
             ? modes[k].labels[static_cast<size_t>(at[k])]
             : "?";
  }
  return s;
}

std::filesystem::path Manifest::resolve(const std::filesystem::path& p) const {
  if (p.empty() || p.is_absolute()) return p;
  return dataRoot / p;
}

std::vector<int> Manifest::cellLabels(size_t linear) const {
  std::vector<int> at(modes.size());
  for (size_t k = 0; k < modes.size(); ++k) {
    const size_t n = std::max<size_t>(1, modes[k].labels.size());
    at[k] = static_cast<int>(linear % n);
    linear /= n;
  }
  return at;
}

std::vector<bool> Manifest::observedCells() const {
  std::vector<bool> observed(cellCount(), false);
  for (const ManifestCell& c : cells) {
    const long i = linearIndex(c.at);
    if (i >= 0 && !c.missing) observed[static_cast<size_t>(i)] = true;
  }
  return observed;
}

size_t Manifest::missingCellCount() const {
  const std::vector<bool> o = observedCells();
  return static_cast<size_t>(std::count(o.begin(), o.end(), false));
}

Status Manifest::validate() const {
  const std::string f = file.string();
  if (modes.empty()) return makeError(f, 0, 0, "no natural modes: expected [[mode]] tables with a name and labels");
  std::set<std::string> names;
  for (const NaturalMode& m : modes) {
    if (m.name.empty()) return makeError(f, 0, 0, "a mode has no name");
    if (!names.insert(m.name).second) return makeError(f, 0, 0, "mode '" + m.name + "' is declared twice");
    if (m.labels.empty()) return makeError(f, 0, 0, "mode '" + m.name + "' has no labels");
    std::set<std::string> seen;
    for (const std::string& l : m.labels)
      if (!seen.insert(l).second) return makeError(f, 0, 0, "mode '" + m.name + "' lists label '" + l + "' twice");
  }
  const size_t n = cellCount();
  if (n > kMaxManifestCells)
    return makeError(
        f, 0, 0, "the modes span " + std::to_string(n) + " cells; the limit is " + std::to_string(kMaxManifestCells));
  std::vector<int> filled(n, 0);
  for (const ManifestCell& c : cells) {
    const long i = linearIndex(c.at);
    if (i < 0) return makeError(f, c.line, 0, "cell labels do not match the modes");
    if (filled[static_cast<size_t>(i)]++)
      return makeError(f, c.line, 0, "cell (" + describe(c.at) + ") is filled twice");
    if (c.missing && !c.motion.empty())
      return makeError(f, c.line, 0, "cell (" + describe(c.at) + ") is marked missing but names a motion file");
    if (!c.missing && c.motion.empty())
      return makeError(f, c.line, 0, "cell (" + describe(c.at) + ") has no motion file");
  }
  if (linearIndex(reference) < 0) return makeError(f, 0, 0, "the reference cell does not name a label of every mode");
  const std::vector<bool> observed = observedCells();
  if (!observed[static_cast<size_t>(linearIndex(reference))])
    return makeError(f, 0, 0,
                     "the reference cell (" + describe(reference) + ") is missing: the reference needs a clip");
  for (size_t k = 0; k < modes.size(); ++k) {
    std::vector<int> seen(modes[k].labels.size(), 0);
    for (size_t i = 0; i < n; ++i)
      if (observed[i]) seen[static_cast<size_t>(cellLabels(i)[k])] = 1;
    for (size_t l = 0; l < seen.size(); ++l)
      if (!seen[l])
        return makeError(f, 0, 0,
                         "label '" + modes[k].labels[l] + "' of mode '" + modes[k].name +
                             "' has no observed cell: every label needs at least one clip");
  }
  if (!completion.ranks.empty()) {
    const size_t want = completion.ranks.size();
    if (want != modes.size() && want != modes.size() + 2)
      return makeError(f, 0, 0,
                       "completion.ranks: expected " + std::to_string(modes.size()) +
                           " ranks (one per natural mode) or " + std::to_string(modes.size() + 2) +
                           " (frames, dofs, then the natural modes)");
    for (int r : completion.ranks)
      if (r < 1) return makeError(f, 0, 0, "completion.ranks: every rank must be at least 1");
  }
  if (!(completion.tolerance > 0.0 && completion.tolerance < 1.0))
    return makeError(f, 0, 0, "completion.tolerance must be in (0, 1)");
  if (completion.maxIterations < 1 || completion.maxIterations > 100000)
    return makeError(f, 0, 0, "completion.max_iterations must be in 1..100000");
  if (!(fps > 0.0 && fps <= 1000.0)) return makeError(f, 0, 0, "fps must be in (0, 1000]");
  if (!(sourceFps > 0.0 && sourceFps <= 10000.0)) return makeError(f, 0, 0, "source_fps must be in (0, 10000]");
  if (!(bodyMass > 0.0 && bodyMass < 1000.0)) return makeError(f, 0, 0, "body_mass must be in (0, 1000) kg");
  if (alignment.radius < 1 || alignment.radius > 10000)
    return makeError(f, 0, 0, "alignment.radius must be in 1..10000");
  if (alignment.window < 1 || alignment.window > 1000) return makeError(f, 0, 0, "alignment.window must be in 1..1000");
  if (alignment.maxRun < 0 || alignment.maxRun > kMaxAlignmentRun)
    return makeError(f, 0, 0, "alignment.max_run must be in 0.." + std::to_string(kMaxAlignmentRun));
  if (alignment.smooth < 0 || alignment.smooth > 1000) return makeError(f, 0, 0, "alignment.smooth must be in 0..1000");
  if (alignment.algorithm != "exact" && alignment.algorithm != "imdtw")
    return makeError(f, 0, 0, "alignment.algorithm must be 'exact' or 'imdtw'");
  if (preprocess.filterWidth < 1 || preprocess.filterWidth > 101)
    return makeError(f, 0, 0, "preprocess.filter_width must be in 1..101");
  return okStatus();
}

const char* toString(Representation r) { return r == Representation::kEuler ? "euler" : "quaternion"; }
const char* toString(Arrangement a) { return a == Arrangement::kData ? "data" : "frame-dof"; }
const char* toString(AlignmentMethod m) {
  switch (m) {
    case AlignmentMethod::kDtw:
      return "dtw";
    case AlignmentMethod::kLinear:
      return "linear";
    case AlignmentMethod::kNone:
      return "none";
  }
  return "?";
}

const char* toString(AlignmentReference r) {
  switch (r) {
    case AlignmentReference::kTake:
      return "take";
    case AlignmentReference::kStyle:
      return "style";
    case AlignmentReference::kMean:
      return "mean";
  }
  return "?";
}

}  // namespace mm
