#include "core/align/imdtw.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "core/align/feature_distance.h"
#include "core/align/slope_dtw.h"

namespace mm {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

void finishOffsets(Tube& t) {
  t.offset.assign(static_cast<std::size_t>(t.rows) + 1, 0);
  for (int i = 0; i < t.rows; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    t.offset[k + 1] = t.offset[k] + (t.hi[k] - t.lo[k] + 1);
  }
}
}  // namespace

std::size_t Tube::bytes() const {
  return lo.capacity() * sizeof(int) + hi.capacity() * sizeof(int) + offset.capacity() * sizeof(std::int64_t);
}

Tube fullTube(int rows, int cols) {
  Tube t;
  t.rows = rows;
  t.cols = cols;
  t.lo.assign(static_cast<std::size_t>(rows), 0);
  t.hi.assign(static_cast<std::size_t>(rows), cols - 1);
  finishOffsets(t);
  return t;
}

Tube projectPath(const WarpPath& coarsePath, int rows, int cols, int radius) {
  Tube t;
  t.rows = rows;
  t.cols = cols;
  const std::size_t n = static_cast<std::size_t>(rows);
  std::vector<int> lo0(n, cols), hi0(n, -1);
  for (const PathStep& s : coarsePath)
    for (int di = 0; di < 2; ++di) {
      const int i = 2 * s.i + di;
      if (i >= rows) continue;
      const std::size_t k = static_cast<std::size_t>(i);
      lo0[k] = std::min(lo0[k], std::min(2 * s.j, cols - 1));
      hi0[k] = std::max(hi0[k], std::min(2 * s.j + 1, cols - 1));
    }
  // Both bounds are non-decreasing along a monotone path, so the window min/max sit at the window's ends.
  t.lo.resize(n);
  t.hi.resize(n);
  for (int i = 0; i < rows; ++i) {
    const std::size_t first = static_cast<std::size_t>(std::max(0, i - radius));
    const std::size_t last = static_cast<std::size_t>(std::min(rows - 1, i + radius));
    t.lo[static_cast<std::size_t>(i)] = std::max(0, lo0[first] - radius);
    t.hi[static_cast<std::size_t>(i)] = std::min(cols - 1, hi0[last] + radius);
  }
  finishOffsets(t);
  return t;
}

FeatureMatrix sumPairs(const FeatureMatrix& f) {
  const Eigen::Index n = (f.rows() + 1) / 2;
  FeatureMatrix out(n, f.cols());
  for (Eigen::Index k = 0; k < n; ++k) {
    if (2 * k + 1 < f.rows()) out.row(k) = f.row(2 * k) + f.row(2 * k + 1);
    else out.row(k) = f.row(2 * k);
  }
  return out;
}

Result<DtwResult> tubeDtw(const FeatureMatrix& a, const FeatureMatrix& b, const Tube& tube) {
  const int n = tube.rows, m = tube.cols;
  if (n < 1 || m < 1 || a.rows() != n || b.rows() != m || a.cols() != b.cols() ||
      tube.lo.size() != static_cast<std::size_t>(n) || tube.offset.size() != static_cast<std::size_t>(n) + 1)
    return makeError("tube DTW: the tube does not match the sequences");
  if (tube.lo[0] != 0 || tube.hi[static_cast<std::size_t>(n - 1)] != m - 1)
    return makeError("tube DTW: the tube must contain (0,0) and (n-1,m-1)");
  int maxWidth = 0;
  for (int i = 0; i < n; ++i)
    maxWidth = std::max(maxWidth, tube.hi[static_cast<std::size_t>(i)] - tube.lo[static_cast<std::size_t>(i)] + 1);
  // Accumulated costs of two rows only; per cell one byte saying which predecessor was taken
  // (0 diagonal, 1 up, 2 left; ties prefer diagonal, then up), enough to backtrack.
  // Not value-initialised: every cell is written in the forward pass before backtracking reads it.
  const std::size_t cellCount = static_cast<std::size_t>(tube.cellCount());
  std::unique_ptr<std::uint8_t[]> step(new std::uint8_t[cellCount]);
  std::vector<double> rows(2 * static_cast<std::size_t>(maxWidth));
  std::vector<double> padded(static_cast<std::size_t>(maxWidth) + 1);  // pad[k] = D(i-1, lo-1+k), k = 0..w
  double* prevRow = rows.data();
  double* cur = rows.data() + maxWidth;
  double* pad = padded.data();
  for (int i = 0; i < n; ++i) {
    const std::size_t ui = static_cast<std::size_t>(i);
    const int lo = tube.lo[ui], w = tube.hi[ui] - lo + 1;
    std::uint8_t* dir = step.get() + tube.offset[ui];
    Eigen::Map<Eigen::VectorXd> c(cur, w);
    c.noalias() = b.middleRows(lo, w) * a.row(i).transpose();
    c = (1.0 - c.array()).matrix();
    if (i == 0) {
      dir[0] = 0;
      for (int k = 1; k < w; ++k) {
        cur[k] += cur[k - 1];
        dir[k] = 2;
      }
    } else {
      const int plo = tube.lo[ui - 1], phi = tube.hi[ui - 1];
      const int from = std::max(lo - 1, plo), to = std::min(lo - 1 + w, phi);
      std::fill(pad, pad + w + 1, kInf);
      for (int j = from; j <= to; ++j) pad[j - lo + 1] = prevRow[j - plo];
      double left = kInf;
      for (int k = 0; k < w; ++k) {
        double best = pad[k];
        std::uint8_t d = 0;
        if (pad[k + 1] < best) {
          best = pad[k + 1];
          d = 1;
        }
        if (left < best) {
          best = left;
          d = 2;
        }
        left = cur[k] + best;
        cur[k] = left;
        dir[k] = d;
      }
    }
    std::swap(prevRow, cur);
  }
  DtwResult r;
  r.cost = prevRow[m - 1 - tube.lo[static_cast<std::size_t>(n - 1)]];
  r.cellsEvaluated = tube.cellCount();
  if (!std::isfinite(r.cost)) return makeError("tube DTW: the tube does not connect (0,0) to (n-1,m-1)");
  int i = n - 1, j = m - 1;
  r.path.reserve(static_cast<std::size_t>(n + m));
  r.path.push_back({i, j});
  while (i > 0 || j > 0) {
    const std::size_t ui = static_cast<std::size_t>(i);
    const std::uint8_t d = step[static_cast<std::size_t>(tube.offset[ui] + j - tube.lo[ui])];
    if (d != 2) --i;
    if (d != 1) --j;
    if (!tube.contains(i, j))  // cannot happen for a finite cost; guards against a malformed tube
      return makeError("tube DTW: backtracking left the tube at (" + std::to_string(i) + ", " + std::to_string(j) +
                       ")");
    r.path.push_back({i, j});
  }
  std::reverse(r.path.begin(), r.path.end());
  r.bytesAllocated = cellCount + (rows.capacity() + padded.capacity()) * sizeof(double) +
                     r.path.capacity() * sizeof(PathStep) + tube.bytes();
  return r;
}

Result<ImdtwResult> imdtw(const FeatureMatrix& a, const FeatureMatrix& b, const ImdtwOptions& options) {
  if (Status s = validateDtwInputs(a, b, "IMDTW", false); !s) return s.error();
  if (options.radius < 0 || options.coarsestFrames < 1 || options.maxLevels < 0 || options.maxRun < 0)
    return makeError("IMDTW: radius, maxLevels and maxRun must be >= 0 and coarsestFrames >= 1");
  const Eigen::Index shorter = std::min(a.rows(), b.rows());
  int levels = 0;
  while (levels < options.maxLevels &&
         (shorter + (Eigen::Index{1} << (levels + 1)) - 1) >> (levels + 1) >= options.coarsestFrames)
    ++levels;
  // Pyramid of levels 1..L: window sums of 2^k frames of the inputs, renormalised. Each level's sums are
  // formed from the previous level's sums before those are normalised and moved into place (no copies).
  std::vector<FeatureMatrix> pa, pb;
  std::size_t pyramidBytes = 0;
  if (levels > 0) {
    FeatureMatrix sa = sumPairs(a), sb = sumPairs(b);
    // Sums of two finite unit-scale rows are finite, so this checks the inputs at half the cost.
    if (!sa.allFinite() || !sb.allFinite()) return makeError("IMDTW: feature values must be finite (NaN or inf found)");
    for (int k = 1; k <= levels; ++k) {
      FeatureMatrix nextA, nextB;
      if (k < levels) {
        nextA = sumPairs(sa);
        nextB = sumPairs(sb);
      }
      normaliseRows(sa);
      normaliseRows(sb);
      pyramidBytes += static_cast<std::size_t>(sa.size() + sb.size()) * sizeof(double);
      pa.push_back(std::move(sa));
      pb.push_back(std::move(sb));
      sa = std::move(nextA);
      sb = std::move(nextB);
    }
  } else if (!a.allFinite() || !b.allFinite()) {
    return makeError("IMDTW: feature values must be finite (NaN or inf found)");
  }
  const auto levelA = [&](int k) -> const FeatureMatrix& { return k == 0 ? a : pa[static_cast<std::size_t>(k - 1)]; };
  const auto levelB = [&](int k) -> const FeatureMatrix& { return k == 0 ? b : pb[static_cast<std::size_t>(k - 1)]; };

  ImdtwResult out;
  out.levels = levels;
  std::size_t peak = 0;
  WarpPath path;
  for (int k = levels; k >= 0; --k) {
    const FeatureMatrix& fa = levelA(k);
    const FeatureMatrix& fb = levelB(k);
    const int rows = static_cast<int>(fa.rows()), cols = static_cast<int>(fb.rows());
    Tube tube = k == levels ? fullTube(rows, cols) : projectPath(path, rows, cols, options.radius);
    Result<DtwResult> r =
        options.maxRun > 0 ? slopeLimitedTubeDtw(fa, fb, tube, options.maxRun) : tubeDtw(fa, fb, tube);
    if (!r) return makeError("IMDTW level " + std::to_string(k) + ": " + r.error().message);
    out.dtw.cellsEvaluated += r->cellsEvaluated;
    peak = std::max(peak, r->bytesAllocated + path.capacity() * sizeof(PathStep));
    path = std::move(r->path);
    if (k == 0) {
      out.dtw.cost = r->cost;
      out.tube = std::move(tube);
    }
  }
  out.dtw.path = std::move(path);
  out.dtw.bytesAllocated = pyramidBytes + peak;
  return out;
}

}  // namespace mm
