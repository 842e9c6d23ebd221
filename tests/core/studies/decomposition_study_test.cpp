#include "core/studies/decomposition_study.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/morph/detail/morph_model_data.h"
#include "core/morph/morph_decomposition.h"
#include "core/studies/blend_study.h"
#include "support/small_manifest.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm {
namespace {

class DecompositionStudyTest : public ::testing::Test {
 protected:
  void SetUp() override { MM_REQUIRE_DATA(); }
};

TEST_F(DecompositionStudyTest, EqualSizeEqualErrorAndBothRepresentations) {
  std::vector<DataSetStudy> studies;
  for (Representation rep : {Representation::kEuler, Representation::kQuaternion}) {
    auto model = buildMorphModel(test::rotateArmsManifest(rep));
    ASSERT_TRUE(model.ok()) << model.error().what();
    StudyOptions o;
    o.sizeFractions = {0.3, 0.05};
    o.targetDegrees = {1.0, 4.0};
    auto st = studyDecompositions(*model, o);
    ASSERT_TRUE(st.ok()) << st.error().what();
    EXPECT_EQ(st->cells, 4);
    EXPECT_EQ(st->rawNumbers, static_cast<long long>(st->frames) * 62 * 4);
    ASSERT_EQ(st->sizes.size(), 2u);
    for (const SizeRow& r : st->sizes) {
      EXPECT_LE(r.stored, r.budget);
      // HOOI starts from ST-HOSVD and never loses fit; all three at the same ranks.
      EXPECT_LE(r.method[2].relativeError, r.method[1].relativeError + test::kProjectedError);
      EXPECT_GT(r.method[0].errors.meanDegrees, 0.0);
      EXPECT_GE(r.method[2].hooiSweeps, 1);
      if (r.pcaComponents > 0) {
        EXPECT_LE(r.pcaStored, r.budget);
      }
    }
    // The smaller budget loses more.
    EXPECT_GT(st->sizes[1].method[0].errors.meanDegrees, st->sizes[0].method[0].errors.meanDegrees);
    ASSERT_EQ(st->targets.size(), 2u);
    for (int m = 0; m < 3; ++m) {
      for (const TargetRow& t : st->targets) {
        EXPECT_LE(t.reached[m], t.targetDegrees);
        EXPECT_GT(t.stored[m], 0);
      }
      EXPECT_LE(st->targets[1].stored[m], st->targets[0].stored[m]);  // a looser target needs no more numbers
    }
    for (const TargetRow& t : st->targets)
      if (t.pcaComponents > 0) {
        EXPECT_LE(t.pcaReached, t.targetDegrees);
      }
    studies.push_back(std::move(*st));
  }
  EXPECT_EQ(studies[0].cellsKey, studies[1].cellsKey);
  EXPECT_EQ(studies[0].rawNumbers, studies[1].rawNumbers);  // equal budgets for both representations
  EXPECT_GT(studies[1].tensorDofs, studies[0].tensorDofs);
  const std::string md = decompositionStudyMarkdown(studies);
  EXPECT_NE(md.find("### `test-rotate-arms` (euler)"), std::string::npos);
  EXPECT_NE(md.find("**Equal stored size**"), std::string::npos);
  EXPECT_NE(md.find("### Euler against quaternion"), std::string::npos);
  const std::string csv = decompositionStudyCsv(studies);
  EXPECT_EQ(csv.rfind("data_set,representation,table,", 0), 0u);
  EXPECT_GE(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * (2 * 3 + 2 * 3));
}

TEST_F(DecompositionStudyTest, BlendsBesideOriginals) {
  auto model = buildMorphModel(test::rotateArmsManifest(Representation::kQuaternion));
  ASSERT_TRUE(model.ok()) << model.error().what();
  auto st = studyBlends(*model, "lossless");
  ASSERT_TRUE(st.ok()) << st.error().what();
  // Originals, mean, 3 repetition blends (the style mode has one label), 3 actor blends.
  ASSERT_EQ(st->rows.size(), 8u);
  EXPECT_EQ(st->rows[0].blend, "originals");
  EXPECT_EQ(st->rows[0].clips, 4);
  EXPECT_EQ(st->rows[0].frames, 4 * model->frameCount());
  // Fast arm rotations, time-warped: the originals' largest jumps are the allowance for the blends.
  ASSERT_EQ(st->allowedJump.size(), static_cast<size_t>(model->skeleton().jointCount()));
  EXPECT_EQ(*std::max_element(st->allowedJump.begin(), st->allowedJump.end()), st->rows[0].maxJumpDegrees);
  EXPECT_GT(st->rows[0].maxJumpDegrees, 10.0);
  EXPECT_EQ(st->rows[1].blend, "mean");
  EXPECT_EQ(st->rows[2].blend, "halfway 1 / 2");
  EXPECT_EQ(st->rows[5].blend, "halfway actors bd / bk");
  EXPECT_EQ(st->rows[5].weights, "actor=bd:0.5,bk:0.5 style=rotateArms repetition=1");
  for (const BlendRow& r : st->rows) {
    EXPECT_GT(r.slide.samples, 0) << r.blend;
    EXPECT_GT(r.inheritedContactFrames, 0) << r.blend;
  }
  EXPECT_LT(st->rows[0].slide.meanCmPerS, test::kRealPlantedMeanCmPerS);
  EXPECT_EQ(st->rows[0].inheritedContactFrames, st->rows[0].contactFrames);
  ASSERT_EQ(st->cellContacts.size(), 4u);
  // A quaternion model's interpolations do not flip.
  for (size_t i = 1; i < 6; ++i)
    if (st->rows[i].blend.rfind("extrapolated", 0) != 0) {
      EXPECT_EQ(st->rows[i].flipFrames, 0) << st->rows[i].blend;
    }
  // The same blends from a truncated model are added under their own label.
  std::vector<int> ranks = model->fullRanks();
  ranks[0] = 5;
  ranks[1] = 8;
  ASSERT_TRUE(applyDecomposition(*model, ranks, {DecompositionMethod::kHooi, {}}).ok());
  ASSERT_TRUE(addBlendRows(*st, *model, "hooi small").ok());
  EXPECT_EQ(st->rows.size(), 15u);
  EXPECT_EQ(st->rows.back().model, "hooi small");
  const std::string md = blendStudyMarkdown({*st});
  EXPECT_NE(md.find("| aligned clips | originals | "), std::string::npos);
  EXPECT_NE(md.find("| hooi small | mean |"), std::string::npos);
  const std::string csv = blendStudyCsv({*st});
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 16);
}

}  // namespace
}  // namespace mm
