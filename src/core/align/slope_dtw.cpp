#include "core/align/slope_dtw.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace mm {

namespace {

constexpr double kSlopeInf = std::numeric_limits<double>::infinity();

// States of a cell: 0 entered by a diagonal step (or the start), 1..k by the r-th vertical step (1,0) of a run,
// k+1..2k by the r-th horizontal step (0,1) of a run.
struct SlopeStates {
  int k = 1;
  int count() const { return 2 * k + 1; }
  int vertical(int r) const { return r; }
  int horizontal(int r) const { return k + r; }
};

// The accumulated costs of one tube row, per state: value(s, j) for columns lo .. lo + width - 1.
struct SlopeRow {
  int lo = 0, width = 0, stride = 0;
  std::vector<double> cost;
  void reset(int l, int w, int states) {
    lo = l;
    width = w;
    stride = w;
    cost.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(states), kSlopeInf);
  }
  double at(int s, int j) const {
    if (j < lo || j >= lo + width) return kSlopeInf;
    return cost[static_cast<std::size_t>(s) * static_cast<std::size_t>(stride) + static_cast<std::size_t>(j - lo)];
  }
  double& ref(int s, int j) {
    return cost[static_cast<std::size_t>(s) * static_cast<std::size_t>(stride) + static_cast<std::size_t>(j - lo)];
  }
};

// The cheapest of the states `first` and `from..to` of a cell (ties: the lowest state), and which it is.
std::pair<double, int> cheapest(const SlopeRow& row, int j, int first, int from, int to) {
  double best = row.at(first, j);
  int which = first;
  for (int s = from; s <= to; ++s)
    if (const double v = row.at(s, j); v < best) {
      best = v;
      which = s;
    }
  return {best, which};
}

}  // namespace

Result<DtwResult> slopeLimitedTubeDtw(const FeatureMatrix& a, const FeatureMatrix& b, const Tube& tube, int maxRun) {
  const int n = tube.rows, m = tube.cols;
  if (maxRun < 1 || maxRun > kMaxSlopeRun)
    return makeError("slope-limited DTW: maxRun must be 1 .. " + std::to_string(kMaxSlopeRun));
  if (n < 1 || m < 1 || a.rows() != n || b.rows() != m || a.cols() != b.cols() ||
      tube.lo.size() != static_cast<std::size_t>(n) || tube.offset.size() != static_cast<std::size_t>(n) + 1)
    return makeError("slope-limited DTW: the tube does not match the sequences");
  if (tube.lo[0] != 0 || tube.hi[static_cast<std::size_t>(n - 1)] != m - 1)
    return makeError("slope-limited DTW: the tube must contain (0,0) and (n-1,m-1)");
  const SlopeStates st{maxRun};
  const int states = st.count();
  // Per cell and state the state of the cell it came from (backtracking); cells in tube order, states inner.
  std::vector<std::uint8_t> from(static_cast<std::size_t>(tube.cellCount()) * static_cast<std::size_t>(states), 0);
  const auto fromAt = [&](int i, int j, int s) -> std::uint8_t& {
    const std::size_t ui = static_cast<std::size_t>(i);
    const std::size_t cell = static_cast<std::size_t>(tube.offset[ui] + j - tube.lo[ui]);
    return from[cell * static_cast<std::size_t>(states) + static_cast<std::size_t>(s)];
  };
  SlopeRow prev, cur;
  Eigen::VectorXd local;
  for (int i = 0; i < n; ++i) {
    const std::size_t ui = static_cast<std::size_t>(i);
    const int lo = tube.lo[ui], w = tube.hi[ui] - lo + 1;
    local.noalias() = b.middleRows(lo, w) * a.row(i).transpose();
    local = (1.0 - local.array()).matrix();
    cur.reset(lo, w, states);
    for (int j = lo; j < lo + w; ++j) {
      const double c = local(j - lo);
      if (i == 0 && j == 0) {
        cur.ref(0, 0) = c;
        continue;
      }
      if (i > 0) {  // diagonal from any state; a vertical run starts after a diagonal or horizontal step
        const auto [d, ds] = cheapest(prev, j - 1, 0, 1, states - 1);
        cur.ref(0, j) = d + c;
        fromAt(i, j, 0) = static_cast<std::uint8_t>(ds);
        const auto [v, vs] = cheapest(prev, j, 0, st.horizontal(1), st.horizontal(st.k));
        cur.ref(st.vertical(1), j) = v + c;
        fromAt(i, j, st.vertical(1)) = static_cast<std::uint8_t>(vs);
        for (int r = 2; r <= st.k; ++r) {
          cur.ref(st.vertical(r), j) = prev.at(st.vertical(r - 1), j) + c;
          fromAt(i, j, st.vertical(r)) = static_cast<std::uint8_t>(st.vertical(r - 1));
        }
      }
      if (j > lo) {  // a horizontal run starts after a diagonal or vertical step
        const auto [h, hs] = cheapest(cur, j - 1, 0, st.vertical(1), st.vertical(st.k));
        cur.ref(st.horizontal(1), j) = h + c;
        fromAt(i, j, st.horizontal(1)) = static_cast<std::uint8_t>(hs);
        for (int r = 2; r <= st.k; ++r) {
          cur.ref(st.horizontal(r), j) = cur.at(st.horizontal(r - 1), j - 1) + c;
          fromAt(i, j, st.horizontal(r)) = static_cast<std::uint8_t>(st.horizontal(r - 1));
        }
      }
    }
    std::swap(prev, cur);
  }
  const auto [cost, endState] = cheapest(prev, m - 1, 0, 1, states - 1);
  if (!std::isfinite(cost))
    return makeError("slope-limited DTW: no path with at most " + std::to_string(maxRun) +
                     " steps in a row off the diagonal joins (0,0) to (" + std::to_string(n - 1) + "," +
                     std::to_string(m - 1) + ") inside the tube (the lengths differ too much)");
  DtwResult r;
  r.cost = cost;
  r.cellsEvaluated = tube.cellCount();
  int i = n - 1, j = m - 1, s = endState;
  r.path.push_back({i, j});
  while (i > 0 || j > 0) {
    const int before = fromAt(i, j, s);
    if (s == 0) {
      --i;
      --j;
    } else if (s <= st.k) {
      --i;
    } else {
      --j;
    }
    s = before;
    if (!tube.contains(i, j)) return makeError("slope-limited DTW: backtracking left the tube");
    r.path.push_back({i, j});
  }
  std::reverse(r.path.begin(), r.path.end());
  r.bytesAllocated = from.capacity() + (prev.cost.capacity() + cur.cost.capacity()) * sizeof(double) +
                     r.path.capacity() * sizeof(PathStep) + tube.bytes();
  return r;
}

Result<DtwResult> slopeLimitedDtw(const FeatureMatrix& a, const FeatureMatrix& b, int maxRun) {
  if (maxRun == 0) return exactDtw(a, b);
  if (Status s = validateDtwInputs(a, b, "slope-limited DTW"); !s) return s.error();
  const std::int64_t cells = static_cast<std::int64_t>(a.rows()) * static_cast<std::int64_t>(b.rows());
  if (cells > kMaxFullMatrixCells / 8)
    return makeError("slope-limited DTW: " + std::to_string(a.rows()) + " x " + std::to_string(b.rows()) +
                     " cells is too many for exact DTW; use IMDTW");
  return slopeLimitedTubeDtw(a, b, fullTube(static_cast<int>(a.rows()), static_cast<int>(b.rows())), maxRun);
}

}  // namespace mm
