#include "core/base/file_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace mm {

namespace fs = std::filesystem;

Result<std::string> readFile(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return makeError(path.string(), 0, 0, "cannot open: file does not exist");
  if (fs::is_directory(st)) return makeError(path.string(), 0, 0, "is a folder, expected a file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxInputBytes)
    return makeError(path.string(), 0, 0,
                     "file is " + std::to_string(size) + " bytes; the limit for one input is " +
                         std::to_string(kMaxInputBytes) + " bytes");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return makeError(path.string(), 0, 0, std::string("cannot open: ") + std::strerror(errno));
  std::string data;
  if (!ec) data.reserve(static_cast<size_t>(size));
  char buf[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    data.append(buf, n);
    if (data.size() > kMaxInputBytes) {
      std::fclose(f);
      return makeError(path.string(), 0, 0, "input exceeds the limit of " + std::to_string(kMaxInputBytes) + " bytes");
    }
  }
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) return makeError(path.string(), 0, 0, "read error");
  return data;
}

namespace {
bool sameFile(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}
}  // namespace

Status writeFileAtomic(const fs::path& path, std::string_view content, const WriteOptions& options) {
  if (!options.force)
    for (const fs::path& in : options.inputs)
      if (sameFile(path, in))
        return makeError(path.string(), 0, 0,
                         "refusing to overwrite an input file; choose another output or pass --force");
  fs::path dir = path.parent_path();
  if (dir.empty()) dir = ".";
  std::string leaf = ".";  // built step by step: GCC 12 warns falsely (-Wrestrict) on "." + str + "..."
  leaf += path.filename().string();
  leaf += ".tmp-XXXXXX";
  std::string tmpl = (dir / leaf).string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0)
    return makeError(path.string(), 0, 0,
                     std::string("cannot write into ") + dir.string() + ": " + std::strerror(errno));
  const char* p = content.data();
  size_t left = content.size();
  while (left > 0) {
    const ssize_t w = ::write(fd, p, left);
    if (w < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(name.data());
      return makeError(path.string(), 0, 0, "write failed: " + why + "; the earlier file, if any, is intact");
    }
    p += w;
    left -= static_cast<size_t>(w);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(name.data());
    return makeError(path.string(), 0, 0, "write failed: " + why + "; the earlier file, if any, is intact");
  }
  ::chmod(name.data(), 0644);
  if (std::rename(name.data(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(name.data());
    return makeError(path.string(), 0, 0, "cannot replace the file: " + why);
  }
  return okStatus();
}

}  // namespace mm
