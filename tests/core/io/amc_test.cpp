#include "core/io/amc.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/io/asf.h"
#include "core/io/skeleton_builder.h"
#include "support/tolerances.h"

namespace mm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// root (6 dofs), a (rx rz), b (tx l), c (no dofs). length 1: one unit = one inch.
const char* kAsf =
    ":units\n length 1\n angle deg\n"
    ":root\n order TX TY TZ RX RY RZ\n axis XYZ\n position 0 0 0\n orientation 0 0 0\n"
    ":bonedata\n"
    " begin\n id 1\n name a\n direction 0 1 0\n length 1\n axis 0 0 0 XYZ\n dof rx rz\n end\n"
    " begin\n id 2\n name b\n direction 0 1 0\n length 1\n axis 0 0 0 XYZ\n dof tx l\n end\n"
    " begin\n id 3\n name c\n direction 0 1 0\n length 1\n axis 0 0 0 XYZ\n end\n"
    ":hierarchy\n begin\n root a\n a b\n b c\n end\n";

Skeleton skeleton() {
  Result<RawAsf> raw = parseAsf(kAsf, "s.asf");
  EXPECT_TRUE(raw.ok());
  Result<Skeleton> s = buildSkeleton(*raw);
  EXPECT_TRUE(s.ok()) << s.error().what();
  return *s;
}

Result<Motion> load(const std::string& text) {
  Result<RawAmc> raw = parseAmc(text, "m.amc");
  if (!raw) return raw.error();
  return buildMotion(*raw, skeleton(), 60.0);
}

Error loadError(const std::string& text) {
  Result<Motion> m = load(text);
  EXPECT_FALSE(m.ok()) << "expected an error for:\n" << text;
  return m.ok() ? Error{} : m.error();
}

const char* kTwoFrames =
    "#!OML:ASF F\xfcr Bonn\n:FULLY-SPECIFIED\n:DEGREES\n"
    "1\nroot 1 2 3 10 20 30\na 45 -90\nb 2 0.5\n"
    "# a comment between frames\n"
    "2\nB 4 1\nroot 0 0 0 0 0 0\nA 1e1 +5\n";

TEST(AmcParse, FramesInAnyOrderWithUnits) {
  Result<Motion> m = load(kTwoFrames);
  ASSERT_TRUE(m.ok()) << m.error().what();
  ASSERT_EQ(m->frameCount(), 2);
  EXPECT_DOUBLE_EQ(m->fps, 60.0);
  const double inch = 0.0254;
  EXPECT_NEAR(m->values(0, 0), 1 * inch, test::kExact);  // root TX in metres
  EXPECT_NEAR(m->values(0, 5), 30 * kDeg, test::kExact);
  EXPECT_NEAR(m->values(0, 6), 45 * kDeg, test::kExact);
  EXPECT_NEAR(m->values(0, 7), -90 * kDeg, test::kExact);
  EXPECT_NEAR(m->values(0, 8), 2 * inch, test::kExact);    // b tx
  EXPECT_NEAR(m->values(0, 9), 0.5 * inch, test::kExact);  // b l
  EXPECT_NEAR(m->values(1, 6), 10 * kDeg, test::kExact);   // bone lines in another order, names in upper case
  EXPECT_NEAR(m->values(1, 8), 4 * inch, test::kExact);
}

TEST(AmcParse, RadiansAndCrlf) {
  const std::string text = ":RADIANS\r\n1\r\nroot 0 0 0 1 2 3\r\na 0.5 0.25\r\nb 0 0\r\n";
  Result<Motion> m = load(text);
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_DOUBLE_EQ(m->values(0, 3), 1.0);
  EXPECT_DOUBLE_EQ(m->values(0, 7), 0.25);
}

TEST(AmcParse, Errors) {
  struct Case {
    const char* text;
    int line, column;
    const char* phrase;
  };
  const Case cases[] = {
      {"", 1, 1, "no frames"},
      {":DEGREES\n", 1, 1, "no frames"},
      {"root 1 2 3 4 5 6\n", 1, 1, "before the first frame number"},
      {"1\nroot 1 2 3 4 5 6\nzz 1\na 1 2\nb 1 2\n", 3, 1, "unknown bone 'zz'"},
      {"1\nroot 1 2 3 4 5 6\na 1\nb 1 2\n", 3, 1, "bone 'a' has 1 value; expected 2 values (rx rz)"},
      {"1\nroot 1 2 3 4 5 6\na 1 2\nb 1 2\nc 1\n", 5, 1, "bone 'c' has 1 value; expected 0 values"},
      {"1\nroot 1 2 3 4 5 6\na 1 nan\nb 1 2\n", 3, 5, "not a finite number"},
      {"1\nroot 1 2 3 4 5 inf\na 1 2\nb 1 2\n", 2, 16, "not a finite number"},
      {"1\nroot 1 2 3 4 5 1e400\na 1 2\nb 1 2\n", 2, 16, "out of the range"},
      {"1\nroot 1 2 3 4 5 6\na 1 2\n", 3, 1, "last frame 1 (from line 1) has no line for bone 'b' (truncated file?)"},
      {"1\nroot 1 2 3 4 5 6\na 1 2\nb 1 2\n2\nroot 1 2 3 4 5 6\nb 1 2\na 1 2\nb 1 2\n", 9, 1,
       "appears twice in frame 2"},
      {"1\nroot 1 2 3 4 5 6\na 1 2\nb 1 2\n3\nroot 1 2 3 4 5 6\na 1 2\nb 1 2\n", 5, 1,
       "frame number 3 out of order; expected 2"},
      {"1\nroot 1 2 3 4 5 6\na 1 2\n2\nroot 1 2 3 4 5 6\na 1 2\nb 1 2\n", 3, 1,
       "frame 1 (from line 1) has no line for bone 'b'"},
      {"1 2\n", 1, 3, "expected the number alone"},
      {"99999999999\n", 1, 1, "not a frame number"},
  };
  for (const Case& c : cases) {
    const Error e = loadError(c.text);
    EXPECT_EQ(e.file, "m.amc");
    EXPECT_EQ(e.line, c.line) << e.what();
    EXPECT_EQ(e.column, c.column) << e.what();
    EXPECT_NE(e.message.find(c.phrase), std::string::npos) << e.what() << "\n  expected phrase: " << c.phrase;
  }
}

TEST(AmcWrite, RoundTripsWithTranslationAndLengthDofs) {
  Result<Motion> m = load(kTwoFrames);
  ASSERT_TRUE(m.ok());
  const Skeleton s = skeleton();
  ASSERT_TRUE(checkMotion(s, *m).ok());
  const std::string text = writeAmc(s, *m);
  EXPECT_NE(text.find(":DEGREES"), std::string::npos);
  EXPECT_EQ(text.find(" c "), std::string::npos);  // no line for a bone without dofs
  Result<Motion> back = load(text);
  ASSERT_TRUE(back.ok()) << back.error().what();
  EXPECT_LT((back->values - m->values).cwiseAbs().maxCoeff(), test::kRoundTripDegrees * kDeg);
}

TEST(AmcWrite, CheckMotionRefusesNonFiniteAndWrongWidth) {
  const Skeleton s = skeleton();
  Motion m;
  m.values = RowMatrix::Zero(2, s.dofCount());
  EXPECT_TRUE(checkMotion(s, m).ok());
  m.values(1, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(checkMotion(s, m).ok());
  m.values = RowMatrix::Zero(2, 3);
  EXPECT_FALSE(checkMotion(s, m).ok());
}

}  // namespace
}  // namespace mm
