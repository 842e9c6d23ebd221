// holdoutMarkdown / holdoutCsv (core/studies/holdout_study.h).
#include <cstdio>
#include <sstream>

#include "core/studies/detail/table_text.h"
#include "core/studies/holdout_study.h"

namespace mm {

using detail::fixedText;

namespace {
std::string ranksText(const std::vector<int>& r, const char* sep) {
  std::string s;
  for (size_t k = 0; k < r.size(); ++k) {
    if (k) s += sep;
    s += std::to_string(r[k]);
  }
  return s;
}
std::string csvField(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
}  // namespace

std::string holdoutMarkdown(const HoldoutReport& r) {
  std::ostringstream o;
  const HoldoutSummary& s = r.summary;
  int iterations = 0, converged = 0;
  double residual = 0.0;
  for (const HoldoutTrial& t : r.trials) {
    iterations = std::max(iterations, t.iterations);
    converged += t.converged ? 1 : 0;
    residual = std::max(residual, t.residual);
  }
  o << "Data set `" << r.dataSet << "` (" << r.representation << "): " << r.visibleCells << " clips of " << r.cells
    << " cells, " << r.frames << " frames, " << r.dofs << " values per frame.\n\n"
    << "Hidden: " << r.design << ". Completion ranks " << ranksText(r.ranks, " x ") << " (frames x dofs x natural "
    << "modes), tolerance " << r.tolerance << ", at most " << r.maxIterations << " iterations; " << converged << " of "
    << r.trials.size() << " trials converged, at most " << iterations << " iterations, largest residual on the "
    << "visible entries " << fixedText(residual, 4) << ". Trials took " << fixedText(r.seconds, 1) << " s.\n\n"
    << "Baseline: the mean of the same actor's visible takes of the same style (cells sharing every label but the "
    << "last mode), in the tensor's values, decoded like the completion. First guess: the completion's "
    << "initialisation (the mean of the same actor's visible cells, every style).\n\n"
    << "| estimate | mean E (degrees) | median E (degrees) | mean joint error (cm) | max joint error (cm) | better "
       "than baseline (E / cm) |\n"
    << "|---|---:|---:|---:|---:|---:|\n"
    << "| completion | " << fixedText(s.completed.meanDegrees, 2) << " | " << fixedText(s.medianCompletedDegrees, 2)
    << " | " << fixedText(s.completed.meanCm, 2) << " | " << fixedText(s.completed.maxCm, 1) << " | "
    << s.completionBetterDegrees << " / " << s.completionBetterCm << " of " << s.cells << " |\n"
    << "| baseline (actor+style mean) | " << fixedText(s.baseline.meanDegrees, 2) << " | "
    << fixedText(s.medianBaselineDegrees, 2) << " | " << fixedText(s.baseline.meanCm, 2) << " | "
    << fixedText(s.baseline.maxCm, 1) << " | - |\n"
    << "| first guess (actor mean) | " << fixedText(s.firstGuess.meanDegrees, 2) << " | - | "
    << fixedText(s.firstGuess.meanCm, 2) << " | " << fixedText(s.firstGuess.maxCm, 1) << " | - |\n\n"
    << "| trial | hidden cell | completion E (deg) | completion (cm) | baseline E (deg) | baseline (cm) | baseline "
       "basis | first guess E (deg) |\n"
    << "|---:|---|---:|---:|---:|---:|---|---:|\n";
  for (const HoldoutCell& h : r.hidden)
    o << "| " << h.trial + 1 << " | " << h.label << " | " << fixedText(h.completed.meanDegrees, 2) << " | "
      << fixedText(h.completed.meanCm, 2) << " | " << fixedText(h.baseline.meanDegrees, 2) << " | "
      << fixedText(h.baseline.meanCm, 2) << " | " << h.baselineBasis << " (" << h.baselineClips << ") | "
      << fixedText(h.firstGuess.meanDegrees, 2) << " |\n";
  return o.str();
}

std::string holdoutCsv(const HoldoutReport& r) {
  std::ostringstream o;
  o << "data_set,trial,hidden_in_trial,cell,label,completion_degrees,completion_cm,completion_max_cm,baseline_degrees,"
       "baseline_cm,baseline_max_cm,baseline_basis,baseline_clips,first_guess_degrees,first_guess_cm,iterations,"
       "converged,residual,ranks\n";
  for (const HoldoutCell& h : r.hidden) {
    const HoldoutTrial& t = r.trials[static_cast<size_t>(h.trial)];
    o << r.dataSet << ',' << h.trial + 1 << ',' << t.hidden << ',' << h.cell << ',' << csvField(h.label) << ','
      << fixedText(h.completed.meanDegrees, 4) << ',' << fixedText(h.completed.meanCm, 4) << ','
      << fixedText(h.completed.maxCm, 4) << ',' << fixedText(h.baseline.meanDegrees, 4) << ','
      << fixedText(h.baseline.meanCm, 4) << ',' << fixedText(h.baseline.maxCm, 4) << ',' << csvField(h.baselineBasis)
      << ',' << h.baselineClips << ',' << fixedText(h.firstGuess.meanDegrees, 4) << ','
      << fixedText(h.firstGuess.meanCm, 4) << ',' << t.iterations << ',' << (t.converged ? 1 : 0) << ','
      << fixedText(t.residual, 6) << ',' << ranksText(r.ranks, "x") << '\n';
  }
  return o.str();
}

}  // namespace mm
