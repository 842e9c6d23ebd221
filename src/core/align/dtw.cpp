#include "core/align/dtw.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace mm {

Status validateDtwInputs(const FeatureMatrix& a, const FeatureMatrix& b, const char* what, bool checkFinite) {
  const std::string name(what);
  if (a.rows() < 2 || b.rows() < 2)
    return makeError(name + ": each sequence needs at least 2 frames, got " + std::to_string(a.rows()) + " and " +
                     std::to_string(b.rows()));
  if (a.cols() == 0 || a.cols() != b.cols())
    return makeError(name + ": feature dimensions must match and be non-zero, got " + std::to_string(a.cols()) +
                     " and " + std::to_string(b.cols()));
  if (checkFinite && (!a.allFinite() || !b.allFinite()))
    return makeError(name + ": feature values must be finite (NaN or inf found)");
  return okStatus();
}

namespace {

// Local costs of row i against every frame of b: out[j] = 1 - <a(i), b(j)>.
void rowCosts(const FeatureMatrix& a, const FeatureMatrix& b, int i, double* out) {
  Eigen::Map<Eigen::VectorXd> c(out, b.rows());
  c.noalias() = b * a.row(i).transpose();
  c = (1.0 - c.array()).matrix();
}

// Accumulates one row in place: on entry `cur` holds local costs, on exit accumulated costs.
inline void accumulateRow(const double* prev, double* cur, int m) {
  cur[0] += prev[0];
  double left = cur[0];
  for (int j = 1; j < m; ++j) {
    const double diag = prev[j - 1] < prev[j] ? prev[j - 1] : prev[j];
    left = cur[j] + (diag < left ? diag : left);
    cur[j] = left;
  }
}

inline void accumulateFirstRow(double* cur, int m) {
  for (int j = 1; j < m; ++j) cur[j] += cur[j - 1];
}

}  // namespace

Result<DtwResult> exactDtw(const FeatureMatrix& a, const FeatureMatrix& b) {
  if (Status s = validateDtwInputs(a, b, "exact DTW"); !s) return s.error();
  const int n = static_cast<int>(a.rows()), m = static_cast<int>(b.rows());
  const std::int64_t cells = std::int64_t{n} * m;
  if (cells > kMaxFullMatrixCells)
    return makeError("exact DTW: " + std::to_string(n) + " x " + std::to_string(m) +
                     " cells is too large for a full matrix; use the cost-only variant or IMDTW");
  std::vector<double> acc(static_cast<std::size_t>(cells));
  const auto row = [&](int i) { return acc.data() + static_cast<std::ptrdiff_t>(i) * m; };
  rowCosts(a, b, 0, row(0));
  accumulateFirstRow(row(0), m);
  for (int i = 1; i < n; ++i) {
    rowCosts(a, b, i, row(i));
    accumulateRow(row(i - 1), row(i), m);
  }
  DtwResult r;
  r.cost = row(n - 1)[m - 1];
  r.cellsEvaluated = cells;
  r.bytesAllocated = acc.size() * sizeof(double);
  // Backtrack: from (n-1, m-1) step to the cheapest predecessor, preferring the diagonal on ties.
  int i = n - 1, j = m - 1;
  r.path.reserve(static_cast<std::size_t>(n + m));
  r.path.push_back({i, j});
  while (i > 0 || j > 0) {
    if (i == 0) {
      --j;
    } else if (j == 0) {
      --i;
    } else {
      const double d = row(i - 1)[j - 1], up = row(i - 1)[j], left = row(i)[j - 1];
      if (d <= up && d <= left) {
        --i;
        --j;
      } else if (up <= left) {
        --i;
      } else {
        --j;
      }
    }
    r.path.push_back({i, j});
  }
  std::reverse(r.path.begin(), r.path.end());
  r.bytesAllocated += r.path.capacity() * sizeof(PathStep);
  return r;
}

Result<DtwResult> exactDtwCost(const FeatureMatrix& a, const FeatureMatrix& b) {
  if (Status s = validateDtwInputs(a, b, "exact DTW (cost only)"); !s) return s.error();
  const int n = static_cast<int>(a.rows()), m = static_cast<int>(b.rows());
  std::vector<double> rows(static_cast<std::size_t>(2 * m));
  double* prev = rows.data();
  double* cur = rows.data() + m;
  rowCosts(a, b, 0, cur);
  accumulateFirstRow(cur, m);
  for (int i = 1; i < n; ++i) {
    std::swap(prev, cur);
    rowCosts(a, b, i, cur);
    accumulateRow(prev, cur, m);
  }
  DtwResult r;
  r.cost = cur[m - 1];
  r.cellsEvaluated = std::int64_t{n} * m;
  r.bytesAllocated = rows.size() * sizeof(double);
  return r;
}

bool isValidPath(const WarpPath& path, int n, int m) {
  if (path.empty() || path.front() != PathStep{0, 0} || path.back() != PathStep{n - 1, m - 1}) return false;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const int di = path[k].i - path[k - 1].i, dj = path[k].j - path[k - 1].j;
    if (di < 0 || dj < 0 || di > 1 || dj > 1 || (di == 0 && dj == 0)) return false;
  }
  return true;
}

double pathCost(const FeatureMatrix& a, const FeatureMatrix& b, const WarpPath& path) {
  double sum = 0.0;
  for (const PathStep& s : path) sum += 1.0 - a.row(s.i).dot(b.row(s.j));
  return sum;
}

}  // namespace mm
