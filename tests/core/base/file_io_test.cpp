#include "core/base/file_io.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

namespace mm {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const char* name) {
  fs::path d = fs::temp_directory_path() / (std::string("modemorph-") + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(FileIo, WriteThenReadBack) {
  const fs::path d = tempDir("rw");
  ASSERT_TRUE(writeFileAtomic(d / "a.txt", "hello\n").ok());
  auto r = readFile(d / "a.txt");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r, "hello\n");
  // No temporary files left behind.
  int count = 0;
  for (auto& e : fs::directory_iterator(d)) {
    (void)e;
    ++count;
  }
  EXPECT_EQ(count, 1);
  fs::remove_all(d);
}

TEST(FileIo, MissingFileNamesThePath) {
  auto r = readFile("/nonexistent/modemorph/x.amc");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().what().find("/nonexistent/modemorph/x.amc"), std::string::npos);
}

TEST(FileIo, RefusesToOverwriteAnInput) {
  const fs::path d = tempDir("input");
  ASSERT_TRUE(writeFileAtomic(d / "in.amc", "original").ok());
  WriteOptions o;
  o.inputs = {d / "in.amc"};
  Status s = writeFileAtomic(d / "in.amc", "new", o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("--force"), std::string::npos);
  EXPECT_EQ(*readFile(d / "in.amc"), "original");
  o.force = true;
  EXPECT_TRUE(writeFileAtomic(d / "in.amc", "new", o).ok());
  EXPECT_EQ(*readFile(d / "in.amc"), "new");
  fs::remove_all(d);
}

TEST(FileIo, FailedWriteKeepsTheEarlierFile) {
  if (::geteuid() == 0) {
    // root ignores folder permissions; use a path whose folder does not exist instead.
    Status s = writeFileAtomic("/nonexistent-dir-modemorph/out.amc", "x");
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().what().find("cannot write into"), std::string::npos);
    return;
  }
  const fs::path d = tempDir("ro");
  ASSERT_TRUE(writeFileAtomic(d / "out.amc", "earlier").ok());
  ::chmod(d.c_str(), 0555);
  Status s = writeFileAtomic(d / "out.amc", "later");
  ::chmod(d.c_str(), 0755);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(*readFile(d / "out.amc"), "earlier");
  fs::remove_all(d);
}

TEST(FileIo, FolderIsNotAFile) {
  auto r = readFile(fs::temp_directory_path());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("folder"), std::string::npos);
}

}  // namespace
}  // namespace mm
