// Exact dynamic time warping, the reference the multi-scale search (imdtw.h) is measured against.
//
// Two sequences of window feature vectors (feature_distance.h: rows are unit vectors, one per frame) are
// compared with the local cost c(i, j) = 1 - <A(i), B(j)>, in [0, 2]. The accumulated cost is
//   D(0, 0) = c(0, 0),  D(i, j) = c(i, j) + min(D(i-1, j-1), D(i-1, j), D(i, j-1)),
// so a path takes steps (1,0), (0,1) and (1,1), each step adding the local cost of the cell it enters; the path
// cost is D(n-1, m-1). Every path starts at (0, 0) and ends at (n-1, m-1).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/base/error.h"
#include "core/motion/motion.h"

namespace mm {

// Frames x dims; one row per frame (row-major so a frame's vector is contiguous).
using FeatureMatrix = RowMatrix;

// One cell of a warping path: frame i of the first sequence matched with frame j of the second.
struct PathStep {
  int i = 0;
  int j = 0;
  bool operator==(const PathStep&) const = default;
};
using WarpPath = std::vector<PathStep>;

struct DtwResult {
  double cost = 0.0;                // accumulated local cost along the optimal path
  WarpPath path;                    // (0,0) .. (n-1,m-1); empty for the cost-only variants
  std::int64_t cellsEvaluated = 0;  // local costs computed
  std::size_t bytesAllocated = 0;   // peak bytes held by the DTW's own structures (not the inputs)
};

// The largest full matrix exactDtw accepts (cells); larger inputs get an Error pointing to the cost-only
// variant or to IMDTW. 2^28 doubles = 2 GiB.
inline constexpr std::int64_t kMaxFullMatrixCells = std::int64_t{1} << 28;

// Checks two feature sequences: at least 2 frames each, same non-zero dimension, and (if `checkFinite`) finite
// values. `what` names the caller in the message ("exact DTW", "IMDTW").
Status validateDtwInputs(const FeatureMatrix& a, const FeatureMatrix& b, const char* what, bool checkFinite = true);

// Exact DTW with the full n x m accumulated-cost matrix and the optimal path by backtracking.
Result<DtwResult> exactDtw(const FeatureMatrix& a, const FeatureMatrix& b);

// Exact DTW cost in linear memory (two rows of m + one row of local costs), no path.
Result<DtwResult> exactDtwCost(const FeatureMatrix& a, const FeatureMatrix& b);

// Cost-only exact DTW over any local cost functor `cost(i, j)`; `rows` is reused scratch (resized to 2 * m).
// n, m >= 1 (callers validate).
template <class LocalCost>
double dtwCostLinear(int n, int m, LocalCost&& cost, std::vector<double>& rows) {
  rows.assign(static_cast<std::size_t>(2 * m), 0.0);
  double* prev = rows.data();
  double* cur = rows.data() + m;
  cur[0] = cost(0, 0);
  for (int j = 1; j < m; ++j) cur[j] = cur[j - 1] + cost(0, j);
  for (int i = 1; i < n; ++i) {
    std::swap(prev, cur);
    cur[0] = prev[0] + cost(i, 0);
    for (int j = 1; j < m; ++j) {
      const double diag = prev[j - 1] < prev[j] ? prev[j - 1] : prev[j];
      const double best = diag < cur[j - 1] ? diag : cur[j - 1];
      cur[j] = best + cost(i, j);
    }
  }
  return cur[m - 1];
}

// Path checks used by tests and callers: starts at (0,0), ends at (n-1,m-1), every step in {(1,0),(0,1),(1,1)}.
bool isValidPath(const WarpPath& path, int n, int m);

// Sum of local costs 1 - <a(i), b(j)> along a path (the cost DTW reports for that path).
double pathCost(const FeatureMatrix& a, const FeatureMatrix& b, const WarpPath& path);

}  // namespace mm
