#include "core/morph/morph_decomposition.h"

#include <charconv>

#include "core/morph/detail/morph_model_data.h"

namespace mm {

Status applyDecomposition(MorphModel& model, const std::vector<int>& ranks, const DecompositionOptions& options,
                          HooiReport* report) {
  MorphModelData& d = model.data();
  if (!d.decomposition.empty())
    return makeError("the model is already truncated (" + d.decomposition +
                     "); build it again from its manifest to choose another decomposition");
  if (d.data.size() == 0 || !model.hasClips())
    return makeError("choosing a decomposition needs the data tensor: build the model from its manifest");
  const std::vector<int> full = model.fullRanks();
  if (ranks.size() != full.size())
    return makeError("expected " + std::to_string(full.size()) + " ranks, one per mode (" +
                     std::to_string(model.firstNaturalMode()) + " technical first), got " +
                     std::to_string(ranks.size()));
  TensorDims r;
  for (size_t k = 0; k < ranks.size(); ++k) {
    if (ranks[k] < 1 || ranks[k] > full[k])
      return makeError("rank " + std::to_string(ranks[k]) + " for mode '" + d.modeNames[k] + "' is outside 1.." +
                       std::to_string(full[k]) + " (its full rank)");
    r.push_back(ranks[k]);
  }
  const Tensor x = d.arranged(d.manifest.arrangement);
  auto t = decomposeAt(x, d.full, r, options, report);
  if (!t) return t.error();
  TuckerModel previous = std::move(d.full);
  d.full = std::move(*t);
  if (Status s = model.setRanks(ranks); !s) {
    d.full = std::move(previous);
    return s;
  }
  d.decomposition = toString(options.method);
  return okStatus();
}

Result<std::vector<int>> parseRankList(const std::string& text) {
  std::vector<int> r;
  const char* p = text.data();
  const char* end = p + text.size();
  auto bad = [&] { return makeError("ranks '" + text + "': expected positive integers separated by commas"); };
  if (p == end) return bad();
  while (p < end) {
    int v = 0;
    auto res = std::from_chars(p, end, v);
    if (res.ec != std::errc() || v < 1) return bad();
    r.push_back(v);
    p = res.ptr;
    if (p < end) {
      if (*p != ',' || p + 1 == end) return bad();
      ++p;
    }
  }
  return r;
}

}  // namespace mm
