#include "core/align/feature_set.h"

#include <gtest/gtest.h>

namespace mm {
namespace {

TEST(FeatureSet, ParsesNamesAndWeights) {
  Result<FeatureSet> s = parseFeatureSet("com_acc,feet_acc:2, hands_acc:0.5");
  ASSERT_TRUE(s.ok()) << s.error().what();
  ASSERT_EQ(s->features.size(), 3u);
  EXPECT_EQ(s->features[0].name, "com_acc");
  EXPECT_EQ(s->features[0].weight, 1.0);
  EXPECT_EQ(s->features[1].name, "feet_acc");
  EXPECT_EQ(s->features[1].weight, 2.0);
  EXPECT_EQ(s->features[2].name, "hands_acc");
  EXPECT_EQ(s->features[2].weight, 0.5);
  EXPECT_EQ(formatFeatureSet(*s), "com_acc,feet_acc:2,hands_acc:0.5");
}

TEST(FeatureSet, ErrorsNameTheColumn) {
  Result<FeatureSet> s = parseFeatureSet("com_acc,elbows", "--features");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().column, 9);
  EXPECT_NE(s.error().what().find("unknown feature 'elbows'"), std::string::npos) << s.error().what();
  EXPECT_NE(s.error().what().find("--features"), std::string::npos);
  EXPECT_FALSE(parseFeatureSet("feet_acc:x").ok());
  EXPECT_FALSE(parseFeatureSet("feet_acc:-1").ok());
  EXPECT_FALSE(parseFeatureSet("feet_acc:").ok());
  EXPECT_FALSE(parseFeatureSet("").ok());
  EXPECT_FALSE(parseFeatureSet("feet_acc,,hands_acc").ok());
  EXPECT_FALSE(parseFeatureSet("feet_acc,feet_acc").ok());
}

TEST(FeatureSet, ExtractorReportsMissingFeatures) {
  FeatureExtractor ex;
  Skeleton sk;
  Motion m;
  m.name = "clip";
  Result<std::vector<FeatureBlock>> r = ex.extract(*parseFeatureSet("feet_acc"), sk, m);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("not available"), std::string::npos);
  ex.registerFeature("feet_acc", [](const Skeleton&, const Motion&) -> Result<RowMatrix> { return RowMatrix(3, 2); });
  r = ex.extract(*parseFeatureSet("feet_acc"), sk, m);
  ASSERT_FALSE(r.ok());  // 3 rows for a clip of 0 frames
  EXPECT_NE(r.error().message.find("rows"), std::string::npos);
}

}  // namespace
}  // namespace mm
