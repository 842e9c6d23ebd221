// Inputs that ask for more than the machine can hold are refused, naming the limit, before memory is spent:
// an AMC clip past kMaxAmcFrames (or whose frame numbers jump to a billion), a BVH declaring a billion frames, a
// model file whose sizes exceed its length. (Manifest cells: tests/app/manifest_limits_test.cpp.)
#include <gtest/gtest.h>

#include <string>

#include "core/base/file_io.h"
#include "core/io/amc.h"
#include "core/io/asf.h"
#include "core/io/bvh.h"
#include "core/io/clip_io.h"
#include "core/tensor/tucker_file.h"
#include "support/tensor_testing.h"
#include "support/test_data.h"

namespace mm {
namespace {

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(Limits, AmcFrameNumberJumpingToABillionIsRefused) {
  Result<Skeleton> s = loadAsf(test::fixture("small.asf"));
  ASSERT_TRUE(s.ok());
  const std::string text =
      ":DEGREES\n1\nroot 0 0 0 0 0 0\nlfemur 0 0 0\nltibia 0\nlowerback 0 0 0\n"
      "1000000000\nroot 0 0 0 0 0 0\nlfemur 0 0 0\nltibia 0\nlowerback 0 0 0\n";
  Result<Motion> m = readAmc(text, "jump.amc", *s);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().line, 7);
  EXPECT_TRUE(contains(m.error().message, "frame number 1000000000 out of order; expected 2")) << m.error().what();
}

TEST(Limits, AmcFramesPastTheLimitAreRefusedWithTheLimit) {
  Result<Skeleton> s = loadAsf(test::fixture("small.asf"));
  ASSERT_TRUE(s.ok());
  // Frames without values are cheap to write: the limit applies before any row is stored for them.
  std::string text = ":DEGREES\n";
  for (int f = 1; f <= 5; ++f) text += std::to_string(f) + "\n";
  Result<RawAmc> raw = parseAmc(text, "many.amc", 4);
  ASSERT_FALSE(raw.ok());
  EXPECT_EQ(raw.error().line, 6);
  EXPECT_TRUE(contains(raw.error().message, "the limit is 4 frames per clip")) << raw.error().what();
  EXPECT_TRUE(contains(readAmc(text, "many.amc", *s, 120.0, "", 4).error().message, "the limit is 4 frames"));
  // The default limit is what the header promises.
  EXPECT_EQ(kMaxAmcFrames, 10'000'000);
}

TEST(Limits, BvhDeclaringABillionFramesIsRefusedBeforeAllocating) {
  const std::string text =
      "HIERARCHY\nROOT hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n"
      "  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: 1000000000\nFrame Time: 0.01\n0 0 0\n";
  Result<Clip> c = parseBvh(text, "billion.bvh");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().line, 12);
  EXPECT_TRUE(contains(c.error().message, "0 to 100000000")) << c.error().what();
}

StoredModel tinyModel() {
  HosvdOptions o;
  o.ranks = {2, 2, 1};
  StoredModel s;
  s.model = *computeHosvd(test::randomTensor({3, 2, 2}, 7), o);
  s.modes = {
      {"frame", ModeKind::Technical, {}}, {"dof", ModeKind::Technical, {}}, {"actor", ModeKind::Natural, {"a", "b"}}};
  return s;
}

void setU64(std::string& bytes, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xffu);
}

TEST(Limits, ModelFileSizesBeyondItsLengthAreRefused) {
  const std::string good = *encodeModelFile(tinyModel());
  ASSERT_TRUE(decodeModelFile(good, "good.mmm").ok());
  // The header announces more payload than the file has.
  std::string bad = good;
  setU64(bad, 16, std::uint64_t{1} << 40);
  Result<StoredModel> r = decodeModelFile(bad, "long.mmm");
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(contains(r.error().what(), "long.mmm")) << r.error().what();
  EXPECT_TRUE(contains(r.error().message, "payload bytes but the file has")) << r.error().what();
  // A mode of 2^40 x 1 entries behind a valid checksum: refused as larger than the file, nothing allocated.
  bad = good;
  setU64(bad, 44, std::uint64_t{1} << 40);  // mode 0 size (payload: u32 order, f64 norm, then u64 size)
  setU64(bad, 52, 1);
  setU64(bad, 24, fnv1a64(std::string_view(bad).substr(32)));
  r = decodeModelFile(bad, "huge.mmm");
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(contains(r.error().message, "larger than the file")) << r.error().what();
}

}  // namespace
}  // namespace mm
