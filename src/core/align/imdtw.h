// Iterative Multi-scale DTW (Zinke and Mayer 2006, as the paper's section 3.1 describes it).
//
// Level k of a sequence averages its window features over windows of 2^k frames (frames [w 2^k, (w+1) 2^k),
// the last window truncated) and renormalises them to unit length. Exact DTW runs at the coarsest level L (the
// shorter sequence still has at least `coarsestFrames` windows). At every finer level the coarser path is
// projected (coarse cell (I, J) covers fine rows 2I, 2I+1 and columns 2J, 2J+1), widened by `radius` cells in
// both directions, and DTW is solved inside that tube only; the path is backtracked inside the tube.
// A Tube stores one column range [lo, hi] per row and the accumulated costs of its cells only, so for a fixed
// radius time and memory grow linearly with the sequence length; the full n x m matrix is never allocated.
#pragma once

#include <cstdint>
#include <vector>

#include "core/align/dtw.h"

namespace mm {

// A monotone band of cells: row i holds columns lo[i] .. hi[i] (inclusive).
struct Tube {
  int rows = 0;
  int cols = 0;
  std::vector<int> lo, hi;
  std::vector<std::int64_t> offset;  // offset[i]: index of (i, lo[i]) in cell storage; offset[rows] = cell count

  std::int64_t cellCount() const { return offset.empty() ? 0 : offset.back(); }
  bool contains(int i, int j) const {
    return i >= 0 && i < rows && j >= lo[static_cast<std::size_t>(i)] && j <= hi[static_cast<std::size_t>(i)];
  }
  std::size_t bytes() const;
};

// Every cell of an n x m matrix as a tube.
Tube fullTube(int rows, int cols);
// The tube at the finer level (rows x cols) around a path of the coarser level, widened by radius.
Tube projectPath(const WarpPath& coarsePath, int rows, int cols, int radius);

// One coarsening step: sums of consecutive pairs of rows (the last row alone when the count is odd).
FeatureMatrix sumPairs(const FeatureMatrix& f);

// Exact DTW restricted to the tube (cells outside cost +inf), with the path backtracked inside it.
// The tube must contain (0,0) and (rows-1, cols-1) and connect them; otherwise an Error.
Result<DtwResult> tubeDtw(const FeatureMatrix& a, const FeatureMatrix& b, const Tube& tube);

struct ImdtwOptions {
  int radius = 8;  // tube half-width added around the projected path, cells, >= 0
  // Coarsen while the shorter sequence keeps at least this many windows. 256 keeps the coarsest level, which is
  // solved exactly, detailed enough for repetitive motion: a coarser start loses path accuracy that the tube does
  // not win back, for about the same cell count (docs/performance.md). Clips shorter than 512 frames are then
  // solved exactly.
  int coarsestFrames = 256;
  int maxLevels = 30;  // upper bound on the number of coarsenings (0 = plain exact DTW)
  // Slope limit at every level (slope_dtw.h): at most this many steps in a row off the diagonal; 0 = none.
  int maxRun = 0;
};

struct ImdtwResult {
  DtwResult dtw;   // cost, full-resolution path, cells evaluated over all levels, peak bytes
  Tube tube;       // the finest level's tube (the cells evaluated at full resolution)
  int levels = 0;  // coarsenings used (0 = exact DTW on the inputs)
};

Result<ImdtwResult> imdtw(const FeatureMatrix& a, const FeatureMatrix& b, const ImdtwOptions& options = {});

}  // namespace mm
