#include "core/tensor/decomposition.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/morph/detail/morph_model_data.h"
#include "core/morph/morph_decomposition.h"
#include "core/motion/kinematics.h"
#include "support/small_manifest.h"
#include "support/tensor_testing.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm {
namespace {

TuckerModel lossless(const Tensor& x) {
  HosvdOptions h;
  h.ranks = losslessRanks(x.dims());
  h.kind = HosvdKind::Plain;
  return *computeHosvd(x, h);
}

TEST(Decomposition, MethodNames) {
  for (DecompositionMethod m : {DecompositionMethod::kHosvd, DecompositionMethod::kStHosvd, DecompositionMethod::kHooi})
    EXPECT_EQ(*parseDecompositionMethod(toString(m)), m);
  auto bad = parseDecompositionMethod("tucker");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("'tucker'; expected one of: st-hosvd, hosvd, hooi"), std::string::npos);
}

TEST(Decomposition, EqualSizeAndHooiNoWorseThanStHosvd) {
  const Tensor x = test::randomTensor({12, 9, 5, 4}, 7);
  const TuckerModel full = lossless(x);
  const TensorDims ranks{4, 3, 2, 2};
  DecompositionOptions o;
  double err[3];
  int k = 0;
  for (DecompositionMethod m :
       {DecompositionMethod::kHosvd, DecompositionMethod::kStHosvd, DecompositionMethod::kHooi}) {
    o.method = m;
    auto t = decomposeAt(x, full, ranks, o);
    ASSERT_TRUE(t.ok()) << t.error().what();
    EXPECT_EQ(t->ranks(), ranks);
    EXPECT_EQ(t->storedNumbers(), storedNumbersAt(x.dims(), ranks));
    err[k++] = relativeError(x, reconstruct(*t));
  }
  EXPECT_LE(err[2], err[1] + test::kHooiFitSlack);  // HOOI starts from ST-HOSVD and never loses fit
  EXPECT_LT(err[2], err[0]);                        // and beats the plain truncation on random data
  // At the lossless ranks every method is exact.
  for (DecompositionMethod m :
       {DecompositionMethod::kHosvd, DecompositionMethod::kStHosvd, DecompositionMethod::kHooi}) {
    o.method = m;
    auto t = decomposeAt(x, full, losslessRanks(x.dims()), o);
    ASSERT_TRUE(t.ok());
    EXPECT_LT(relativeError(x, reconstruct(*t)), test::kReconstruction) << toString(m);
  }
}

TEST(Decomposition, BadRanksAreErrors) {
  const Tensor x = test::randomTensor({6, 5, 3}, 3);
  const TuckerModel full = lossless(x);
  auto a = decomposeAt(x, full, {2, 2}, {});
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("2 ranks given for a tensor of 3 modes"), std::string::npos);
  auto b = decomposeAt(x, full, {2, 2, 4}, {});
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().message.find("rank 4 for mode 2 is outside 1..3"), std::string::npos);
}

TEST(Decomposition, RankPathDropsOneComponentAtATime) {
  const Tensor x = test::randomTensor({10, 7, 4, 3}, 11);
  const TuckerModel full = lossless(x);
  const std::vector<TensorDims> path = rankPath(full);
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front(), full.ranks());
  EXPECT_EQ(path.back(), TensorDims(4, 1));
  for (size_t i = 1; i < path.size(); ++i) {
    Eigen::Index drop = 0;
    for (size_t n = 0; n < 4; ++n) drop += path[i - 1][n] - path[i][n];
    EXPECT_EQ(drop, 1);
    EXPECT_LT(storedNumbersAt(x.dims(), path[i]), storedNumbersAt(x.dims(), path[i - 1]));
  }
  const long long budget = storedNumbersAt(x.dims(), full.ranks()) / 3;
  const TensorDims r = ranksForBudget(full, budget);
  EXPECT_LE(storedNumbersAt(x.dims(), r), budget);
  // A low-rank tensor: the path first drops the components that carry nothing.
  const Tensor low = reconstruct(test::randomLowRankModel({9, 8, 5}, {3, 2, 2}, 4));
  const TuckerModel lowFull = lossless(low);
  const TensorDims exact = ranksForBudget(lowFull, storedNumbersAt(low.dims(), {3, 2, 2}));
  EXPECT_EQ(exact, TensorDims({3, 2, 2}));
}

class MorphDecompositionTest : public ::testing::Test {
 protected:
  void SetUp() override { MM_REQUIRE_DATA(); }
};

TEST_F(MorphDecompositionTest, HooiModelIsSavedAndSynthesisesAsBefore) {
  auto model = buildMorphModel(test::rotateArmsManifest());
  ASSERT_TRUE(model.ok()) << model.error().what();
  std::vector<int> ranks = model->fullRanks();
  ranks[0] = 6;
  ranks[1] = 10;
  ranks[2] = 1;
  // The plain truncation at the same ranks, for comparison.
  ASSERT_TRUE(model->setRanks(ranks).ok());
  const size_t stored = model->storedNumbers();
  const double hosvdError = projectedRelativeError(model->data().truncated());
  DecompositionOptions o;
  o.method = DecompositionMethod::kHooi;
  HooiReport rep;
  ASSERT_TRUE(applyDecomposition(*model, ranks, o, &rep).ok());
  EXPECT_GE(rep.iterations, 1);
  EXPECT_EQ(model->fullRanks(), ranks);
  EXPECT_EQ(model->storedNumbers(), stored);  // equal stored size
  EXPECT_LE(projectedRelativeError(model->data().truncated()), hosvdError + test::kProjectedError);
  EXPECT_EQ(model->data().decomposition, "hooi");
  const ModelErrors e = model->errors();
  EXPECT_GT(e.meanDegrees, 0.0);
  // A second decomposition of an already truncated model is refused, the model unchanged.
  auto again = applyDecomposition(*model, ranks, o);
  ASSERT_FALSE(again.ok());
  EXPECT_NE(again.error().message.find("already truncated (hooi)"), std::string::npos);

  const std::vector<Eigen::VectorXd> w = {Eigen::Vector2d(0.5, 0.5), Eigen::VectorXd::Ones(1),
                                          Eigen::Vector2d(1.5, -0.5)};
  auto before = model->synthesize(w);
  ASSERT_TRUE(before.ok());
  const auto path = std::filesystem::temp_directory_path() / ("mm_hooi_" + std::to_string(::getpid()) + ".mmm");
  WriteOptions wo;
  wo.force = true;
  ASSERT_TRUE(model->save(path, wo).ok());
  auto loaded = MorphModel::load(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().what();
  EXPECT_EQ(loaded->fullRanks(), ranks);
  EXPECT_EQ(loaded->storedNumbers(), stored);
  EXPECT_EQ(loaded->data().decomposition, "hooi");
  auto after = loaded->synthesize(w);
  ASSERT_TRUE(after.ok());
  const Eigen::MatrixXd a = jointTips(model->skeleton(), *before), b = jointTips(loaded->skeleton(), *after);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff() * 100.0, test::kSavedModelCm);
}

TEST_F(MorphDecompositionTest, BadRanksLeaveTheModelUnchanged) {
  auto model = buildMorphModel(test::rotateArmsManifest());
  ASSERT_TRUE(model.ok()) << model.error().what();
  const std::vector<int> full = model->fullRanks();
  auto count = applyDecomposition(*model, {2, 2}, {});
  ASSERT_FALSE(count.ok());
  EXPECT_NE(count.error().message.find("expected 5 ranks"), std::string::npos);
  std::vector<int> big = full;
  big[3] = 2;  // the style mode has one label
  auto range = applyDecomposition(*model, big, {});
  ASSERT_FALSE(range.ok());
  EXPECT_NE(range.error().message.find("rank 2 for mode 'style' is outside 1..1"), std::string::npos);
  EXPECT_EQ(model->fullRanks(), full);
  EXPECT_TRUE(model->data().decomposition.empty());
}

TEST(Decomposition, RankLists) {
  EXPECT_EQ(*parseRankList("20,40,5"), std::vector<int>({20, 40, 5}));
  for (const char* bad : {"", "a,b", "3,,4", "3,", "0,2", "-1", "2.5"}) EXPECT_FALSE(parseRankList(bad).ok()) << bad;
}

}  // namespace
}  // namespace mm
