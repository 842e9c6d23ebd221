#include "core/studies/holdout_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "core/morph/morph_completion.h"

namespace mm {

namespace {

// Hidden sets, one per trial.
Result<std::vector<std::vector<int>>> drawTrials(const Manifest& m, const std::vector<bool>& visible, int reference,
                                                 const HoldoutOptions& o, std::string& design) {
  std::vector<int> candidates;
  for (size_t i = 0; i < visible.size(); ++i)
    if (visible[i] && static_cast<int>(i) != reference) candidates.push_back(static_cast<int>(i));
  const int nVisible = static_cast<int>(std::count(visible.begin(), visible.end(), true));
  std::vector<std::vector<int>> trials;
  auto covered = [&](const std::vector<int>& pick) {  // every label keeps a visible cell
    std::vector<bool> left = visible;
    for (int h : pick) left[static_cast<size_t>(h)] = false;
    for (size_t mode = 0; mode < m.modes.size(); ++mode)
      for (size_t l = 0; l < m.modes[mode].labels.size(); ++l) {
        bool seen = false;
        for (size_t i = 0; i < left.size() && !seen; ++i)
          seen = left[i] && m.cellLabels(i)[mode] == static_cast<int>(l);
        if (!seen) return false;
      }
    return true;
  };
  if (o.groups) {  // cells sharing every label but the last mode's
    const size_t last = m.modes.size() - 1;
    const size_t groupSize = m.cellCount() / m.modes[last].labels.size();
    const size_t refGroup = static_cast<size_t>(reference) % groupSize;  // last mode slowest
    int skipped = 0;
    for (size_t g = 0; g < groupSize; ++g) {
      std::vector<int> pick;
      for (size_t i = g; i < visible.size(); i += groupSize)
        if (visible[i]) pick.push_back(static_cast<int>(i));
      if (g == refGroup || pick.empty()) continue;
      if (covered(pick)) trials.push_back(std::move(pick));
      else ++skipped;
    }
    design = "every take of one " + m.modes[0].name + (m.modes.size() >= 3 ? "+" + m.modes[1].name : std::string()) +
             " group at once, each group but the reference's in turn (" + std::to_string(trials.size()) + " trials)";
    if (skipped)
      design += "; " + std::to_string(skipped) + " groups skipped: hiding them leaves a label without a clip";
    if (trials.empty()) return makeError("holdout: no group can be hidden");
    return trials;
  }
  if (o.fraction <= 0.0 && o.hide == 1) {
    int skipped = 0;
    for (int c : candidates) {
      if (o.maxCells > 0 && static_cast<int>(trials.size()) >= o.maxCells) break;
      if (covered({c})) trials.push_back({c});
      else ++skipped;
    }
    design = o.maxCells > 0
                 ? "the first " + std::to_string(trials.size()) + " visible cells in linear order, one at a time"
                 : "each visible cell but the reference in turn (" + std::to_string(trials.size()) + " trials)";
    if (skipped) design += "; " + std::to_string(skipped) + " cells skipped: hiding them leaves a label without a clip";
    if (trials.empty()) return makeError("holdout: no cell can be hidden (every cell is the only clip of a label)");
    return trials;
  }
  if (o.fraction < 0.0 || o.fraction >= 1.0) return makeError("holdout: the fraction must be in (0, 1)");
  const int k = o.fraction > 0.0 ? std::max(1, static_cast<int>(std::lround(o.fraction * nVisible))) : o.hide;
  if (k < 1 || k > static_cast<int>(candidates.size()))
    return makeError("holdout: cannot hide " + std::to_string(k) + " cells: " + std::to_string(candidates.size()) +
                     " visible cells besides the reference");
  if (o.trials < 1) return makeError("holdout: at least one trial is needed");
  std::mt19937_64 rng(o.seed);
  for (int t = 0; t < o.trials; ++t) {
    bool ok = false;
    std::vector<int> pick;
    for (int attempt = 0; attempt < 1000 && !ok; ++attempt) {
      std::vector<int> c = candidates;
      for (size_t i = c.size() - 1; i > 0; --i) std::swap(c[i], c[static_cast<size_t>(rng() % (i + 1))]);
      pick.assign(c.begin(), c.begin() + k);
      ok = covered(pick);
    }
    if (!ok)
      return makeError("holdout: no draw of " + std::to_string(k) +
                       " hidden cells keeps a visible cell for every label");
    std::sort(pick.begin(), pick.end());
    trials.push_back(std::move(pick));
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "%d random draws (seed %llu) of %d hidden cells (%.0f %% of %d visible)", o.trials,
                static_cast<unsigned long long>(o.seed), k, 100.0 * k / nVisible, nVisible);
  design = buf;
  return trials;
}

// The baseline for `cell`: mean of visible cells sharing labels (see the header), its clip count and basis.
Eigen::MatrixXd baselineBlock(const MorphModel& d, const std::vector<bool>& visible, int cell, int& count,
                              std::string& basis) {
  const Manifest& m = d.manifest();
  const Tensor& data = d.dataTensor();
  const auto at = m.cellLabels(static_cast<size_t>(cell));
  const size_t last = at.size() - 1;
  const Eigen::Index block = d.frameCount() * data.dim(1);
  auto pass = [&](size_t from, size_t to) {  // cells agreeing on modes [from, to)
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(block);
    count = 0;
    for (size_t i = 0; i < visible.size(); ++i) {
      if (!visible[i]) continue;
      const auto li = m.cellLabels(i);
      bool same = true;
      for (size_t k = from; k < to && same; ++k) same = li[k] == at[k];
      if (!same) continue;
      sum += Eigen::Map<const Eigen::VectorXd>(data.data() + static_cast<Eigen::Index>(i) * block, block);
      ++count;
    }
    return sum;
  };
  Eigen::VectorXd sum = pass(0, last);
  basis = at.size() >= 3 ? "same " + m.modes[0].name + "+" + m.modes[1].name : "same labels but the last";
  if (count == 0 && at.size() >= 3) {
    sum = pass(1, last);
    basis = "same " + m.modes[1].name;
  }
  if (count == 0) {
    sum = pass(0, 0);
    basis = "all visible";
  }
  sum /= std::max(1, count);
  return Eigen::Map<const Eigen::MatrixXd>(sum.data(), d.frameCount(), data.dim(1));
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

}  // namespace

Result<HoldoutReport> runHoldoutStudy(const MorphModel& model, const HoldoutOptions& o, const ProgressFn& progress,
                                      const CancelToken* cancel) {
  if (!model.hasClips())
    return makeError("holdout: the study needs the aligned clips; build the model from its manifest");
  const Manifest& m = model.manifest();
  const Tensor& data = model.dataTensor();
  const int frames = model.frameCount();
  std::vector<bool> visible(static_cast<size_t>(model.cellCount()), true);
  for (size_t i = 0; i < visible.size(); ++i) visible[i] = !model.cellEstimated(static_cast<int>(i));
  HoldoutReport r;
  r.dataSet = m.name;
  r.representation = toString(m.representation);
  r.frames = frames;
  r.dofs = static_cast<int>(data.dim(1));
  r.cells = static_cast<int>(visible.size());
  r.visibleCells = static_cast<int>(std::count(visible.begin(), visible.end(), true));
  auto ranks = resolveCompletionRanks(o.completion, data.dims());
  if (!ranks) return ranks.error();
  r.ranks = *ranks;
  r.tolerance = o.completion.tolerance;
  r.maxIterations = o.completion.maxIterations;
  auto trials = drawTrials(m, visible, model.referenceCell(), o, r.design);
  if (!trials) return trials.error();

  const auto start = std::chrono::steady_clock::now();
  const Eigen::Index block = frames * data.dim(1);
  auto blockOf = [&](const Tensor& x, int cell) {
    return Eigen::Map<const Eigen::MatrixXd>(x.data() + static_cast<Eigen::Index>(cell) * block, frames, data.dim(1));
  };
  std::vector<double> degC, degB;
  for (size_t t = 0; t < trials->size(); ++t) {
    if (cancel && (*cancel)()) return makeError("holdout study cancelled");
    if (progress)
      progress(double(t) / double(trials->size()),
               "trial " + std::to_string(t + 1) + " of " + std::to_string(trials->size()));
    const std::vector<int>& hidden = (*trials)[t];
    std::vector<bool> mask = visible;
    for (int h : hidden) mask[static_cast<size_t>(h)] = false;
    Tensor guess = data;
    fillMissingCells(guess, m, mask);
    Tensor x = data;
    auto c = completeMissingCells(x, m, mask, o.completion);
    if (!c) return c.error();
    r.trials.push_back({static_cast<int>(hidden.size()), c->iterations, c->converged, c->residual});
    for (int h : hidden) {
      HoldoutCell hc;
      hc.trial = static_cast<int>(t);
      hc.cell = h;
      hc.label = m.describe(m.cellLabels(static_cast<size_t>(h)));
      hc.completed = model.cellErrors(h, blockOf(x, h));
      hc.firstGuess = model.cellErrors(h, blockOf(guess, h));
      hc.baseline = model.cellErrors(h, baselineBlock(model, mask, h, hc.baselineClips, hc.baselineBasis));
      degC.push_back(hc.completed.meanDegrees);
      degB.push_back(hc.baseline.meanDegrees);
      r.hidden.push_back(std::move(hc));
    }
  }
  HoldoutSummary& s = r.summary;
  s.cells = static_cast<int>(r.hidden.size());
  for (const HoldoutCell& h : r.hidden) {
    s.completed.addMeanOf(h.completed, s.cells);
    s.baseline.addMeanOf(h.baseline, s.cells);
    s.firstGuess.addMeanOf(h.firstGuess, s.cells);
    s.completionBetterDegrees += h.completed.meanDegrees < h.baseline.meanDegrees ? 1 : 0;
    s.completionBetterCm += h.completed.meanCm < h.baseline.meanCm ? 1 : 0;
  }
  s.medianCompletedDegrees = median(degC);
  s.medianBaselineDegrees = median(degB);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (progress) progress(1.0, "done");
  return r;
}

Result<HoldoutReport> runHoldoutStudy(const Manifest& manifest, const HoldoutOptions& o, const ProgressFn& progress,
                                      const CancelToken* cancel) {
  ProgressFn buildProgress, studyProgress;
  if (progress) {
    buildProgress = [&](double f, const std::string& s) { progress(0.3 * f, s); };
    studyProgress = [&](double f, const std::string& s) { progress(0.3 + 0.7 * f, s); };
  }
  auto model = buildMorphModel(manifest, buildProgress, cancel);
  if (!model) return model.error();
  return runHoldoutStudy(*model, o, studyProgress, cancel);
}

}  // namespace mm
