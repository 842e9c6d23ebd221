#include "core/tensor/tucker_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "support/tensor_testing.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

StoredModel sampleModel() {
  const Tensor x = test::randomTensor({6, 5, 3, 2, 2}, 51);
  HosvdOptions o;
  o.ranks = {4, 3, 2, 2, 1};
  StoredModel s;
  s.model = *computeHosvd(x, o);
  s.modes = {{"frame", ModeKind::Technical, {}},
             {"dof", ModeKind::Technical, {}},
             {"actor", ModeKind::Natural, {"bd", "mm", "tr"}},
             {"style", ModeKind::Natural, {"grabHighR", "depositFloorR"}},
             {"repetition", ModeKind::Natural, {"1", "2"}}};
  s.metadata = "representation = \"euler\"\nskeleton = \"HDM05/bd.asf\"\n";
  return s;
}

void setU64(std::string& bytes, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xffu);
}
void fixChecksum(std::string& bytes) { setU64(bytes, 24, fnv1a64(std::string_view(bytes).substr(32))); }

fs::path tempDir() {
  fs::path d = fs::temp_directory_path() / ("modemorph-model-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(ModelFile, RoundTripIsBitExactAndDeterministic) {
  const StoredModel s = sampleModel();
  const std::string a = *encodeModelFile(s);
  EXPECT_EQ(a, *encodeModelFile(s));
  EXPECT_EQ(a.substr(0, 8), std::string("MMMODEL\0", 8));
  const StoredModel back = *decodeModelFile(a, "x.mmm");
  EXPECT_EQ(*encodeModelFile(back), a);
  EXPECT_EQ(back.model.core.dims(), s.model.core.dims());
  EXPECT_EQ(back.model.core.values(), s.model.core.values());
  for (size_t k = 0; k < s.model.factors.size(); ++k) {
    EXPECT_EQ(back.model.factors[k], s.model.factors[k]);
    EXPECT_EQ(back.model.singularValues[k], s.model.singularValues[k]);
    EXPECT_EQ(back.modes[k].name, s.modes[k].name);
    EXPECT_EQ(back.modes[k].kind, s.modes[k].kind);
    EXPECT_EQ(back.modes[k].labels, s.modes[k].labels);
  }
  EXPECT_EQ(back.model.dataNorm, s.model.dataNorm);
  EXPECT_EQ(back.metadata, s.metadata);
  // The size: header + the doubles of core, factors and singular values + small descriptions.
  const std::size_t doubles = static_cast<std::size_t>(s.model.storedNumbers()) + 6 + 5 + 3 + 2 + 2 + 1;
  EXPECT_GT(a.size(), doubles * 8);
  EXPECT_LT(a.size(), doubles * 8 + 600);
}

TEST(ModelFile, SavesAtomicallyAndLoads) {
  const fs::path d = tempDir();
  const StoredModel s = sampleModel();
  ASSERT_TRUE(saveModelFile(d / "m.mmm", s).ok());
  auto back = loadModelFile(d / "m.mmm");
  ASSERT_TRUE(back.ok()) << back.error().what();
  EXPECT_EQ(*encodeModelFile(*back), *encodeModelFile(s));
  auto missing = loadModelFile(d / "none.mmm");
  ASSERT_FALSE(missing.ok());
  fs::remove_all(d);
}

TEST(ModelFile, RejectsTruncatedCorruptedForeignAndFutureFiles) {
  const std::string good = *encodeModelFile(sampleModel());
  for (std::size_t n :
       {std::size_t{0}, std::size_t{7}, std::size_t{31}, std::size_t{32}, good.size() / 2, good.size() - 1}) {
    auto r = decodeModelFile(good.substr(0, n), "t.mmm");
    ASSERT_FALSE(r.ok()) << n;
    EXPECT_NE(r.error().what().find("t.mmm"), std::string::npos);
    if (n >= 32) {
      EXPECT_NE(r.error().message.find("truncated"), std::string::npos) << r.error().message;
    }
  }
  std::string bad = good;
  bad[good.size() / 2] ^= 0x10;
  auto r = decodeModelFile(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("checksum"), std::string::npos);
  bad = good;
  bad[0] = 'X';
  EXPECT_NE(decodeModelFile(bad).error().message.find("magic"), std::string::npos);
  bad = good;
  bad[8] = 2;  // version 2
  r = decodeModelFile(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("newer"), std::string::npos);
  EXPECT_FALSE(decodeModelFile(good + "x").ok());
}

TEST(ModelFile, HugeCountsWithAValidChecksumAllocateNothing) {
  const std::string good = *encodeModelFile(sampleModel());
  // payload: u32 order (32), f64 norm (36), mode 0: u64 dim (44), u64 rank (52), u8 kind (60), u64 name length (61)
  for (std::size_t at : {std::size_t{44}, std::size_t{52}, std::size_t{61}}) {
    std::string bad = good;
    setU64(bad, at, std::uint64_t{1} << 60);
    fixChecksum(bad);
    auto r = decodeModelFile(bad);
    ASSERT_FALSE(r.ok()) << at;
    EXPECT_NE(r.error().message.find("at byte"), std::string::npos) << r.error().message;
  }
  // Every single-byte change with a repaired checksum is either rejected or decodes to a valid model: no crash.
  int rejected = 0;
  for (std::size_t at = 32; at < good.size(); at += 3) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0xa5);
    fixChecksum(bad);
    auto d = decodeModelFile(bad);
    if (!d.ok()) {
      ++rejected;
    } else {
      EXPECT_TRUE(encodeModelFile(*d).ok());
    }
  }
  EXPECT_GT(rejected, 0);
}

TEST(ModelFile, RefusesInconsistentModels) {
  StoredModel s = sampleModel();
  s.modes.pop_back();
  EXPECT_FALSE(encodeModelFile(s).ok());
  s = sampleModel();
  s.modes[2].labels.pop_back();
  auto r = encodeModelFile(s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("actor"), std::string::npos);
}

TEST(ModelFile, Fnv1aKnownValues) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
}

}  // namespace
}  // namespace mm
