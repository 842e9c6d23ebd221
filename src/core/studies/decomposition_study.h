// The "better decompositions" study of one data set, as tables for `modemorph compare` and a later
// `modemorph report`:
//
// 1. Equal stored size. For each budget (a fraction of the raw clip data: frames x skeleton channels x cells, the
//    same numbers for the Euler and the quaternion version of a set, so the two are compared at equal size), the
//    ranks come from rankPath/ranksForBudget (decomposition.h) and the three methods (hosvd, st-hosvd, hooi) are
//    computed at exactly those ranks: equal core + factor counts. Beside them, PCA with the most components whose
//    stored numbers (axes + scores + mean) fit the same budget. Errors: the paper's E (degrees) and joint
//    positions (mean and max, cm) over every frame of every cell.
// 2. Equal error. For each target E (degrees), the smallest model reaching it (per method, searched along rankPath
//    by bisection: the error grows along the path, which is checked at the found point and its successor) and
//    the smallest PCA (fewest components, by bisection over k) reaching it, with their stored numbers.
// 3. Synthesis (blend_study.h): joint flips and foot skating of originals and blends.
#pragma once

#include <string>
#include <vector>

#include "core/morph/morph_model.h"
#include "core/tensor/decomposition.h"

namespace mm {

struct StudyOptions {
  std::vector<double> sizeFractions = {0.3, 0.1, 0.05, 0.02, 0.01};  // of the raw clip numbers
  std::vector<double> targetDegrees = {0.5, 1.0, 2.0, 4.0};
  HooiOptions hooi{50, 1e-8};
};

struct MethodErrors {
  ModelErrors errors;
  double relativeError = 0.0;  // ||X - T|| / ||X|| of the tensor
  int hooiSweeps = 0;          // hooi only
};

struct SizeRow {
  double fraction = 0.0;
  long long budget = 0;    // numbers allowed
  std::vector<int> ranks;  // the same for all three methods
  long long stored = 0;    // core + factors at those ranks
  MethodErrors method[3];  // indexed by DecompositionMethod (hosvd, st-hosvd, hooi)
  int pcaComponents = 0;   // 0: not even one component fits the budget
  long long pcaStored = 0;
  ModelErrors pca;
};

struct TargetRow {
  double targetDegrees = 0.0;
  long long stored[3] = {-1, -1, -1};  // smallest model reaching the target per method; -1: none on the path
  std::vector<int> ranks[3];
  double reached[3] = {0, 0, 0};  // its E
  int pcaComponents = -1;         // -1: no k reaches it
  long long pcaStored = -1;
  double pcaReached = 0.0;
};

struct DataSetStudy {
  std::string name;
  std::string representation;  // "euler" or "quaternion"
  std::string cellsKey;        // the cells' motion files: equal for the two representations of one set
  int frames = 0, channels = 0, tensorDofs = 0, cells = 0;
  std::vector<int> losslessRanks;
  long long rawNumbers = 0;  // frames x channels x cells
  long long losslessStored = 0;
  std::vector<SizeRow> sizes;
  std::vector<TargetRow> targets;
};

// Needs a model built from its manifest (aligned clips and data tensor). `progress` gets a fraction and a label.
Result<DataSetStudy> studyDecompositions(const MorphModel& model, const StudyOptions& options = {},
                                         const ProgressFn& progress = {});

// Markdown: per set the equal-size and equal-error tables, then Euler against quaternion for every pair of
// studies with the same cells. CSV: one line per (set, table, row, method).
std::string decompositionStudyMarkdown(const std::vector<DataSetStudy>& studies);
std::string decompositionStudyCsv(const std::vector<DataSetStudy>& studies);

}  // namespace mm
