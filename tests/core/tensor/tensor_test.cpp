#include "core/tensor/tensor.h"

#include <gtest/gtest.h>

#include "support/tensor_testing.h"
#include "support/tolerances.h"

namespace mm {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;

// Visits every multi-index of dims, mode 0 fastest.
template <class F>
void forEachIndex(const TensorDims& dims, F f) {
  std::vector<Index> idx(dims.size(), 0);
  const Index total = dimsProduct(dims);
  for (Index k = 0; k < total; ++k) {
    f(idx);
    for (size_t m = 0; m < dims.size(); ++m) {
      if (++idx[m] < dims[m]) break;
      idx[m] = 0;
    }
  }
}

TEST(Tensor, OffsetIsModeZeroFastest) {
  Tensor t({2, 3, 4});
  EXPECT_EQ(t.offset({1, 0, 0}), 1);
  EXPECT_EQ(t.offset({0, 1, 0}), 2);
  EXPECT_EQ(t.offset({0, 0, 1}), 6);
  EXPECT_EQ(t.offset({1, 2, 3}), 1 + 2 * 2 + 6 * 3);
  t({1, 2, 3}) = 5.0;
  EXPECT_EQ(t.data()[23], 5.0);
}

TEST(Tensor, MakeRejectsBadShapes) {
  EXPECT_FALSE(Tensor::make({}, Eigen::VectorXd()).ok());
  EXPECT_FALSE(Tensor::make({2, 0}, Eigen::VectorXd()).ok());
  EXPECT_FALSE(Tensor::make({2, 3}, Eigen::VectorXd::Zero(5)).ok());
  EXPECT_FALSE(Tensor::make(TensorDims(9, 1), Eigen::VectorXd::Zero(1)).ok());
  auto r = Tensor::make({2, 3}, Eigen::VectorXd::Zero(5));
  EXPECT_NE(r.error().message.find("2x3"), std::string::npos);
  EXPECT_TRUE(Tensor::make({2, 3}, Eigen::VectorXd::Zero(6)).ok());
}

TEST(Tensor, UnfoldFollowsKoldaAndFoldsBack) {
  const Tensor t = test::randomTensor({3, 4, 2, 5}, 7);
  for (int mode = 0; mode < t.order(); ++mode) {
    const MatrixXd u = unfold(t, mode);
    ASSERT_EQ(u.rows(), t.dim(mode));
    ASSERT_EQ(u.cols(), t.size() / t.dim(mode));
    forEachIndex(t.dims(), [&](const std::vector<Index>& idx) {
      Index col = 0, stride = 1;  // Kolda: other modes in order, lowest fastest
      for (int k = 0; k < t.order(); ++k) {
        if (k == mode) continue;
        col += idx[static_cast<size_t>(k)] * stride;
        stride *= t.dim(k);
      }
      EXPECT_EQ(u(idx[static_cast<size_t>(mode)], col), t(idx));
    });
    const Tensor back = fold(u, mode, t.dims());
    EXPECT_EQ(back.values(), t.values());
  }
}

TEST(Tensor, ModeProductMatchesNaiveLoop) {
  const Tensor t = test::randomTensor({4, 3, 5, 2}, 11);
  std::mt19937_64 rng(3);
  for (int mode = 0; mode < t.order(); ++mode) {
    const MatrixXd m = test::randomMatrix(6, t.dim(mode), rng);
    const Tensor y = modeProduct(t, mode, m);
    TensorDims dims = t.dims();
    dims[static_cast<size_t>(mode)] = 6;
    ASSERT_EQ(y.dims(), dims);
    Tensor naive(dims);
    forEachIndex(dims, [&](const std::vector<Index>& idx) {
      std::vector<Index> src = idx;
      double s = 0.0;
      for (Index i = 0; i < t.dim(mode); ++i) {
        src[static_cast<size_t>(mode)] = i;
        s += m(idx[static_cast<size_t>(mode)], i) * t(src);
      }
      naive(idx) = s;
    });
    EXPECT_LT(relativeError(naive, y), test::kTensorProduct) << "mode " << mode;
    // Unfolding identity Y_(n) = M X_(n), and the transposed variant.
    EXPECT_LT((unfold(y, mode) - m * unfold(t, mode)).norm(), test::kTensorProduct * y.norm());
    const Tensor yt = modeProductTransposed(t, mode, MatrixXd(m.transpose()));
    EXPECT_LT(relativeError(y, yt), test::kTensorProduct);
  }
}

TEST(Tensor, GramEqualsUnfoldingProduct) {
  const Tensor t = test::randomTensor({5, 4, 3, 2}, 5);
  for (int mode = 0; mode < t.order(); ++mode) {
    const MatrixXd u = unfold(t, mode);
    const MatrixXd g = gram(t, mode);
    EXPECT_LT((g - u * u.transpose()).norm(), test::kTensorProduct * g.norm()) << "mode " << mode;
    EXPECT_EQ(g, g.transpose());
  }
}

// Dims large enough for several blocks (and a partial last one) in every mode of the blocked routines.
TEST(Tensor, InPlaceProductMatchesModeProduct) {
  const Tensor t = test::randomTensor({70, 9, 3, 40}, 13);
  std::mt19937_64 rng(5);
  Eigen::VectorXd scratch;
  for (int mode = 0; mode < t.order(); ++mode)
    for (bool transposeM : {false, true}) {
      const MatrixXd m = test::randomMatrix(t.dim(mode), t.dim(mode), rng);
      Tensor y = t;
      modeProductInPlace(y, mode, m, transposeM, scratch);
      const Tensor expected = transposeM ? modeProductTransposed(t, mode, m) : modeProduct(t, mode, m);
      ASSERT_EQ(y.dims(), t.dims());
      EXPECT_LT(relativeError(expected, y), test::kTensorProduct) << "mode " << mode << " transposed " << transposeM;
    }
}

TEST(Tensor, BlockedGramEqualsUnfoldingProduct) {
  const Tensor t = test::randomTensor({70, 9, 3, 40}, 17);
  for (int mode = 0; mode < t.order(); ++mode) {
    const MatrixXd u = unfold(t, mode);
    const MatrixXd g = gram(t, mode);
    EXPECT_LT((g - u * u.transpose()).norm(), test::kTensorProduct * g.norm()) << "mode " << mode;
    EXPECT_EQ(g, g.transpose());
  }
}

TEST(Tensor, LeadingBlockAndNorms) {
  const Tensor t = test::randomTensor({4, 3, 5}, 9);
  const Tensor b = leadingBlock(t, {2, 3, 1});
  ASSERT_EQ(b.dims(), (TensorDims{2, 3, 1}));
  forEachIndex(b.dims(), [&](const std::vector<Index>& idx) { EXPECT_EQ(b(idx), t(idx)); });
  EXPECT_NEAR(t.norm() * t.norm(), t.values().squaredNorm(), test::kExact * t.values().squaredNorm());
  Tensor u = t;
  u.data()[3] += 2.0;
  EXPECT_NEAR(differenceNorm(t, u), 2.0, test::kExact);
  EXPECT_NEAR(relativeError(t, u), 2.0 / t.norm(), test::kExact);
  EXPECT_EQ(relativeError(t, t), 0.0);
}

TEST(Tensor, ReshapeMergesFrameAndDofModes) {
  // frame-dof (f, n, a) reshaped to data (f*n, a): the data index is frame + f*dof.
  const Tensor t = test::randomTensor({3, 2, 4}, 1);
  const Tensor d = t.reshaped({6, 4});
  EXPECT_EQ(d({1 + 3 * 1, 2}), t({1, 1, 2}));
}

}  // namespace
}  // namespace mm
