#include "app/gui/weights.h"

#include <charconv>
#include <cmath>

namespace mm::app {
namespace {
constexpr double kTiny = 1e-12;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}
}  // namespace

void normalize(Eigen::VectorXd& w) {
  if (w.size() == 0) return;
  const double sum = w.sum();
  if (std::abs(sum) < kTiny) {
    w.setConstant(1.0 / static_cast<double>(w.size()));
  } else {
    w /= sum;
  }
}

void setWeight(Eigen::VectorXd& w, int index, double value, WeightMode mode) {
  if (index < 0 || index >= w.size()) return;
  if (mode == WeightMode::kExtrapolate || w.size() == 1) {
    w[index] = mode == WeightMode::kExtrapolate ? value : 1.0;
    return;
  }
  const double othersBefore = w.sum() - w[index];
  const double othersAfter = 1.0 - value;
  w[index] = value;
  if (std::abs(othersBefore) < kTiny) {
    const double share = othersAfter / static_cast<double>(w.size() - 1);
    for (int i = 0; i < w.size(); ++i) {
      if (i != index) w[i] = share;
    }
    return;
  }
  const double scale = othersAfter / othersBefore;
  for (int i = 0; i < w.size(); ++i) {
    if (i != index) w[i] *= scale;
  }
}

Eigen::VectorXd oneHot(int n, int index) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  if (index >= 0 && index < n) w[index] = 1.0;
  return w;
}

Eigen::VectorXd meanWeights(int n) { return n > 0 ? Eigen::VectorXd::Constant(n, 1.0 / n) : Eigen::VectorXd(); }

Eigen::VectorXd halfway(int n, int a, int b) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  if (a >= 0 && a < n) w[a] += 0.5;
  if (b >= 0 && b < n) w[b] += 0.5;
  return w;
}

Result<WeightScript> parseWeightScript(std::string_view text) {
  WeightScript script;
  const size_t eq = text.find('=');
  if (eq == std::string_view::npos || trim(text.substr(0, eq)).empty()) {
    return makeError("--set", 0, 1, "expected MODE=LABEL:WEIGHT[,LABEL:WEIGHT...], got '" + std::string(text) + "'");
  }
  script.mode = std::string(trim(text.substr(0, eq)));
  size_t pos = eq + 1;
  while (pos <= text.size()) {
    size_t end = text.find(',', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view item = trim(text.substr(pos, end - pos));
    const size_t colon = item.rfind(':');
    const int column = static_cast<int>(pos) + 1;
    if (colon == std::string_view::npos || colon == 0) {
      return makeError("--set", 0, column, "expected LABEL:WEIGHT, got '" + std::string(item) + "'");
    }
    const std::string_view number = trim(item.substr(colon + 1));
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
    if (ec != std::errc() || ptr != number.data() + number.size() || !std::isfinite(value)) {
      return makeError("--set", 0, column, "expected a number after ':', got '" + std::string(number) + "'");
    }
    script.values.emplace_back(std::string(trim(item.substr(0, colon))), value);
    pos = end + 1;
  }
  return script;
}

Status applyWeightScript(const WeightScript& script, const std::vector<std::string>& labels, Eigen::VectorXd& w) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(static_cast<int>(labels.size()));
  for (const auto& [label, value] : script.values) {
    int found = -1;
    for (size_t i = 0; i < labels.size(); ++i) {
      if (labels[i] == label) found = static_cast<int>(i);
    }
    if (found < 0) {
      std::string known;
      for (const auto& l : labels) known += (known.empty() ? "" : ", ") + l;
      return makeError("--set", 0, 0,
                       "mode '" + script.mode + "' has no label '" + label + "' (labels: " + known + ")");
    }
    out[found] = value;
  }
  w = out;
  return okStatus();
}

}  // namespace mm::app
