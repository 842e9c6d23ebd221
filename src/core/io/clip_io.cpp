#include "core/io/clip_io.h"

#include "core/io/amc.h"
#include "core/io/asf.h"
#include "core/io/bvh.h"
#include "core/io/skeleton_builder.h"

namespace mm {

namespace fs = std::filesystem;

std::string lowerExtension(const fs::path& path) {
  std::string e = path.extension().string();
  for (char& c : e)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return e;
}

Result<Skeleton> loadAsf(const fs::path& path) {
  Result<std::string> text = readFile(path);
  if (!text) return text.error();
  Result<RawAsf> raw = parseAsf(*text, path.string());
  if (!raw) return raw.error();
  return buildSkeleton(*raw);
}

Result<Motion> loadAmc(const fs::path& path, const Skeleton& skeleton, double fps) {
  Result<std::string> text = readFile(path);
  if (!text) return text.error();
  return readAmc(*text, path.string(), skeleton, fps, path.stem().string());
}

Result<Clip> loadAsfAmc(const fs::path& asfPath, const fs::path& amcPath, double fps) {
  Result<Skeleton> s = loadAsf(asfPath);
  if (!s) return s.error();
  Result<Motion> m = loadAmc(amcPath, *s, fps);
  if (!m) return m.error();
  return Clip{std::move(s).value(), std::move(m).value(), asfPath, amcPath};
}

Status saveAmc(const fs::path& path, const Skeleton& skeleton, const Motion& motion, const WriteOptions& options) {
  if (Status st = checkMotion(skeleton, motion); !st) return makeError(path.string(), 0, 0, st.error().message);
  return writeFileAtomic(path, writeAmc(skeleton, motion), options);
}

Status saveAsf(const fs::path& path, const Skeleton& skeleton, const WriteOptions& options) {
  Result<std::string> text = writeAsf(skeleton);
  if (!text) return makeError(path.string(), 0, 0, text.error().message);
  return writeFileAtomic(path, *text, options);
}

Result<fs::path> pairedAsf(const fs::path& amcPath) {
  const std::string stem = amcPath.stem().string();
  std::string asfName;
  if (stem.rfind("HDM_", 0) == 0) {
    const size_t us = stem.find('_', 4);
    asfName = stem.substr(0, us) + ".asf";
  } else {
    asfName = stem.substr(0, stem.find('_')) + ".asf";
  }
  std::vector<fs::path> tried;
  std::error_code ec;
  fs::path dir = amcPath.parent_path();
  for (int depth = 0; depth < 4; ++depth) {
    for (const fs::path& candidate : {dir / asfName, dir / "asf" / asfName}) {
      tried.push_back(candidate);
      if (fs::is_regular_file(candidate, ec)) return candidate;
    }
    if (dir.empty() || dir == dir.parent_path()) break;
    dir = dir.parent_path();
  }
  std::string list;
  for (size_t i = 0; i < tried.size() && i < 4; ++i) list += (i ? ", " : "") + tried[i].string();
  return makeError(amcPath.string(), 0, 0,
                   "no paired ASF found (looked for " + list +
                       ", ...); give the skeleton explicitly: "
                       "modemorph info SKELETON.asf MOTION.amc");
}

Result<Clip> loadAnyClip(const fs::path& first, const std::optional<fs::path>& second, double fps) {
  const std::string ext = lowerExtension(first);
  if (ext == ".asf") {
    if (second) return loadAsfAmc(first, *second, fps);
    Result<Skeleton> s = loadAsf(first);
    if (!s) return s.error();
    Clip c;
    c.skeleton = std::move(s).value();
    c.skeletonFile = first;
    c.motion.values.resize(0, c.skeleton.dofCount());
    c.motion.fps = fps;
    return c;
  }
  if (ext == ".amc") {
    if (second) return loadAsfAmc(*second, first, fps);
    Result<fs::path> asf = pairedAsf(first);
    if (!asf) return asf.error();
    return loadAsfAmc(*asf, first, fps);
  }
  if (ext == ".bvh") {
    if (second) return makeError(second->string(), 0, 0, "a BVH file holds its own skeleton; give it alone");
    return loadBvh(first);  // the file's own frame rate; lengths in centimetres (see bvh.h)
  }
  return makeError(first.string(), 0, 0,
                   "unsupported extension '" + ext + "'; expected .asf (with an optional .amc), .amc or .bvh");
}

}  // namespace mm
