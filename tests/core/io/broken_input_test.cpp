// The broken-input corpus (tests/data/broken/): every file gives an Error naming the file, line and column and
// what was expected; nothing crashes. AMC files are read with tests/data/small.asf.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/io/amc.h"
#include "core/io/asf.h"
#include "core/io/clip_io.h"
#include "core/io/skeleton_builder.h"
#include "support/test_data.h"

namespace mm {
namespace {

struct BrokenCase {
  const char* file;
  int line;  // expected line (column checked to be > 0)
  const char* phrase;
};

const BrokenCase kCases[] = {
    {"bad_angle_unit.asf", 7, "expected deg or rad"},
    {"bad_axis_order.asf", 39, "expected a permutation of XYZ"},
    {"bad_dof.asf", 31, "bad dof 'rw'"},
    {"binary_garbage.amc", 1, "before the first frame number"},
    {"binary_garbage.asf", 1, "outside any section"},
    {"blank_lines.asf", 1, "empty file"},
    {"bone_before_frame.amc", 4, "before the first frame number"},
    {"cyclic_hierarchy.asf", 46, "cyclic hierarchy: lfemur <- ltibia <- lfemur"},
    {"double_sign.amc", 7, "'+-40' is not a number"},
    {"frame_number_overflow.amc", 9, "'99999999999' is not a frame number"},
    {"duplicate_bone.asf", 36, "duplicate bone 'LFemur' (first defined on line 16)"},
    {"duplicate_frame_line.amc", 13, "appears twice in frame 2"},
    {"empty.amc", 1, "no frames"},
    {"empty.asf", 1, "empty file"},
    {"frames_out_of_order.amc", 9, "frame number 3 out of order; expected 2"},
    {"header_only.amc", 3, "no frames"},
    {"inf_value.amc", 5, "'inf' is not a finite number"},
    {"limits_count_mismatch.asf", 21, "2 limit pairs for 3 dofs"},
    {"missing_bone.amc", 12, "no line for bone 'ltibia'"},
    {"missing_hierarchy.asf", 41, "no :hierarchy section"},
    {"nan_in_asf.asf", 29, "'nan' is not a finite number"},
    {"nan_value.amc", 11, "'nan' is not a finite number"},
    {"not_a_number.amc", 7, "'4O.5' has trailing characters"},
    {"out_of_range_value.amc", 13, "out of the range of a double"},
    {"root_as_child.asf", 46, "root listed as the child of 'ltibia'"},
    {"truncated_frame.amc", 16, "has 2 values; expected 3 values (rx ry rz) (the file ends here: truncated?)"},
    {"two_parents.asf", 46, "bone 'ltibia' already has a parent (line 45)"},
    {"unknown_bone.amc", 13, "unknown bone 'upperback'"},
    {"unknown_bone_in_hierarchy.asf", 45, "unknown bone 'lthumb' in the hierarchy"},
    {"unreachable_bone.asf", 27, "'ltibia' is not reachable from root"},
    {"unterminated_bone.asf", 41, "inside the bone block that begins on line 34; expected 'end'"},
    {"wrong_value_count.amc", 12, "bone 'ltibia' has 2 values; expected 1 value (rx)"},
};

Error loadBroken(const std::string& name) {
  const std::filesystem::path path = test::fixture("broken/" + name);
  Result<Clip> c =
      lowerExtension(path) == ".asf" ? loadAnyClip(path, std::nullopt) : loadAsfAmc(test::fixture("small.asf"), path);
  EXPECT_FALSE(c.ok()) << name << " loaded without error";
  return c.ok() ? Error{} : c.error();
}

TEST(BrokenInput, SmallFixturesLoad) {
  Result<Clip> c = loadAsfAmc(test::fixture("small.asf"), test::fixture("small.amc"));
  ASSERT_TRUE(c.ok()) << c.error().what();
  EXPECT_EQ(c->motion.frameCount(), 3);
}

TEST(BrokenInput, EveryFileNamesFileLineColumnAndWhatWasExpected) {
  for (const BrokenCase& c : kCases) {
    const Error e = loadBroken(c.file);
    EXPECT_NE(e.file.find(c.file), std::string::npos) << e.what();
    EXPECT_EQ(e.line, c.line) << e.what();
    EXPECT_GT(e.column, 0) << e.what();
    EXPECT_NE(e.message.find(c.phrase), std::string::npos) << e.what() << "\n  expected phrase: " << c.phrase;
    EXPECT_NE(e.message.find("expected"), std::string::npos) << e.what();
  }
}

TEST(BrokenInput, TheTableCoversEveryFile) {
  std::set<std::string> listed;
  for (const BrokenCase& c : kCases) listed.insert(c.file);
  for (const auto& entry : std::filesystem::directory_iterator(test::fixture("broken"))) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("bvh_", 0) == 0) continue;  // the BVH cases have their own table (bvh_broken_test.cpp)
    EXPECT_TRUE(listed.count(name)) << name << " is in tests/data/broken but not in kCases";
    loadBroken(name);  // must fail cleanly
  }
}

// Lines of many megabytes, made here rather than stored.
constexpr size_t kHugeLine = 24u << 20;  // 24 MiB

Error amcError(const std::string& text) {
  Result<Skeleton> s = loadAsf(test::fixture("small.asf"));
  EXPECT_TRUE(s.ok());
  Result<RawAmc> raw = parseAmc(text, "huge.amc");
  if (!raw) return raw.error();
  Result<Motion> m = buildMotion(*raw, *s);
  EXPECT_FALSE(m.ok());
  return m.ok() ? Error{} : m.error();
}

TEST(BrokenInput, HugeBoneName) {
  const Error e = amcError("1\n" + std::string(kHugeLine, 'x') + " 1 2 3\n");
  EXPECT_EQ(e.line, 2);
  EXPECT_EQ(e.column, 1);
  EXPECT_NE(e.message.find("unknown bone 'xxxx"), std::string::npos);
  EXPECT_LT(e.message.size(), 300u);  // the name is cut in the message
}

TEST(BrokenInput, HugeValueList) {
  std::string line = "root";
  line.reserve(kHugeLine + 16);
  size_t count = 0;
  for (; line.size() < kHugeLine; ++count) line += " 1.5";
  const Error e = amcError("1\n" + line + "\n");
  EXPECT_EQ(e.line, 2);
  EXPECT_NE(e.message.find("bone 'root' has " + std::to_string(count) + " values; expected 6"), std::string::npos)
      << e.what();
}

TEST(BrokenInput, HugeNumber) {
  const Error e = amcError("1\nroot 1 2 " + std::string(kHugeLine, '7') + " 4 5 6\n");
  EXPECT_EQ(e.line, 2);
  EXPECT_EQ(e.column, 10);
  EXPECT_NE(e.message.find("out of the range"), std::string::npos) << e.what();
}

TEST(BrokenInput, HugeAsfLineWithoutNewline) {
  Result<RawAsf> r = parseAsf(":version 1.10\n:name " + std::string(kHugeLine, 'n'), "huge.asf");
  ASSERT_TRUE(r.ok());
  Result<Skeleton> s = buildSkeleton(*r);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().line, 2);
  EXPECT_NE(s.error().message.find("no :hierarchy"), std::string::npos);
}

}  // namespace
}  // namespace mm
