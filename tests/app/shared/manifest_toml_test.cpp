#include "app/shared/manifest_toml.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/dataset/mocap_index.h"
#include "support/test_data.h"

namespace mm::app {
namespace {

const char* kSmall = R"(name = "tiny"
representation = "quaternion"
arrangement = "data"
fps = 30
reference = ["a", "s1", "1"]

[[mode]]
name = "actor"
labels = ["a", "b"]

[[mode]]
name = "style"
labels = ["s1"]

[[mode]]
name = "repetition"
labels = ["1"]

[alignment]
method = "linear"

[[cell]]
at = ["a", "s1", "1"]
motion = "x/a.amc"
skeleton = "x/a.asf"

[[cell]]
at = ["b", "s1", "1"]
motion = "/abs/b.amc"
)";

TEST(ManifestToml, ParsesEveryField) {
  auto m = parseManifest(kSmall, "tiny.toml", "/data");
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(m->name, "tiny");
  EXPECT_EQ(m->representation, Representation::kQuaternion);
  EXPECT_EQ(m->arrangement, Arrangement::kData);
  EXPECT_EQ(m->alignment.method, AlignmentMethod::kLinear);
  ASSERT_EQ(m->modes.size(), 3u);
  EXPECT_EQ(m->cellCount(), 2u);
  EXPECT_EQ(m->resolve(m->cells[0].motion), std::filesystem::path("/data/x/a.amc"));
  EXPECT_EQ(m->resolve(m->cells[1].motion), std::filesystem::path("/abs/b.amc"));
  EXPECT_EQ(m->cells[1].line, 27);
}

TEST(ManifestToml, WriteThenReadGivesTheSameManifest) {
  auto m = parseManifest(kSmall, "tiny.toml", "/data");
  ASSERT_TRUE(m.ok());
  auto back = parseManifest(writeManifest(*m), "again.toml", "/data");
  ASSERT_TRUE(back.ok()) << back.error().what();
  EXPECT_EQ(back->cells.size(), m->cells.size());
  EXPECT_EQ(back->modes[0].labels, m->modes[0].labels);
  EXPECT_EQ(back->reference, m->reference);
  EXPECT_EQ(back->representation, m->representation);
  EXPECT_EQ(back->cells[1].motion, m->cells[1].motion);
}

TEST(ManifestToml, AlignmentSettingsRoundTrip) {
  std::string text = kSmall;
  text.replace(text.find("method = \"linear\""), 17,
               "method = \"dtw\"\nreference = \"mean\"\nmax_run = 2\ncentre_window = true\nsmooth = 2");
  auto m = parseManifest(text, "tiny.toml", "/data");
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(m->alignment.reference, AlignmentReference::kMean);
  EXPECT_EQ(m->alignment.maxRun, 2);
  EXPECT_TRUE(m->alignment.centreWindow);
  EXPECT_EQ(m->alignment.smooth, 2);
  auto back = parseManifest(writeManifest(*m), "again.toml", "/data");
  ASSERT_TRUE(back.ok()) << back.error().what();
  EXPECT_EQ(back->alignment.reference, AlignmentReference::kMean);
  EXPECT_EQ(back->alignment.maxRun, 2);
  EXPECT_TRUE(back->alignment.centreWindow);
  EXPECT_EQ(back->alignment.smooth, 2);
  // Absent keys: the paper's alignment (every clip onto the reference take, no limit, forward windows).
  auto plain = parseManifest(kSmall, "tiny.toml", "/data");
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->alignment.reference, AlignmentReference::kTake);
  EXPECT_EQ(plain->alignment.maxRun, 0);
  EXPECT_FALSE(plain->alignment.centreWindow);
  EXPECT_EQ(plain->alignment.smooth, 0);
}

struct BadCase {
  const char* name;
  std::string from, to;  // text replacement applied to kSmall
  int line;              // expected line (0: any)
  const char* phrase;
};

class ManifestTomlErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(ManifestTomlErrors, NameFileLineAndWhatWasExpected) {
  const BadCase& c = GetParam();
  std::string text = kSmall;
  const size_t p = text.find(c.from);
  ASSERT_NE(p, std::string::npos) << c.from;
  text.replace(p, c.from.size(), c.to);
  auto m = parseManifest(text, "bad.toml", "/data");
  ASSERT_FALSE(m.ok()) << c.name;
  const std::string msg = m.error().what();
  EXPECT_NE(msg.find("bad.toml"), std::string::npos) << msg;
  EXPECT_NE(msg.find(c.phrase), std::string::npos) << msg;
  if (c.line) {
    EXPECT_EQ(m.error().line, c.line) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ManifestTomlErrors,
    ::testing::Values(BadCase{"unknown label", "at = [\"b\", \"s1\", \"1\"]", "at = [\"c\", \"s1\", \"1\"]", 28,
                              "'c' is not a label of mode 'actor'"},
                      BadCase{"empty cell", "at = [\"b\", \"s1\", \"1\"]", "at = [\"a\", \"s1\", \"1\"]", 27,
                              "filled twice"},
                      BadCase{"wrong type", "fps = 30", "fps = \"fast\"", 4, "fps: expected a number"},
                      BadCase{"bad enum", "\"quaternion\"", "\"matrix\"", 2, "expected one of 'euler', 'quaternion'"},
                      BadCase{"syntax", "name = \"tiny\"", "name = = tiny", 1, "TOML syntax"},
                      BadCase{"label count", "at = [\"a\", \"s1\", \"1\"]\nmotion = \"x/a.amc\"",
                              "at = [\"a\", \"s1\"]\nmotion = \"x/a.amc\"", 23, "expected 3 labels"},
                      BadCase{"no motion", "motion = \"/abs/b.amc\"", "", 27, "expected motion"},
                      BadCase{"radius", "method = \"linear\"", "method = \"dtw\"\nradius = 0", 0, "alignment.radius"},
                      BadCase{"reference", "method = \"linear\"", "reference = \"median\"", 20,
                              "expected one of 'take', 'style', 'mean'"},
                      BadCase{"max run", "method = \"linear\"", "max_run = -1", 0, "alignment.max_run"},
                      BadCase{"smooth", "method = \"linear\"", "smooth = 5000", 0, "alignment.smooth"},
                      BadCase{"centre window", "method = \"linear\"", "centre_window = 3", 20,
                              "centre_window: expected true or false"}),
    [](const auto& info) {
      std::string n = info.param.name;
      for (char& ch : n)
        if (ch == ' ') ch = '_';
      return n;
    });

// Sparse data sets: a cell may be left out, but every label needs an observed cell.
TEST(ManifestToml, LabelWithoutAnyClipIsNamed) {
  std::string text = kSmall;
  text = text.substr(0, text.rfind("[[cell]]"));
  auto m = parseManifest(text, "bad.toml", "/data");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().what().find("bad.toml"), std::string::npos) << m.error().what();
  EXPECT_NE(m.error().what().find("label 'b' of mode 'actor' has no observed cell"), std::string::npos)
      << m.error().what();
}

TEST(ManifestToml, MissingCellsAndCompletionSettingsRoundTrip) {
  std::string text = kSmall;
  text.replace(text.find("labels = [\"1\"]"), std::string("labels = [\"1\"]").size(), "labels = [\"1\", \"2\"]");
  text +=
      "\n[[cell]]\nat = [\"a\", \"s1\", \"2\"]\nmissing = true\n"
      "\n[[cell]]\nat = [\"b\", \"s1\", \"2\"]\nmotion = \"x/b2.amc\"\n"
      "\n[completion]\nranks = [2, 1, 1]\ntolerance = 1e-6\nmax_iterations = 50\n";
  auto m = parseManifest(text, "sparse.toml", "/data");
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(m->cellCount(), 4u);
  EXPECT_EQ(m->missingCellCount(), 1u);
  EXPECT_EQ(m->completion.ranks, (std::vector<int>{2, 1, 1}));
  EXPECT_EQ(m->completion.maxIterations, 50);
  auto back = parseManifest(writeManifest(*m), "again.toml", "/data");
  ASSERT_TRUE(back.ok()) << back.error().what();
  EXPECT_EQ(back->missingCellCount(), 1u);
  // Leaving the missing cell out altogether means the same.
  Manifest unlisted = *m;
  std::erase_if(unlisted.cells, [](const ManifestCell& c) { return c.missing; });
  EXPECT_TRUE(unlisted.validate().ok());
  EXPECT_EQ(unlisted.missingCellCount(), 1u);
  EXPECT_EQ(back->completion.ranks, m->completion.ranks);
  EXPECT_DOUBLE_EQ(back->completion.tolerance, 1e-6);
  // A missing cell that names a clip is refused, at its line.
  std::string both = text;
  both.replace(both.find("missing = true"), std::string("missing = true").size(), "missing = true\nmotion = \"x.amc\"");
  auto bad = parseManifest(both, "both.toml", "/data");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("missing = true names no motion"), std::string::npos) << bad.error().message;
}

TEST(ManifestToml, ShippedDataSetsParseAndPointAtRealFiles) {
  MM_REQUIRE_DATA();
  const auto dir = std::filesystem::path(MODEMORPH_SOURCE_DIR) / "assets" / "datasets";
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".toml") continue;
    auto m = readManifest(e.path(), test::dataRoot());
    ASSERT_TRUE(m.ok()) << m.error().what();
    for (const ManifestCell& c : m->cells) {
      if (c.missing) continue;  // sparse sets: an empty cell names no clip
      EXPECT_TRUE(std::filesystem::exists(m->resolve(c.motion))) << c.motion;
      EXPECT_TRUE(std::filesystem::exists(m->resolve(c.skeleton))) << c.skeleton;
    }
    ++count;
  }
  EXPECT_GE(count, 4);
}

TEST(ManifestToml, GeneratedFromTheIndex) {
  MM_REQUIRE_DATA();
  auto index = readIndex(test::dataRoot());
  ASSERT_TRUE(index.ok()) << index.error().what();
  ManifestRequest r;
  r.database = "HDM05";
  r.styles = {"grabHighR", "depositFloorR"};
  r.repetitions = 4;
  auto m = manifestFromIndex(*index, r);
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(m->modes[0].labels, (std::vector<std::string>{"bd", "bk", "dg", "mm", "tr"}));
  EXPECT_EQ(m->cells.size(), 40u);
  r.repetitions = 5;  // bd has only 4 grabHighR takes
  auto bad = manifestFromIndex(*index, r);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("only 4 takes of grabHighR"), std::string::npos) << bad.error().message;
}

}  // namespace
}  // namespace mm::app
