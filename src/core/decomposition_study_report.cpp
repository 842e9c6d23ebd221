// Markdown and CSV of decomposition_study.h.
#include <cstdio>
#include <sstream>

#include "core/decomposition_study.h"

namespace mm {

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string dimsText(const std::vector<int>& r, const char* sep = " x ") {
  std::string s;
  for (size_t k = 0; k < r.size(); ++k) {
    if (k) s += sep;
    s += std::to_string(r[k]);
  }
  return s;
}

std::string errorsText(const ModelErrors& e) {
  return fixed(e.meanDegrees, 2) + " / " + fixed(e.meanCm, 2) + " / " + fixed(e.maxCm, 1);
}

std::string percent(double f) {
  std::string s = fixed(100.0 * f, f < 0.1 ? 1 : 0);
  return s + " %";
}

const char* kMethodNames[3] = {"hosvd", "st-hosvd", "hooi"};

}  // namespace

std::string decompositionStudyMarkdown(const std::vector<DataSetStudy>& studies) {
  std::ostringstream o;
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
      if (r.pcaComponents > 0)
        o << r.pcaComponents << " (" << r.pcaStored << ") | " << errorsText(r.pca) << " |\n";
      else
        o << "- | - |\n";
    }
    o << "\n**Equal error**: stored numbers of the smallest model on the rank path, and of the smallest PCA, "
         "reaching E <= target\n\n"
      << "| target E | truncated HOSVD | ST-HOSVD | HOOI | HOOI core | PCA k | PCA stored | PCA / HOOI |\n"
      << "|---:|---:|---:|---:|---|---:|---:|---:|\n";
    for (const TargetRow& r : s.targets) {
      o << "| " << fixed(r.targetDegrees, 1) << " | " << r.stored[0] << " | " << r.stored[1] << " | " << r.stored[2]
        << " | " << dimsText(r.ranks[2]) << " | ";
      if (r.pcaComponents > 0)
        o << r.pcaComponents << " | " << r.pcaStored << " | "
          << fixed(static_cast<double>(r.pcaStored) / static_cast<double>(std::max<long long>(r.stored[2], 1)), 1)
          << " |\n";
      else
        o << "- | - | - |\n";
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
      o << "\n`" << e.name << "` against `" << q.name << "`, HOOI at equal stored size (E degrees / mean cm / max cm)\n\n"
        << "| budget | Euler core | Euler | quaternion core | quaternion |\n|---:|---|---:|---|---:|\n";
      for (size_t i = 0; i < e.sizes.size(); ++i)
        o << "| " << e.sizes[i].budget << " | " << dimsText(e.sizes[i].ranks) << " | "
          << errorsText(e.sizes[i].method[2].errors) << " | " << dimsText(q.sizes[i].ranks) << " | "
          << errorsText(q.sizes[i].method[2].errors) << " |\n";
      if (e.targets.size() == q.targets.size()) {
        o << "\n| target E | Euler stored (HOOI) | quaternion stored (HOOI) |\n|---:|---:|---:|\n";
        for (size_t i = 0; i < e.targets.size(); ++i)
          o << "| " << fixed(e.targets[i].targetDegrees, 1) << " | " << e.targets[i].stored[2] << " | "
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
        o << head << "equal_size," << fixed(r.fraction, 4) << ',' << r.budget << ',' << kMethodNames[m] << ','
          << dimsText(r.ranks, "x") << ',' << r.stored << ',' << fixed(e.errors.meanDegrees, 4) << ','
          << fixed(e.errors.meanCm, 4) << ',' << fixed(e.errors.maxCm, 4) << ',' << fixed(e.relativeError, 6) << ','
          << e.hooiSweeps << '\n';
      }
      if (r.pcaComponents > 0)
        o << head << "equal_size," << fixed(r.fraction, 4) << ',' << r.budget << ",pca," << r.pcaComponents << ','
          << r.pcaStored << ',' << fixed(r.pca.meanDegrees, 4) << ',' << fixed(r.pca.meanCm, 4) << ','
          << fixed(r.pca.maxCm, 4) << ",,\n";
    }
    for (const TargetRow& r : s.targets) {
      for (int m = 0; m < 3; ++m)
        o << head << "equal_error," << fixed(r.targetDegrees, 2) << ",," << kMethodNames[m] << ','
          << dimsText(r.ranks[m], "x") << ',' << r.stored[m] << ',' << fixed(r.reached[m], 4) << ",,,,\n";
      if (r.pcaComponents > 0)
        o << head << "equal_error," << fixed(r.targetDegrees, 2) << ",,pca," << r.pcaComponents << ',' << r.pcaStored
          << ',' << fixed(r.pcaReached, 4) << ",,,,\n";
    }
  }
  return o.str();
}

}  // namespace mm
