// The data root's INDEX.tsv (one row per clip: file, database, subject, motion_class, style, repetition,
// frames, fps, description) and the generation of manifests from it (`modemorph manifest`).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/error.h"
#include "core/dataset/manifest.h"

namespace mm {

struct IndexRow {
  std::string file;  // relative to the data root, e.g. hdm05/amc/grabHighR/HDM_bd_grabHighR_001_120.amc
  std::string database, subject, motionClass, style;
  int repetition = 0;
  int frames = 0;
  double fps = 0.0;
  std::string description;
  int line = 0;
  // The HDM05 class token (the folder of the file: grabHighR), or "" for other layouts.
  std::string folderClass() const;
  // The ASF that goes with this clip by the data layout (HDM05: hdm05/asf/HDM_<actor>.asf; CMU:
  // cmu/asf/<subject>.asf); empty for BVH files.
  std::string skeletonFile() const;
  // True if `style` names this clip's style: its folder class, its style column or "class/style".
  bool matchesStyle(std::string_view style) const;
};

struct MocapIndex {
  std::vector<IndexRow> rows;
};

Result<MocapIndex> parseIndex(std::string_view text, const std::string& fileName);
Result<MocapIndex> readIndex(const std::filesystem::path& dataRoot);

struct ManifestRequest {
  std::string name;
  std::string database;               // "HDM05" or "CMU" (case-insensitive)
  std::vector<std::string> subjects;  // empty: every subject that has all styles
  std::vector<std::string> styles;    // folder class, style column or class/style
  int repetitions = 0;                // the first k takes of each subject and style; 0: the most all share
  Representation representation = Representation::kEuler;
  Arrangement arrangement = Arrangement::kFrameDof;
  AlignmentMethod alignment = AlignmentMethod::kDtw;
  // Sparse data sets: a subject with fewer takes of a style than `repetitions` gets empty cells (`missing = true`,
  // estimated by the model) instead of an error; with repetitions == 0, the most takes any subject has.
  bool allowMissing = false;
};

// Builds a manifest (actor x style x repetition; complete unless allowMissing) or says which cell cannot be filled.
Result<Manifest> manifestFromIndex(const MocapIndex& index, const ManifestRequest& request);

}  // namespace mm
