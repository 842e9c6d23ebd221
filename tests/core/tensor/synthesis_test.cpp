#include "core/tensor/synthesis.h"

#include <gtest/gtest.h>

#include "support/tensor_testing.h"
#include "support/tolerances.h"

namespace mm {
namespace {

using Eigen::Index;
using Eigen::VectorXd;

TuckerModel decompose(const Tensor& x, TensorDims ranks) {
  HosvdOptions o;
  o.ranks = std::move(ranks);
  return *computeHosvd(x, o);
}

double relDiff(const VectorXd& a, const VectorXd& b) { return (a - b).norm() / std::max(a.norm(), 1e-300); }

// frame-dof arrangement: (frames, dofs, actors, styles, repetitions).
const TensorDims kFrameDof{9, 6, 3, 2, 2};

TEST(Synthesis, OneHotReproducesEveryCell) {
  const Tensor x = test::randomTensor(kFrameDof, 41);
  const TuckerModel full = decompose(x, losslessRanks(x.dims()));
  const TuckerModel small = *truncateModel(full, {4, 3, 2, 2, 1});
  const Tensor approx = reconstruct(small);
  for (Index a = 0; a < 3; ++a)
    for (Index s = 0; s < 2; ++s)
      for (Index r = 0; r < 2; ++r) {
        const Tensor cell = *reconstructCell(full, {-1, -1, a, s, r});
        ASSERT_EQ(cell.dims(), (TensorDims{9, 6}));
        EXPECT_LT(relDiff(*cellValues(x, 2, {a, s, r}), cell.values()), test::kReconstruction);
        const Tensor cellSmall = *reconstructCell(small, {-1, -1, a, s, r});
        EXPECT_LT(relDiff(*cellValues(approx, 2, {a, s, r}), cellSmall.values()), test::kSynthesisCell);
      }
}

TEST(Synthesis, DataArrangementGivesTheSameClip) {
  const Tensor x = test::randomTensor(kFrameDof, 42);
  const Tensor data = x.reshaped({54, 3, 2, 2});
  const TuckerModel m = decompose(data, losslessRanks(data.dims()));
  const Tensor cell = *reconstructCell(m, {-1, 1, 0, 1});
  ASSERT_EQ(cell.dims(), (TensorDims{54}));
  EXPECT_LT(relDiff(*cellValues(x, 2, {1, 0, 1}), cell.values()), test::kReconstruction);
  // The output is one frames x dofs column-major clip.
  const Eigen::Map<const Eigen::MatrixXd> clip(cell.data(), 9, 6);
  EXPECT_NEAR(clip(4, 3), x({4, 3, 1, 0, 1}), test::kReconstruction);
}

TEST(Synthesis, WeightsInterpolateAndExtrapolateLinearly) {
  const Tensor x = test::randomTensor(kFrameDof, 43);
  const TuckerModel m = decompose(x, losslessRanks(x.dims()));
  const VectorXd actor = (VectorXd(3) << 0.5, 0.5, 0.0).finished();
  const VectorXd style = (VectorXd(2) << 1.5, -0.5).finished();  // extrapolation
  const VectorXd rep = meanWeights(2);
  const Tensor out = *synthesize(m, {VectorXd(), VectorXd(), actor, style, rep});
  VectorXd expected = VectorXd::Zero(54);
  for (Index a = 0; a < 3; ++a)
    for (Index s = 0; s < 2; ++s)
      for (Index r = 0; r < 2; ++r) expected += actor(a) * style(s) * rep(r) * *cellValues(x, 2, {a, s, r});
  EXPECT_LT(relDiff(expected, out.values()), test::kReconstruction);
}

TEST(Synthesis, SynthesizerReusesBuffersAcrossSliderMoves) {
  const Tensor x = test::randomTensor(kFrameDof, 44);
  const TuckerModel m = *truncateModel(decompose(x, losslessRanks(x.dims())), {5, 4, 3, 2, 2});
  Synthesizer s = *Synthesizer::make(m, {false, false, true, true, true});
  EXPECT_EQ(s.outputDims(), (TensorDims{9, 6}));
  VectorXd out(s.outputSize());
  std::vector<VectorXd> w{VectorXd(), VectorXd(), oneHotWeights(3, 2), oneHotWeights(2, 1), oneHotWeights(2, 0)};
  for (double t : {0.0, 0.25, 1.0}) {
    w[2] = (1.0 - t) * oneHotWeights(3, 0) + t * oneHotWeights(3, 1);
    ASSERT_TRUE(s.run(w, out).ok());
    EXPECT_LT(relDiff(synthesize(m, w)->values(), out), test::kSynthesisCell);
    const VectorXd blend = (1.0 - t) * reconstructCell(m, {-1, -1, 0, 1, 0})->values() +
                           t * reconstructCell(m, {-1, -1, 1, 1, 0})->values();
    EXPECT_LT(relDiff(blend, out), test::kSynthesisCell);
  }
}

TEST(Synthesis, AllModesNaturalGivesOneNumber) {
  const Tensor x = test::randomTensor({3, 2}, 45);
  const TuckerModel m = decompose(x, {3, 2});
  const Tensor v = *synthesize(m, {oneHotWeights(3, 2), oneHotWeights(2, 1)});
  ASSERT_EQ(v.size(), 1);
  EXPECT_NEAR(v.data()[0], x({2, 1}), test::kReconstruction);
}

TEST(Synthesis, ClipsGoInAndComeOutAsMotionValues) {
  std::mt19937_64 rng(7);
  Tensor x({9, 6, 3, 2});
  RowMatrix clip = test::randomMatrix(9, 6, rng);
  ASSERT_TRUE(setCellValues(x, 2, {2, 1}, clip).ok());
  EXPECT_EQ(x({4, 5, 2, 1}), clip(4, 5));
  Tensor data = x.reshaped({54, 3, 2});
  EXPECT_EQ(data({4 + 9 * 5, 2, 1}), clip(4, 5));
  EXPECT_EQ(*cellToClip(*cellValues(x, 2, {2, 1}), 9, 6), clip);
  EXPECT_FALSE(setCellValues(x, 2, {2, 1}, RowMatrix(8, 6)).ok());
  EXPECT_FALSE(setCellValues(data, 1, {3, 0}, clip).ok());
  EXPECT_FALSE(cellToClip(Eigen::VectorXd(53), 9, 6).ok());
  const TuckerModel m = decompose(data, losslessRanks(data.dims()));
  EXPECT_LT((*cellToClip(reconstructCell(m, {-1, 2, 1})->values(), 9, 6) - clip).norm(),
            test::kReconstruction * clip.norm());
}

TEST(Synthesis, RejectsBadWeights) {
  const Tensor x = test::randomTensor(kFrameDof, 46);
  const TuckerModel m = decompose(x, {4, 3, 2, 2, 1});
  Synthesizer s = *Synthesizer::make(m, {false, false, true, true, true});
  VectorXd out(s.outputSize());
  auto st = s.run({VectorXd(), VectorXd(), meanWeights(2), meanWeights(2), meanWeights(2)}, out);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("mode 2 has 3 labels"), std::string::npos);
  VectorXd nan = meanWeights(3);
  nan(1) = std::nan("");
  EXPECT_FALSE(s.run({VectorXd(), VectorXd(), nan, meanWeights(2), meanWeights(2)}, out).ok());
  VectorXd wrong(5);
  EXPECT_FALSE(s.run({VectorXd(), VectorXd(), meanWeights(3), meanWeights(2), meanWeights(2)}, wrong).ok());
  EXPECT_FALSE(Synthesizer::make(m, {true, false}).ok());
  EXPECT_FALSE(reconstructCell(m, {-1, -1, 3, 0, 0}).ok());
  EXPECT_FALSE(cellValues(x, 2, {0, 0}).ok());
}

}  // namespace
}  // namespace mm
