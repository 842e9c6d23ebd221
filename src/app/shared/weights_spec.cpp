#include "app/shared/weights_spec.h"

#include <charconv>
#include <cmath>

namespace mm::app {

Result<Eigen::VectorXd> parseWeights(const std::string& spec, const std::string& mode,
                                     const std::vector<std::string>& labels) {
  const Eigen::Index n = static_cast<Eigen::Index>(labels.size());
  auto known = [&] {
    std::string s;
    for (size_t i = 0; i < labels.size(); ++i) {
      if (i) s += ", ";
      s += labels[i];
    }
    return s;
  };
  if (spec.empty() || spec == "mean")
    return Eigen::VectorXd(Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n)));
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  size_t start = 0;
  while (start <= spec.size()) {
    size_t end = spec.find(',', start);
    if (end == std::string::npos) end = spec.size();
    const std::string item = spec.substr(start, end - start);
    start = end + 1;
    if (item.empty()) return makeError("--" + mode + " '" + spec + "': empty item; expected label:weight,...");
    const size_t colon = item.rfind(':');
    const std::string label = colon == std::string::npos ? item : item.substr(0, colon);
    double value = 1.0;
    if (colon != std::string::npos) {
      const char* b = item.data() + colon + 1;
      const char* e = item.data() + item.size();
      auto r = std::from_chars(b, e, value);
      if (r.ec != std::errc() || r.ptr != e || !std::isfinite(value))
        return makeError("--" + mode + " '" + item + "': expected label:weight with a number for the weight");
    }
    Eigen::Index idx = -1;
    for (Eigen::Index i = 0; i < n; ++i)
      if (labels[static_cast<size_t>(i)] == label) idx = i;
    if (idx < 0)
      return makeError("--" + mode + ": '" + label + "' is not a label of mode " + mode + " (labels: " + known() + ")");
    w[idx] += value;
    if (end == spec.size()) break;
  }
  return w;
}

Status splitWeightAssignments(const std::vector<std::string>& assignments, std::map<std::string, std::string>& byMode) {
  for (const std::string& text : assignments) {
    size_t start = 0;
    while (start <= text.size()) {
      size_t end = text.find(';', start);
      if (end == std::string::npos) end = text.size();
      const std::string item = text.substr(start, end - start);
      start = end + 1;
      if (!item.empty()) {
        const size_t eq = item.find('=');
        if (eq == std::string::npos) return makeError("--weights '" + item + "': expected mode=label:weight,...");
        byMode[item.substr(0, eq)] = item.substr(eq + 1);
      }
      if (end == text.size()) break;
    }
  }
  return okStatus();
}

Result<std::vector<Eigen::VectorXd>> modeWeights(const std::vector<NaturalMode>& modes,
                                                 const std::map<std::string, std::string>& byMode) {
  for (const auto& [mode, spec] : byMode) {
    bool found = false;
    for (const NaturalMode& nm : modes) found = found || nm.name == mode;
    if (!found && !spec.empty()) return makeError("the model has no mode '" + mode + "'");
  }
  std::vector<Eigen::VectorXd> w;
  for (const NaturalMode& nm : modes) {
    auto it = byMode.find(nm.name);
    auto v = parseWeights(it == byMode.end() ? "mean" : it->second, nm.name, nm.labels);
    if (!v) return v.error();
    w.push_back(*v);
  }
  return w;
}

}  // namespace mm::app
