#include "core/preprocess/preprocess.h"

#include <gtest/gtest.h>

#include "core/motion/kinematics.h"
#include "support/synthetic_clip.h"
#include "support/tolerances.h"

namespace mm {
namespace {

TEST(Preprocess, ChainEqualsTheStepsOneByOne) {
  const Skeleton s = test::syntheticSkeleton();
  const Motion m = test::syntheticMotion(s, 361);
  PreprocessOptions o;
  const Motion chain = preprocess(s, m, o).value();
  EXPECT_EQ(chain.frameCount(), 91);
  EXPECT_EQ(chain.fps, 30.0);
  const Motion a = filterLeeShin(s, m, o.filterOptions).value();
  const Motion b = normalizeRootAndFacing(s, a, o.normalizeOptions).value();
  const Motion c = resample(s, b, o.fps).value();
  EXPECT_LT(test::maxPositionError(s, chain, c), test::kEulerPoseMetres);
}

TEST(Preprocess, NothingChosenKeepsTheClip) {
  const Skeleton s = test::syntheticSkeleton();
  const Motion m = test::syntheticMotion(s, 50);
  PreprocessOptions o;
  o.filter = o.normalize = o.resample = false;
  const Motion out = preprocess(s, m, o).value();
  EXPECT_LT((out.values - m.values).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Preprocess, BadOptionsAreErrors) {
  const Skeleton s = test::syntheticSkeleton();
  const Motion m = test::syntheticMotion(s, 50);
  PreprocessOptions o;
  o.filterOptions.width = 4;
  EXPECT_FALSE(preprocess(s, m, o).ok());
  o = {};
  o.fps = 0.0;
  EXPECT_FALSE(preprocess(s, m, o).ok());
}

}  // namespace
}  // namespace mm
