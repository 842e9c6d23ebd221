// Every broken BVH file under tests/data/broken/ gives an Error naming the file, the line and column, and what was
// expected; nothing crashes. Also inputs made by the test: a line of many megabytes, very deep nesting.
#include <gtest/gtest.h>

#include <string>

#include "core/io/bvh.h"
#include "support/test_data.h"

namespace mm {
namespace {

struct BrokenCase {
  const char* file;
  int line;
  const char* expected;  // part of the message: what was expected
};

class BvhBroken : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BvhBroken, ErrorNamesFileLineColumnAndWhatWasExpected) {
  const BrokenCase& c = GetParam();
  const auto path = test::fixture(std::string("broken/") + c.file);
  auto clip = loadBvh(path);
  ASSERT_FALSE(clip) << c.file << " was accepted";
  const Error& e = clip.error();
  EXPECT_EQ(e.file, path.string());
  EXPECT_EQ(e.line, c.line) << e.what();
  EXPECT_GT(e.column, 0) << e.what();
  EXPECT_NE(e.message.find(c.expected), std::string::npos) << e.what();
  const std::string prefix = path.string() + ":" + std::to_string(c.line) + ":" + std::to_string(e.column) + ": ";
  EXPECT_EQ(e.what().rfind(prefix, 0), 0u) << e.what();
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, BvhBroken,
    ::testing::Values(BrokenCase{"bvh_empty.bvh", 1, "expected 'HIERARCHY'"},
                      BrokenCase{"bvh_binary_garbage.bvh", 1, "expected 'HIERARCHY'"},
                      BrokenCase{"bvh_truncated.bvh", 21, "frame 3 has 4 values, expected 9"},
                      BrokenCase{"bvh_wrong_channel_count.bvh", 10, "expected a channel name"},
                      BrokenCase{"bvh_value_count.bvh", 20, "frame 2 has 8 values, expected 9"},
                      BrokenCase{"bvh_too_many_values.bvh", 21, "frame 3 has more than 9 values"},
                      BrokenCase{"bvh_nan.bvh", 20, "expected a finite number"},
                      BrokenCase{"bvh_inf.bvh", 21, "expected a finite number"},
                      BrokenCase{"bvh_missing_brace.bvh", 15, "is still open: expected '}'"},
                      BrokenCase{"bvh_frames_mismatch.bvh", 22,
                                 "file ends after 3 frames; 'Frames:' on line 17 declares 5"},
                      BrokenCase{"bvh_extra_frames.bvh", 22, "unexpected data after the 3 frames"},
                      BrokenCase{"bvh_duplicate_joint.bvh", 6, "duplicate joint name 'hips'"},
                      BrokenCase{"bvh_bad_channel.bvh", 9, "expected a channel name"},
                      BrokenCase{"bvh_bad_frame_time.bvh", 18, "expected a positive frame time"},
                      BrokenCase{"bvh_no_motion.bvh", 16, "expected 'MOTION'"},
                      BrokenCase{"bvh_no_channels_frames.bvh", 11, "has no channels, so its 5000000"},
                      BrokenCase{"bvh_end_site_joint.bvh", 13, "expected OFFSET or '}' in End Site of 'knee'"}),
    [](const ::testing::TestParamInfo<BrokenCase>& info) {
      std::string n = info.param.file;
      return n.substr(0, n.find('.'));
    });

constexpr const char* kHead =
    "HIERARCHY\nROOT a\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n}\n"
    "MOTION\nFrames: 1\nFrame Time: 0.01\n";

TEST(BvhBrokenMade, ALineOfManyMegabytesIsAnErrorWithItsLine) {
  std::string text = kHead;
  text.reserve(text.size() + (8u << 20));
  while (text.size() < (8u << 20)) text += "1.5 ";
  text += '\n';
  auto clip = parseBvh(text, "huge.bvh");
  ASSERT_FALSE(clip);
  EXPECT_EQ(clip.error().line, 10);
  EXPECT_NE(clip.error().message.find("more than 3 values"), std::string::npos) << clip.error().what();
}

TEST(BvhBrokenMade, DeepNestingIsRefusedWithoutRecursion) {
  std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\n";
  for (int i = 1; i < 20000; ++i) text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  auto clip = parseBvh(text, "deep.bvh");
  ASSERT_FALSE(clip);
  EXPECT_NE(clip.error().message.find("more than 10000 joints"), std::string::npos) << clip.error().what();
}

TEST(BvhBrokenMade, HugeDeclaredFrameCountDoesNotAllocate) {
  std::string text = kHead;
  text.replace(text.find("Frames: 1"), 9, "Frames: 99999999");
  text += "1 2 3\n";
  auto clip = parseBvh(text, "claims.bvh");
  ASSERT_FALSE(clip);
  EXPECT_NE(clip.error().message.find("file ends after 1 frames"), std::string::npos) << clip.error().what();
}

TEST(BvhBrokenMade, SecondOffsetAndUnknownKeyword) {
  std::string text = kHead;
  text.insert(text.find("  CHANNELS"), "  OFFSET 1 1 1\n");
  auto clip = parseBvh(text, "two.bvh");
  ASSERT_FALSE(clip);
  EXPECT_EQ(clip.error().line, 5);
  text = kHead;
  text.insert(text.find("  CHANNELS"), "  SCALE 2\n");
  clip = parseBvh(text, "kw.bvh");
  ASSERT_FALSE(clip);
  EXPECT_EQ(clip.error().line, 5);
  EXPECT_NE(clip.error().message.find("found 'SCALE'"), std::string::npos) << clip.error().what();
}

}  // namespace
}  // namespace mm
