#include "core/studies/alignment_study.h"

#include <algorithm>
#include <sstream>

#include "core/studies/detail/table_text.h"
#include "core/tensor/hosvd.h"

namespace mm {

using detail::fixedText;

namespace {

std::string alignmentName(const AlignmentOptions& a) {
  switch (a.method) {
    case AlignmentMethod::kNone:
      return "none";
    case AlignmentMethod::kLinear:
      return "linear";
    case AlignmentMethod::kDtw:
      break;
  }
  return "dtw " + a.algorithm + " " + a.features;
}

// The key events of every observed cell's aligned clip, and per style (the natural mode named "style", else all
// cells as one group) the spread of those every cell of the style has, named "<style>: <event>".
Result<std::vector<EventSpread>> alignedEventSpread(const MorphModel& model) {
  const Manifest& man = model.manifest();
  int styleMode = -1;
  for (size_t k = 0; k < man.modes.size(); ++k)
    if (man.modes[k].name == "style") styleMode = static_cast<int>(k);
  const int groups = styleMode < 0 ? 1 : static_cast<int>(man.modes[static_cast<size_t>(styleMode)].labels.size());
  std::vector<EventSpread> spread;
  for (int g = 0; g < groups; ++g) {
    std::vector<std::vector<KeyEvent>> events;
    std::vector<int> frames;
    for (int c = 0; c < model.cellCount(); ++c) {
      if (model.cellEstimated(c)) continue;
      if (styleMode >= 0 && model.cellLabels(c)[static_cast<size_t>(styleMode)] != g) continue;
      auto e = findKeyEvents(model.cellSkeleton(c), model.alignedClip(c));
      if (!e) return e.error();
      events.push_back(std::move(*e));
      frames.push_back(model.alignedClip(c).frameCount());
    }
    const std::string prefix =
        styleMode < 0 ? "" : man.modes[static_cast<size_t>(styleMode)].labels[static_cast<size_t>(g)] + ": ";
    for (EventSpread& e : eventSpread(events, frames, model.frameCount())) {
      e.name = prefix + e.name;
      spread.push_back(std::move(e));
    }
  }
  if (spread.empty()) return makeError("alignment study: no key event common to every cell of a style");
  return spread;
}

// E of the data mode (data arrangement) truncated to each rank, the natural modes kept whole (ST-HOSVD).
Status addDataModeErrors(const MorphModel& model, const std::vector<int>& ranks, AlignmentVariant& v) {
  const Tensor x = model.arrangedTensor(Arrangement::kData);
  const TensorDims full = losslessRanks(x.dims());
  for (int r : ranks) {
    HosvdOptions o;
    o.ranks = full;
    o.ranks[0] = std::clamp<Eigen::Index>(r, 1, full[0]);
    auto t = computeHosvd(x, o);
    if (!t) return t.error();
    v.dataRanks.push_back(static_cast<int>(o.ranks[0]));
    v.meanDegrees.push_back(model.errorsOf(*t).meanDegrees);
  }
  return okStatus();
}

Result<AlignmentVariant> studyVariant(const Manifest& manifest, const AlignmentOptions& alignment,
                                      const std::vector<int>& ranks, MorphModel* kept) {
  Manifest m = manifest;
  m.alignment = alignment;
  auto model = buildMorphModel(m);
  if (!model) return model.error();
  AlignmentVariant v;
  v.name = alignmentName(alignment);
  auto spread = alignedEventSpread(*model);
  if (!spread) return spread.error();
  v.events = std::move(*spread);
  if (Status s = addDataModeErrors(*model, ranks, v); !s) return s.error();
  if (kept) *kept = std::move(*model);
  return v;
}

}  // namespace

std::vector<std::string> candidateAlignmentFeatures() {
  return {"hands_acc", "hands_pos:2,hands_vel,feet_pos", "feet_acc,feet_vel", "com_acc,feet_acc"};
}

Result<AlignmentStudy> studyAlignment(const Manifest& manifest, const std::vector<int>& dataRanks,
                                      const std::vector<std::string>& candidates, const ProgressFn& progress) {
  AlignmentStudy st;
  st.dataSet = manifest.name;
  std::vector<AlignmentOptions> variants;
  AlignmentOptions linear = manifest.alignment;
  linear.method = AlignmentMethod::kLinear;
  variants.push_back(linear);
  if (manifest.alignment.method != AlignmentMethod::kLinear) variants.push_back(manifest.alignment);
  for (const std::string& features : candidates) {
    AlignmentOptions dtw = manifest.alignment;
    dtw.method = AlignmentMethod::kDtw;
    dtw.features = features;
    if (manifest.alignment.method == AlignmentMethod::kDtw && features == manifest.alignment.features) continue;
    variants.push_back(dtw);
  }
  for (size_t k = 0; k < variants.size(); ++k) {
    if (progress) progress(double(k) / double(variants.size()), "alignment " + alignmentName(variants[k]));
    MorphModel model;
    auto v = studyVariant(manifest, variants[k], dataRanks, &model);
    if (!v) return v.error();
    st.cells = model.cellCount() - model.estimatedCellCount();
    st.referenceFrames = model.frameCount();
    st.variants.push_back(std::move(*v));
  }
  // Every variant scored on the same events: those all variants have (a warp can blur an event out of some cell).
  std::vector<std::string> common;
  for (const EventSpread& e : st.variants[0].events) {
    bool everywhere = true;
    for (const AlignmentVariant& v : st.variants)
      everywhere = everywhere && std::any_of(v.events.begin(), v.events.end(),
                                             [&](const EventSpread& x) { return x.name == e.name; });
    if (everywhere) common.push_back(e.name);
  }
  std::vector<double> score(st.variants.size(), 0.0);
  for (size_t k = 0; k < st.variants.size(); ++k) {
    for (const EventSpread& x : st.variants[k].events)
      if (std::find(common.begin(), common.end(), x.name) != common.end()) score[k] += x.fraction;
    score[k] = common.empty() ? 0.0 : score[k] / static_cast<double>(common.size());
    st.variants[k].meanSpreadFraction = score[k];
  }
  st.commonEvents = static_cast<int>(common.size());
  st.best = static_cast<int>(std::min_element(score.begin(), score.end()) - score.begin());
  if (progress) progress(1.0, "done");
  return st;
}

std::string alignmentStudyMarkdown(const AlignmentStudy& st) {
  std::ostringstream o;
  o << "**Alignment of `" << st.dataSet << "`** (" << st.cells << " cells on a timeline of " << st.referenceFrames
    << " frames): the spread of each key event over the aligned cells, as a fraction of the timeline (standard "
       "deviation; \"-\" where not every cell of the style has the event), and E of the data mode truncated to a "
       "few ranks. The mean spread is over the events every variant has ("
    << st.commonEvents
    << " of them); the variant "
       "with the smallest is marked.\n\n| alignment | mean spread |";
  const AlignmentVariant& first = st.variants.front();
  for (int r : first.dataRanks) o << " E at data rank " << r << " |";
  o << "\n|---|---:|";
  for (size_t k = 0; k < first.dataRanks.size(); ++k) o << "---:|";
  o << "\n";
  for (const AlignmentVariant& v : st.variants) {
    o << "| " << v.name << (&v == &st.variants[static_cast<size_t>(st.best)] ? " (least spread)" : "") << " | "
      << fixedText(v.meanSpreadFraction, 3) << " |";
    for (double e : v.meanDegrees) o << " " << fixedText(e, 2) << " |";
    o << "\n";
  }
  o << "\n| event |";
  for (const AlignmentVariant& v : st.variants) o << " " << v.name << " |";
  o << "\n|---|";
  for (size_t k = 0; k < st.variants.size(); ++k) o << "---:|";
  o << "\n";
  for (const EventSpread& e : first.events) {
    o << "| " << e.name << " |";
    for (const AlignmentVariant& v : st.variants) {
      const auto it =
          std::find_if(v.events.begin(), v.events.end(), [&](const EventSpread& x) { return x.name == e.name; });
      o << " " << (it == v.events.end() ? std::string("-") : fixedText(it->fraction, 3)) << " |";
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace mm
