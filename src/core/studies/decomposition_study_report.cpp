// Markdown and CSV of decomposition_study.h.
#include <cstdio>
#include <sstream>

#include "core/studies/decomposition_study.h"
#include "core/studies/detail/table_text.h"

namespace mm {

using detail::dimsText;
using detail::fixedText;

namespace {

std::string errorsText(const ModelErrors& e) {
  return fixedText(e.meanDegrees, 2) + " / " + fixedText(e.meanCm, 2) + " / " + fixedText(e.maxCm, 1);
}

std::string percent(double f) {
  std::string s = fixedText(100.0 * f, f < 0.1 ? 1 : 0);
  return s + " %";
}

const char* kMethodNames[3] = {"hosvd", "st-hosvd", "hooi"};

}  // namespace

std::string decompositionStudyMarkdown(const std::vector<DataSetStudy>& studies) {
  std::ostringstream o;
  o << "How to read: a budget is a share of the raw clip numbers (frames x skeleton channels x clips, the same for "
       "the Euler and the quaternion version of a set). The core dimensions for a budget are the largest on the rank "
       "path (from the lossless ranks, drop the component with the least squared singular value per stored number "
       "saved) that fit it, and all three methods (truncated plain HOSVD, ST-HOSVD at those ranks, HOOI refining the "
       "ST-HOSVD) use them, so they store exactly the same numbers (core + factors). PCA stores axes + scores + mean. "
       "E is the paper's error (mean absolute rotation-DOF difference, degrees, each difference wrapped to +-180); cm "
       "are joint-position errors (mean / "
       "max) over every frame of every clip. Equal error: the smallest model on the rank path (bisection) and the "
       "fewest principal components reaching E <= target.\n";
  for (const DataSetStudy& s : studies) {
    o << "\n### `" << s.name << "` (" << s.representation << ")\n\n"
      << s.cells << " clips x " << s.frames << " frames x " << s.channels << " channels = " << s.rawNumbers
      << " raw numbers; tensor DOFs " << s.tensorDofs << ", lossless core " << dimsText(s.losslessRanks) << " ("
      << s.losslessStored << " stored numbers).\n\n"
      << "**Equal stored size** (E degrees / mean cm / max cm; the three methods at the same ranks)\n\n"
      << "| budget | core | stored | truncated HOSVD | ST-HOSVD | HOOI (sweeps) | PCA k (stored) | PCA |\n"
      << "|---:|---|---:|---:|---:|---:|---:|---:|\n";
    for (const SizeRow& r : s.sizes) {
      o << "| " << percent(r.fraction) << " = " << r.budget << " | " << dimsText(r.ranks) << " | " << r.stored << " | "
        << errorsText(r.method[0].errors) << " | " << errorsText(r.method[1].errors) << " | "
        << errorsText(r.method[2].errors) << " (" << r.method[2].hooiSweeps << ") | ";
      if (r.pcaComponents > 0) o << r.pcaComponents << " (" << r.pcaStored << ") | " << errorsText(r.pca) << " |\n";
      else o << "- | - |\n";
    }
    o << "\n**Equal error**: stored numbers of the smallest model on the rank path, and of the smallest PCA, "
         "reaching E <= target\n\n"
      << "| target E | truncated HOSVD | ST-HOSVD | HOOI | HOOI core | PCA k | PCA stored | PCA / HOOI |\n"
      << "|---:|---:|---:|---:|---|---:|---:|---:|\n";
    for (const TargetRow& r : s.targets) {
      o << "| " << fixedText(r.targetDegrees, 1) << " | " << r.stored[0] << " | " << r.stored[1] << " | " << r.stored[2]
        << " | " << dimsText(r.ranks[2]) << " | ";
      if (r.pcaComponents > 0)
        o << r.pcaComponents << " | " << r.pcaStored << " | "
          << fixedText(static_cast<double>(r.pcaStored) / static_cast<double>(std::max<long long>(r.stored[2], 1)), 1)
          << " |\n";
      else o << "- | - | - |\n";
    }
  }
  // Euler against quaternion: every pair of studies of the same cells.
  bool header = false;
  for (const DataSetStudy& e : studies) {
    if (e.representation != "euler") continue;
    for (const DataSetStudy& q : studies) {
      if (q.representation != "quaternion" || q.cellsKey != e.cellsKey || q.sizes.size() != e.sizes.size()) continue;
      if (!header) {
        o << "\n### Euler against quaternion\n";
        header = true;
      }
      o << "\n`" << e.name << "` against `" << q.name
        << "`, HOOI at equal stored size (E degrees / mean cm / max cm)\n\n"
        << "| budget | Euler core | Euler | quaternion core | quaternion |\n|---:|---|---:|---|---:|\n";
      for (size_t i = 0; i < e.sizes.size(); ++i)
        o << "| " << e.sizes[i].budget << " | " << dimsText(e.sizes[i].ranks) << " | "
          << errorsText(e.sizes[i].method[2].errors) << " | " << dimsText(q.sizes[i].ranks) << " | "
          << errorsText(q.sizes[i].method[2].errors) << " |\n";
      if (e.targets.size() == q.targets.size()) {
        o << "\n| target E | Euler stored (HOOI) | quaternion stored (HOOI) |\n|---:|---:|---:|\n";
        for (size_t i = 0; i < e.targets.size(); ++i)
          o << "| " << fixedText(e.targets[i].targetDegrees, 1) << " | " << e.targets[i].stored[2] << " | "
            << q.targets[i].stored[2] << " |\n";
      }
    }
  }
  return o.str();
}

std::string decompositionStudyCsv(const std::vector<DataSetStudy>& studies) {
  std::ostringstream o;
  o << "data_set,representation,table,level,budget,method,core_dimensions,stored_numbers,mean_degrees,mean_cm,max_cm,"
       "relative_error,hooi_sweeps\n";
  for (const DataSetStudy& s : studies) {
    const std::string head = s.name + "," + s.representation + ",";
    for (const SizeRow& r : s.sizes) {
      for (int m = 0; m < 3; ++m) {
        const MethodErrors& e = r.method[m];
        o << head << "equal_size," << fixedText(r.fraction, 4) << ',' << r.budget << ',' << kMethodNames[m] << ','
          << dimsText(r.ranks, "x") << ',' << r.stored << ',' << fixedText(e.errors.meanDegrees, 4) << ','
          << fixedText(e.errors.meanCm, 4) << ',' << fixedText(e.errors.maxCm, 4) << ','
          << fixedText(e.relativeError, 6) << ',' << e.hooiSweeps << '\n';
      }
      if (r.pcaComponents > 0)
        o << head << "equal_size," << fixedText(r.fraction, 4) << ',' << r.budget << ",pca," << r.pcaComponents << ','
          << r.pcaStored << ',' << fixedText(r.pca.meanDegrees, 4) << ',' << fixedText(r.pca.meanCm, 4) << ','
          << fixedText(r.pca.maxCm, 4) << ",,\n";
    }
    for (const TargetRow& r : s.targets) {
      for (int m = 0; m < 3; ++m)
        o << head << "equal_error," << fixedText(r.targetDegrees, 2) << ",," << kMethodNames[m] << ','
          << dimsText(r.ranks[m], "x") << ',' << r.stored[m] << ',' << fixedText(r.reached[m], 4) << ",,,,\n";
      if (r.pcaComponents > 0)
        o << head << "equal_error," << fixedText(r.targetDegrees, 2) << ",,pca," << r.pcaComponents << ','
          << r.pcaStored << ',' << fixedText(r.pcaReached, 4) << ",,,,\n";
    }
  }
  return o.str();
}

}  // namespace mm
