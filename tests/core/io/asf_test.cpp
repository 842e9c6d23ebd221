#include "core/io/asf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/io/skeleton_builder.h"
#include "core/motion/kinematics.h"
#include "support/tolerances.h"

namespace mm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kInch = 0.0254;

// A small ASF with every field: units, documentation, an unknown section, root, three bones, hierarchy.
const char* kSmall =
    "# comment\n"
    ":version 1.10\n"
    ":name Test Skel\n"
    ":units\n"
    "  mass 1.0\n"
    "  length 0.45\n"
    "  angle deg\n"
    ":documentation\n"
    "  anything: here (is ignored\n"
    ":namespace FOO\n"
    "  whatever 1 2 3\n"
    ":root\n"
    "  order TX TY TZ RX RY RZ\n"
    "  axis XYZ\n"
    "  position 1 2 3\n"
    "  orientation 0 90 0\n"
    ":bonedata\n"
    "  begin\n"
    "    id 1\n"
    "    name Upper\n"
    "    direction 0 -1 0\n"
    "    length 9\n"
    "    axis 0 0 90 XYZ\n"
    "    dof rx ry rz\n"
    "    limits (-160.0 20.0)\n"
    "           (-70.0 70.0)\n"
    "           (-60, 70)\n"
    "  end\n"
    "  begin\n"
    "    id 2\n"
    "    name lower\n"
    "    direction 0 0 2\n"
    "    length 4.5\n"
    "    axis 10 20 30 ZYX\n"
    "    dof tx l\n"
    "    limits (-inf inf) (0 1)\n"
    "  end\n"
    "  begin\n"
    "    id 3\n"
    "    name fixed\n"
    "    direction 1 0 0\n"
    "    length 0\n"
    "    axis 0 0 0 XYZ\n"
    "  end\n"
    ":hierarchy\n"
    "  begin\n"
    "    ROOT upper fixed\n"
    "    UPPER LOWER\n"
    "  end\n";

RawAsf parseOk(const std::string& text) {
  Result<RawAsf> r = parseAsf(text, "t.asf");
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().what());
  return r.ok() ? r.value() : RawAsf{};
}

Error parseOrBuildError(const std::string& text) {
  Result<RawAsf> r = parseAsf(text, "t.asf");
  if (!r) return r.error();
  Result<Skeleton> s = buildSkeleton(*r);
  EXPECT_FALSE(s.ok()) << "expected an error";
  return s.ok() ? Error{} : s.error();
}

void expectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol) {
  EXPECT_NEAR((a - b).norm(), 0.0, tol) << "got " << a.transpose() << " expected " << b.transpose();
}

TEST(AsfParse, ReadsEveryField) {
  const RawAsf a = parseOk(kSmall);
  EXPECT_EQ(a.version, "1.10");
  EXPECT_EQ(a.name, "Test Skel");
  EXPECT_DOUBLE_EQ(a.mass, 1.0);
  EXPECT_DOUBLE_EQ(a.length, 0.45);
  EXPECT_TRUE(a.degrees);
  ASSERT_EQ(a.rootOrder.size(), 6u);
  EXPECT_EQ(a.rootOrder[0], Channel::kTx);
  EXPECT_EQ(a.rootOrder[5], Channel::kRz);
  expectNear(a.rootPosition, {1, 2, 3}, test::kExact);
  expectNear(a.rootOrientation, {0, 90, 0}, test::kExact);
  ASSERT_EQ(a.bones.size(), 3u);
  const RawAsfBone& u = a.bones[0];
  EXPECT_EQ(u.id, 1);
  EXPECT_EQ(u.name, "Upper");
  EXPECT_DOUBLE_EQ(u.length, 9.0);
  EXPECT_EQ(u.axisOrder, "XYZ");
  ASSERT_EQ(u.limits.size(), 3u);
  EXPECT_DOUBLE_EQ(u.limits[2].first, -60.0);
  EXPECT_DOUBLE_EQ(u.limits[2].second, 70.0);
  const RawAsfBone& l = a.bones[1];
  ASSERT_EQ(l.dofs.size(), 2u);
  EXPECT_EQ(l.dofs[0], Channel::kTx);
  EXPECT_EQ(l.dofs[1], Channel::kL);
  EXPECT_TRUE(std::isinf(l.limits[0].first) && l.limits[0].first < 0);
  EXPECT_EQ(l.axisOrder, "ZYX");
  EXPECT_TRUE(a.bones[2].dofs.empty());
  ASSERT_EQ(a.hierarchy.size(), 2u);
  EXPECT_EQ(a.hierarchy[0].children.size(), 2u);
  EXPECT_TRUE(a.validate().ok());
}

TEST(AsfBuild, JointsOffsetsAxesAndUnits) {
  Result<Skeleton> r = buildSkeleton(parseOk(kSmall));
  ASSERT_TRUE(r.ok()) << r.error().what();
  const Skeleton& s = *r;
  const double m = (1.0 / 0.45) * kInch;
  EXPECT_NEAR(s.lengthToMetres, 0.056444, 1e-6);
  ASSERT_EQ(s.jointCount(), 4);
  EXPECT_EQ(s.joints[0].name, "root");
  EXPECT_EQ(s.joints[1].name, "Upper");  // depth-first: upper, its child lower, then fixed
  EXPECT_EQ(s.joints[2].name, "lower");
  EXPECT_EQ(s.joints[3].name, "fixed");
  EXPECT_EQ(s.joints[2].parent, 1);
  EXPECT_EQ(s.joints[3].parent, 0);
  // Children of the root sit at the root position; others at the parent's tip.
  expectNear(s.joints[1].offset, Eigen::Vector3d(1, 2, 3) * m, test::kExact);
  expectNear(s.joints[3].offset, Eigen::Vector3d(1, 2, 3) * m, test::kExact);
  expectNear(s.joints[2].offset, Eigen::Vector3d(0, -9, 0) * m, test::kExact);
  expectNear(s.joints[1].tip, Eigen::Vector3d(0, -9, 0) * m, test::kExact);
  expectNear(s.joints[2].tip, Eigen::Vector3d(0, 0, 4.5) * m, test::kExact);  // direction normalised
  // axis 0 0 90 XYZ: C = Rz(90); axis 10 20 30 ZYX: C = Rx(10) * Ry(20) * Rz(30).
  EXPECT_TRUE(s.joints[1].axis.isApprox(axisRotation(2, 90 * kDeg), test::kExact));
  const Eigen::Matrix3d zyx = axisRotation(0, 10 * kDeg) * axisRotation(1, 20 * kDeg) * axisRotation(2, 30 * kDeg);
  EXPECT_TRUE(s.joints[2].axis.isApprox(zyx, test::kExact));
  EXPECT_TRUE(s.joints[0].rest.isApprox(axisRotation(1, 90 * kDeg), test::kExact));
  // Channels in dof order, limits in radians and metres.
  EXPECT_EQ(s.joints[1].firstDof, 6);
  EXPECT_EQ(s.joints[2].firstDof, 9);
  EXPECT_EQ(s.dofCount(), 11);
  EXPECT_NEAR(s.joints[1].limits[0].first, -160 * kDeg, test::kExact);
  EXPECT_NEAR(s.joints[2].limits[1].second, 1 * m, test::kExact);
  EXPECT_EQ(s.findJoint("UPPER"), 1);
}

TEST(AsfParse, CrlfAndLatin1AndRadians) {
  std::string t = kSmall;
  std::string crlf;
  for (char c : t) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  crlf.replace(crlf.find("angle deg"), 9, "angle rad");
  crlf.insert(0, "# F\xfcr Bonn \xe9\r\n");
  const RawAsf a = parseOk(crlf);
  EXPECT_FALSE(a.degrees);
  EXPECT_EQ(a.name, "Test Skel");  // no trailing '\r'
  Result<Skeleton> s = buildSkeleton(a);
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(s->joints[0].rest.isApprox(axisRotation(1, 90.0), test::kExact));  // 90 radians
  EXPECT_FALSE(s->sourceAnglesInDegrees);
}

TEST(AsfParse, BadDofIsAnError) {
  std::string t = kSmall;
  t.replace(t.find("dof rx ry rz"), 12, "dof rx qq rz");
  const Error e = parseOrBuildError(t);
  EXPECT_EQ(e.line, 24);
  EXPECT_EQ(e.column, 12);
  EXPECT_NE(e.message.find("bad dof 'qq'"), std::string::npos) << e.what();
}

TEST(AsfParse, LimitsCountMustMatchDofs) {
  std::string t = kSmall;
  t.erase(t.find("           (-60, 70)\n"), 21);
  const Error e = parseOrBuildError(t);
  EXPECT_EQ(e.line, 25);
  EXPECT_NE(e.message.find("2 limit pairs for 3 dofs"), std::string::npos) << e.what();
}

TEST(AsfParse, NamesAreCaseInsensitiveAndDuplicatesRefused) {
  std::string t = kSmall;
  t.replace(t.find("name fixed"), 10, "name UPPER");
  const Error e = parseOrBuildError(t);
  EXPECT_NE(e.message.find("duplicate bone 'UPPER'"), std::string::npos) << e.what();
  EXPECT_EQ(e.line, 40);
}

TEST(AsfParse, NonFiniteNumbersRefused) {
  for (const char* bad : {"nan", "inf", "-inf", "1e999", "1.5x", "--1"}) {
    std::string t = kSmall;
    t.replace(t.find("length 9"), 8, std::string("length ") + bad);
    const Error e = parseOrBuildError(t);
    EXPECT_EQ(e.file, "t.asf");
    EXPECT_EQ(e.line, 22) << bad;
    EXPECT_EQ(e.column, 12) << bad;
    EXPECT_NE(e.message.find("expected the length of bone 'Upper'"), std::string::npos) << e.what();
  }
}

TEST(AsfWrite, RoundTripsTheSkeleton) {
  Result<Skeleton> a = buildSkeleton(parseOk(kSmall));
  ASSERT_TRUE(a.ok());
  Result<std::string> text = writeAsf(*a);
  ASSERT_TRUE(text.ok()) << text.error().what();
  Result<Skeleton> b = buildSkeleton(parseOk(*text));
  ASSERT_TRUE(b.ok()) << b.error().what();
  ASSERT_EQ(a->jointCount(), b->jointCount());
  EXPECT_NEAR(a->lengthToMetres, b->lengthToMetres, test::kExact);
  for (int i = 0; i < a->jointCount(); ++i) {
    const Joint& x = a->joints[static_cast<size_t>(i)];
    const Joint& y = b->joints[static_cast<size_t>(i)];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.parent, y.parent);
    expectNear(x.offset, y.offset, test::kRoundTripMetres);
    expectNear(x.tip, y.tip, test::kRoundTripMetres);
    EXPECT_TRUE(x.axis.isApprox(y.axis, 1e-12)) << x.name;
    EXPECT_TRUE(x.rest.isApprox(y.rest, 1e-12)) << x.name;
    EXPECT_EQ(x.channels, y.channels);
    ASSERT_EQ(x.limits.size(), y.limits.size());
    for (size_t k = 0; k < x.limits.size(); ++k) {
      if (std::isinf(x.limits[k].first)) EXPECT_EQ(x.limits[k].first, y.limits[k].first);
      else EXPECT_NEAR(x.limits[k].first, y.limits[k].first, 1e-12);
    }
  }
}

TEST(AsfWrite, RefusesANonAsfShape) {
  Result<Skeleton> a = buildSkeleton(parseOk(kSmall));
  ASSERT_TRUE(a.ok());
  a->joints[2].offset.x() += 0.1;
  Result<std::string> text = writeAsf(*a);
  ASSERT_FALSE(text.ok());
  EXPECT_NE(text.error().message.find("does not sit at its parent's segment end"), std::string::npos);
}

TEST(AsfBuild, RefusesLengthsThatOverflowInMetres) {
  std::string t = kSmall;
  t.replace(t.find("length 0.45"), 11, "length 1e-300");
  t.replace(t.find("length 9"), 8, "length 1e300");
  const Error e = parseOrBuildError(t);
  EXPECT_NE(e.message.find("not finite in metres"), std::string::npos) << e.what();
  EXPECT_EQ(e.line, 20);
}

TEST(AsfParse, DeepChainDoesNotOverflow) {
  std::string t = ":root\n order TX TY TZ\n:bonedata\n";
  const int n = 20000;
  for (int i = 0; i < n; ++i) t += " begin\n name b" + std::to_string(i) + "\n direction 0 1 0\n length 1\n end\n";
  t += ":hierarchy\n begin\n root b0\n";
  for (int i = 1; i < n; ++i) t += " b" + std::to_string(i - 1) + " b" + std::to_string(i) + "\n";
  t += " end\n";
  Result<Skeleton> s = buildSkeleton(parseOk(t));
  ASSERT_TRUE(s.ok()) << s.error().what();
  EXPECT_EQ(s->jointCount(), n + 1);
}

}  // namespace
}  // namespace mm
