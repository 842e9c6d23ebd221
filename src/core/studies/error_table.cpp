#include "core/studies/error_table.h"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

#include "core/studies/detail/table_text.h"
#include "core/tensor/pca.h"

namespace mm {

using detail::dimsText;
using detail::fixedText;
using detail::toInts;

std::vector<const ErrorRow*> ErrorTable::section(const std::string& mode, const std::string& arrangement) const {
  std::vector<const ErrorRow*> out;
  for (const ErrorRow& r : rows)
    if (r.mode == mode && (arrangement.empty() || r.arrangement == arrangement)) out.push_back(&r);
  return out;
}

std::vector<int> rankSchedule(int full) {
  std::set<int, std::greater<int>> s;
  for (int r : {full, full - 3, full - 6, full - 9, (2 * full) / 3, full / 2, full / 3, full / 4, full / 6, full / 10,
                40, 25, 20, 10, 5, 3, 2, 1})
    if (r >= 1 && r <= full) s.insert(r);
  if (full <= 12)
    for (int r = 1; r <= full; ++r) s.insert(r);
  return {s.begin(), s.end()};
}

namespace {

// The lossless decomposition of a tensor.
Result<TuckerModel> losslessModel(const Tensor& x) {
  HosvdOptions h;
  h.ranks = losslessRanks(x.dims());
  return computeHosvd(x, h);
}

}  // namespace

ModelErrors pcaErrors(const MorphModel& model, const Eigen::MatrixXd& reconstruction) {
  const int frames = model.frameCount();
  const int observed = model.cellCount() - model.estimatedCellCount();
  ModelErrors total;
  for (int c = 0; c < model.cellCount(); ++c) {
    if (model.cellEstimated(c)) continue;
    total.addMeanOf(model.cellErrors(c, reconstruction.middleRows(static_cast<Eigen::Index>(c) * frames, frames)),
                    observed);
  }
  return total;
}

namespace {

// The state the steps of one error table share: the model, the options and the rows so far.
struct ErrorTableRun {
  ErrorTableRun(const MorphModel& m, const ErrorTableOptions& o, const ProgressFn& p)
      : model(m), options(o), progress(p) {}

  const MorphModel& model;
  const ErrorTableOptions& options;
  const ProgressFn& progress;
  ErrorTable t;

  void report(double f, const std::string& s) const {
    if (progress) progress(f, s);
  }

  void describeTable() {
    t.dataSet = model.manifest().name;
    t.method = toString(options.decomposition.method);
    t.frames = model.frameCount();
    t.dofs = model.dofCount();
    t.cells = model.cellCount() - model.estimatedCellCount();  // observed: estimated ones have no original
  }

  // The row of the model of `tensor` at `ranks`.
  Status addTruncationRow(const Tensor& tensor, const TuckerModel& full, const TensorDims& ranks,
                          const std::string& mode, const std::string& arrangement) {
    auto tr = decomposeAt(tensor, full, ranks, options.decomposition);
    if (!tr) return tr.error();
    ErrorRow row;
    row.mode = mode;
    row.arrangement = arrangement;
    row.ranks = toInts(ranks);
    row.errors = model.errorsOf(*tr);
    row.coreEntries = tr->coreEntries();
    row.storedNumbers = tr->storedNumbers();
    t.rows.push_back(std::move(row));
    return okStatus();
  }

  // Each mode of the arrangement truncated alone, along its rank schedule.
  Status addModeRows(Arrangement arr) {
    const Tensor tensor = model.arrangedTensor(arr);  // same clips; the arrangement decides the technical modes
    auto full = losslessModel(tensor);
    if (!full) return full.error();
    const std::vector<int> fullRanks = toInts(full->ranks());
    const int technical = arr == Arrangement::kData ? 1 : 2;
    std::vector<std::string> names =
        arr == Arrangement::kData ? std::vector<std::string>{"data"} : std::vector<std::string>{"frame", "dof"};
    for (const NaturalMode& nm : model.manifest().modes) names.push_back(nm.name);
    for (size_t mode = 0; mode < fullRanks.size(); ++mode) {
      // The data arrangement only adds its own technical mode; natural modes are tabulated once (frame-dof).
      if (arr == Arrangement::kData && static_cast<int>(mode) >= technical) continue;
      report(arr == Arrangement::kData ? 0.1 : 0.2 + 0.6 * double(mode) / double(fullRanks.size()),
             "truncating the " + names[mode] + " mode");
      for (int r : rankSchedule(fullRanks[mode])) {
        TensorDims ranks(full->ranks());
        ranks[mode] = r;
        if (Status s = addTruncationRow(tensor, *full, ranks, names[mode], toString(arr)); !s) return s;
      }
    }
    return okStatus();
  }

  // PCA of the frames x DOFs matrix, k components (section 4.4, Figure 6).
  Status addPcaRows() {
    report(0.85, "PCA");
    const Eigen::MatrixXd x = pcaDataMatrix(model.dataTensor());
    auto pca = computePca(x, t.dofs);
    if (!pca) return pca.error();
    for (int k : rankSchedule(t.dofs)) {
      auto p = truncatePca(*pca, k);
      if (!p) return p.error();
      const ModelErrors total = pcaErrors(model, reconstructPca(*p));
      ErrorRow row;
      row.mode = "pca";
      row.arrangement = "frames x dofs";
      row.ranks = {k};
      row.errors = total;
      row.coreEntries = 0;
      row.storedNumbers = p->storedNumbers();
      t.rows.push_back(std::move(row));
    }
    return okStatus();
  }

  // Frame and DOF modes truncated together: the multi-mode model at the stored size of each PCA row.
  Status addFrameDofGridRows() {
    report(0.9, "frame x DOF grid");
    const Tensor tensor = model.arrangedTensor(Arrangement::kFrameDof);
    auto full = losslessModel(tensor);
    if (!full) return full.error();
    for (int fr : rankSchedule(static_cast<int>(full->ranks()[0])))
      for (int dr : rankSchedule(static_cast<int>(full->ranks()[1]))) {
        TensorDims ranks(full->ranks());
        ranks[0] = fr;
        ranks[1] = dr;
        if (Status s = addTruncationRow(tensor, *full, ranks, "frame+dof", "frame-dof"); !s) return s;
      }
    return okStatus();
  }
};

}  // namespace

Result<ErrorTable> computeErrorTable(const MorphModel& model, const ProgressFn& progress,
                                     const ErrorTableOptions& options) {
  if (!model.hasClips()) return makeError("error tables need the aligned clips: build the model from its manifest");
  ErrorTableRun run(model, options, progress);
  run.describeTable();
  for (Arrangement arr : {Arrangement::kData, Arrangement::kFrameDof})
    if (Status s = run.addModeRows(arr); !s) return s.error();
  if (Status s = run.addPcaRows(); !s) return s.error();
  if (Status s = run.addFrameDofGridRows(); !s) return s.error();
  run.report(1.0, "done");
  return std::move(run.t);
}

namespace {}  // namespace

const ErrorRow* bestAtSize(const ErrorTable& table, long long storedNumbers) {
  const ErrorRow* best = nullptr;
  for (const ErrorRow* g : table.section("frame+dof"))
    if (g->storedNumbers <= storedNumbers && (!best || g->errors.meanDegrees < best->errors.meanDegrees)) best = g;
  return best;
}

std::string errorTableMarkdown(const ErrorTable& t) {
  std::ostringstream o;
  o << "Data set `" << t.dataSet << "`: " << t.cells << " clips, " << t.frames << " frames, " << t.dofs
    << " DOFs per frame.\n";
  if (t.method != "hosvd") o << "Every row's model computed by " << t.method << " at its ranks.\n";
  const std::vector<std::pair<std::string, std::string>> sections = {
      {"data", "data"}, {"dof", "frame-dof"}, {"frame", "frame-dof"}};
  std::vector<std::pair<std::string, std::string>> all = sections;
  std::set<std::string> seen = {"data", "dof", "frame", "pca", "frame+dof"};
  for (const ErrorRow& r : t.rows)
    if (!seen.count(r.mode)) {
      seen.insert(r.mode);
      all.push_back({r.mode, r.arrangement});
    }
  for (const auto& [mode, arr] : all) {
    const auto rows = t.section(mode, arr);
    if (rows.empty()) continue;
    o << "\n**Truncated " << mode << " mode** (" << arr << ")\n\n"
      << "| core dimensions | mean error (degrees) | unwrapped (degrees) | mean error (cm) | max error (cm) | core "
         "entries | stored numbers |\n"
      << "|---|---:|---:|---:|---:|---:|---:|\n";
    for (const ErrorRow* r : rows) {
      // "=" where the plain mean of the differences (no wrap to +-180 degrees) gives the same two decimals.
      const std::string wrapped = fixedText(r->errors.meanDegrees, 2);
      const std::string plain = fixedText(r->errors.meanDegreesUnwrapped, 2);
      o << "| " << dimsText(r->ranks) << " | " << wrapped << " | " << (plain == wrapped ? "=" : plain) << " | "
        << fixedText(r->errors.meanCm, 2) << " | " << fixedText(r->errors.maxCm, 1) << " | " << r->coreEntries << " | "
        << r->storedNumbers << " |\n";
    }
  }
  const auto pca = t.section("pca");
  const auto dof = t.section("dof", "frame-dof");
  if (!pca.empty()) {
    o << "\n**Multi-linear model against PCA** (DOF mode truncated to k against k principal components)\n\n"
      << "| k | model E (degrees) | model stored | PCA E (degrees) | PCA stored |\n|---:|---:|---:|---:|---:|\n";
    for (const ErrorRow* p : pca) {
      const int k = p->ranks[0];
      const ErrorRow* m = nullptr;
      for (const ErrorRow* r : dof)
        if (r->ranks[1] == k) m = r;
      o << "| " << k << " | " << (m ? fixedText(m->errors.meanDegrees, 2) : "-") << " | "
        << (m ? std::to_string(m->storedNumbers) : "-") << " | " << fixedText(p->errors.meanDegrees, 2) << " | "
        << p->storedNumbers << " |\n";
    }
  }
  const auto grid = t.section("frame+dof");
  if (!pca.empty() && !grid.empty()) {
    o << "\n**At equal stored size**: for each PCA row, the frame- and DOF-mode truncation with the smallest error "
         "that stores no more numbers (core + all factors)\n\n"
      << "| PCA k | PCA stored | PCA E (degrees) | model core | model stored | model E (degrees) |\n"
      << "|---:|---:|---:|---|---:|---:|\n";
    for (const ErrorRow* p : pca) {
      const ErrorRow* best = bestAtSize(t, p->storedNumbers);
      o << "| " << p->ranks[0] << " | " << p->storedNumbers << " | " << fixedText(p->errors.meanDegrees, 2) << " | "
        << (best ? dimsText(best->ranks) : "-") << " | " << (best ? std::to_string(best->storedNumbers) : "-") << " | "
        << (best ? fixedText(best->errors.meanDegrees, 2) : "-") << " |\n";
    }
  }
  return o.str();
}

std::string errorTableCsv(const ErrorTable& t) {
  std::ostringstream o;
  o << "data_set,mode,arrangement,core_dimensions,mean_degrees,mean_cm,max_cm,core_entries,stored_numbers,"
       "mean_degrees_unwrapped\n";
  for (const ErrorRow& r : t.rows) {
    std::string dims;
    for (size_t k = 0; k < r.ranks.size(); ++k) {
      if (k) dims += 'x';
      dims += std::to_string(r.ranks[k]);
    }
    o << t.dataSet << ',' << r.mode << ',' << r.arrangement << ',' << dims << ',' << fixedText(r.errors.meanDegrees, 4)
      << ',' << fixedText(r.errors.meanCm, 4) << ',' << fixedText(r.errors.maxCm, 4) << ',' << r.coreEntries << ','
      << r.storedNumbers << ',' << fixedText(r.errors.meanDegreesUnwrapped, 4) << '\n';
  }
  return o.str();
}

}  // namespace mm
