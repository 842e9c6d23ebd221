// libFuzzer target for the data root's INDEX.tsv reader (parseIndex, read by `modemorph manifest`) and the
// manifest generation on top of it: any bytes give an index or an Error, never a crash, a hang or a huge
// allocation; every parsed row answers its derived questions, and a manifest request over the rows either makes
// a manifest that validates or says why not.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/dataset/mocap_index.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  mm::Result<mm::MocapIndex> index = mm::parseIndex(text, "INDEX.tsv");
  if (!index) return 0;
  for (const mm::IndexRow& row : index->rows) {
    (void)row.folderClass();
    (void)row.skeletonFile();
    (void)row.matchesStyle("walk");
  }
  for (const char* database : {"HDM05", "CMU"}) {
    mm::ManifestRequest r;
    r.database = database;
    if (!index->rows.empty()) r.styles = {index->rows.front().style, index->rows.back().motionClass};
    r.repetitions = static_cast<int>(size % 4);
    mm::Result<mm::Manifest> m = mm::manifestFromIndex(*index, r);
    if (m && !m->validate()) __builtin_trap();  // a made manifest must be a valid one
  }
  return 0;
}
