#include "app/gui/weights.h"

#include <gtest/gtest.h>

#include "support/tolerances.h"

namespace mm::app {
namespace {

TEST(Weights, InterpolationKeepsTheSumAtOne) {
  Eigen::VectorXd w = meanWeights(4);
  setWeight(w, 1, 0.7, WeightMode::kInterpolate);
  EXPECT_NEAR(w.sum(), 1.0, test::kExact);
  EXPECT_DOUBLE_EQ(w[1], 0.7);
  // The others keep their proportions (equal here).
  EXPECT_NEAR(w[0], 0.1, test::kExact);
  EXPECT_NEAR(w[3], 0.1, test::kExact);
  setWeight(w, 0, 0.0, WeightMode::kInterpolate);
  EXPECT_NEAR(w.sum(), 1.0, test::kExact);
  EXPECT_NEAR(w[1] / w[2], 7.0, 1e-9);
}

TEST(Weights, InterpolationFromOneHotSharesTheRest) {
  Eigen::VectorXd w = oneHot(3, 2);
  setWeight(w, 2, 0.4, WeightMode::kInterpolate);
  EXPECT_NEAR(w[0], 0.3, test::kExact);
  EXPECT_NEAR(w[1], 0.3, test::kExact);
  EXPECT_NEAR(w.sum(), 1.0, test::kExact);
}

TEST(Weights, TwoLabelsMoveOppositely) {
  Eigen::VectorXd w = oneHot(2, 0);
  setWeight(w, 1, 0.25, WeightMode::kInterpolate);
  EXPECT_NEAR(w[0], 0.75, test::kExact);
  setWeight(w, 1, 1.5, WeightMode::kInterpolate);  // beyond one still sums to one
  EXPECT_NEAR(w[0], -0.5, test::kExact);
}

TEST(Weights, ExtrapolationLeavesTheOthers) {
  Eigen::VectorXd w = oneHot(3, 0);
  setWeight(w, 1, 1.5, WeightMode::kExtrapolate);
  EXPECT_DOUBLE_EQ(w[0], 1.0);
  EXPECT_DOUBLE_EQ(w[1], 1.5);
  EXPECT_DOUBLE_EQ(w.sum(), 2.5);
  normalize(w);
  EXPECT_NEAR(w.sum(), 1.0, test::kExact);
}

TEST(Weights, Presets) {
  EXPECT_EQ(oneHot(3, 1), (Eigen::Vector3d(0, 1, 0)));
  EXPECT_NEAR(meanWeights(5).sum(), 1.0, test::kExact);
  EXPECT_EQ(halfway(3, 0, 2), (Eigen::Vector3d(0.5, 0, 0.5)));
  EXPECT_EQ(halfway(2, 1, 1), (Eigen::Vector2d(0, 1)));
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(4);
  normalize(zero);
  EXPECT_EQ(zero, meanWeights(4));
}

TEST(Weights, ParsesScripts) {
  auto s = parseWeightScript("style=grabHighR:0.5, depositFloorR:0.5");
  ASSERT_TRUE(s) << s.error().what();
  EXPECT_EQ(s->mode, "style");
  ASSERT_EQ(s->values.size(), 2u);
  EXPECT_EQ(s->values[1].first, "depositFloorR");
  Eigen::VectorXd w;
  ASSERT_TRUE(applyWeightScript(*s, {"depositFloorR", "grabHighR", "other"}, w));
  EXPECT_EQ(w, (Eigen::Vector3d(0.5, 0.5, 0.0)));
}

TEST(Weights, ScriptErrorsSayWhatWasExpected) {
  EXPECT_FALSE(parseWeightScript("style"));
  auto bad = parseWeightScript("style=a:0.5,b:x");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("number"), std::string::npos);
  EXPECT_EQ(bad.error().column, 13);
  auto s = parseWeightScript("actor=zz:1");
  ASSERT_TRUE(s);
  Eigen::VectorXd w;
  Status st = applyWeightScript(*s, {"bd", "bk"}, w);
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message.find("zz"), std::string::npos);
}

}  // namespace
}  // namespace mm::app
