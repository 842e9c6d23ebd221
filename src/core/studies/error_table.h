// The paper's Tables 1-3 and Figures 3-6 for one data set: reconstruction errors when one mode of the core
// tensor is truncated, and the comparison with PCA (section 4.4).
//
// One lossless model per arrangement is computed once and truncated per row (hosvd.h: for lossless models this
// equals the truncated HOSVD at the smaller ranks). Errors: the paper's E (mean absolute rotation-DOF difference,
// degrees, each difference wrapped to +-180 degrees; the plain mean beside it) and joint positions (mean and max, cm)
// over every frame of every cell.
#pragma once

#include <string>
#include <vector>

#include "core/morph/morph_model.h"
#include "core/tensor/decomposition.h"

namespace mm {

struct ErrorRow {
  std::string mode;         // the truncated mode ("data", "frame", "dof", "actor", ...) or "pca"
  std::string arrangement;  // "data" or "frame-dof"
  std::vector<int> ranks;   // core dimensions
  ModelErrors errors;
  long long coreEntries = 0;
  long long storedNumbers = 0;  // core + all factor matrices (PCA: axes + scores + mean)
};

struct ErrorTable {
  std::string dataSet;
  std::string method = "hosvd";  // how each row's model was computed (ErrorTableOptions)
  int frames = 0, dofs = 0, cells = 0;
  std::vector<ErrorRow> rows;
  // Rows of one mode (in the order computed: falling rank).
  std::vector<const ErrorRow*> section(const std::string& mode, const std::string& arrangement = "") const;
};

// Ranks tried for a mode of full rank `full` (descending, distinct, ending at 1).
std::vector<int> rankSchedule(int full);

// Errors over every observed cell of a PCA reconstruction of the model's frames x DOFs matrix (pcaDataMatrix: the
// rows of cell c are c * frameCount() onwards), as MorphModel::errorsOf measures a decomposition.
ModelErrors pcaErrors(const MorphModel& model, const Eigen::MatrixXd& reconstruction);

// How each row's model is computed at its ranks (decomposition.h). The default, hosvd, truncates one lossless
// model per arrangement (the paper's procedure); st-hosvd and hooi decompose the tensor again for every row.
struct ErrorTableOptions {
  DecompositionOptions decomposition{DecompositionMethod::kHosvd, {}};
};

// Every section: the data mode (data arrangement), frame and DOF modes and each natural mode (frame-dof),
// and PCA with k components beside the DOF mode truncated to k. `progress` gets a fraction and a label.
Result<ErrorTable> computeErrorTable(const MorphModel& model, const ProgressFn& progress = {},
                                     const ErrorTableOptions& options = {});

// The frame x DOF truncation (section "frame+dof") with the smallest error that stores at most `storedNumbers`
// (core + all factors), or nullptr: the model at PCA's size.
const ErrorRow* bestAtSize(const ErrorTable& table, long long storedNumbers);

// Markdown (one table per section, like the paper's) and CSV (one line per row).
std::string errorTableMarkdown(const ErrorTable& table);
std::string errorTableCsv(const ErrorTable& table);

}  // namespace mm
