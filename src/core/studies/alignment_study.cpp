#include "core/studies/alignment_study.h"

#include <algorithm>
#include <sstream>

#include "core/align/feature_distance.h"
#include "core/studies/detail/table_text.h"
#include "core/tensor/hosvd.h"

namespace mm {

using detail::fixedText;

namespace {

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

// AlignmentVariant::featureDistance of a model's aligned cells.
Result<double> alignedFeatureDistance(const MorphModel& model) {
  const AlignmentOptions paper;
  auto set = parseFeatureSet(paper.features);
  if (!set) return set.error();
  const FeatureExtractor extractor = defaultFeatureExtractor();
  const Manifest& man = model.manifest();
  int styleMode = -1;
  for (size_t k = 0; k < man.modes.size(); ++k)
    if (man.modes[k].name == "style") styleMode = static_cast<int>(k);
  const int groups = styleMode < 0 ? 1 : static_cast<int>(man.modes[static_cast<size_t>(styleMode)].labels.size());
  double sum = 0.0;
  long count = 0;
  for (int g = 0; g < groups; ++g) {
    std::vector<std::vector<FeatureBlock>> blocks;
    for (int c = 0; c < model.cellCount(); ++c) {
      if (model.cellEstimated(c)) continue;
      if (styleMode >= 0 && model.cellLabels(c)[static_cast<size_t>(styleMode)] != g) continue;
      auto b = extractor.extract(*set, model.cellSkeleton(c), model.alignedClip(c));
      if (!b) return b.error();
      blocks.push_back(std::move(*b));
    }
    if (blocks.empty()) continue;
    auto combined = combineFeatureSets(blocks);
    if (!combined) return combined.error();
    std::vector<FeatureMatrix> windows;
    for (const FeatureMatrix& f : *combined) windows.push_back(windowFeatures(f, paper.window));
    FeatureMatrix mean = FeatureMatrix::Zero(windows[0].rows(), windows[0].cols());
    for (const FeatureMatrix& w : windows) mean += w;
    normaliseRows(mean);
    for (const FeatureMatrix& w : windows)
      for (Eigen::Index t = 0; t < w.rows(); ++t) {
        sum += 1.0 - w.row(t).dot(mean.row(t));
        ++count;
      }
  }
  return count ? sum / static_cast<double>(count) : 0.0;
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
  v.options = alignment;
  auto spread = alignedEventSpread(*model);
  if (!spread) return spread.error();
  v.events = std::move(*spread);
  auto distance = alignedFeatureDistance(*model);
  if (!distance) return distance.error();
  v.featureDistance = *distance;
  if (Status s = addDataModeErrors(*model, ranks, v); !s) return s.error();
  if (kept) *kept = std::move(*model);
  return v;
}

bool sameAlignment(const AlignmentOptions& a, const AlignmentOptions& b) {
  if (a.method != b.method) return false;
  if (a.method != AlignmentMethod::kDtw) return a.holdEnds == b.holdEnds;
  return a.features == b.features && a.algorithm == b.algorithm && a.radius == b.radius && a.window == b.window &&
         a.reference == b.reference && a.maxRun == b.maxRun && a.centreWindow == b.centreWindow && a.smooth == b.smooth;
}

struct PlannedVariant {
  AlignmentOptions options;
  std::string role;
};

// none, linear, the paper's, the manifest's own (when it is none of those), then the candidates; no repeats.
std::vector<PlannedVariant> planVariants(const Manifest& manifest, const AlignmentSearch& search) {
  std::vector<PlannedVariant> out;
  const auto add = [&](const AlignmentOptions& o, const std::string& role) {
    for (const PlannedVariant& p : out)
      if (sameAlignment(p.options, o)) return;
    out.push_back({o, role});
  };
  AlignmentOptions none = manifest.alignment;
  none.method = AlignmentMethod::kNone;
  none.holdEnds = true;
  add(none, "no alignment");
  AlignmentOptions linear = manifest.alignment;
  linear.method = AlignmentMethod::kLinear;
  linear.holdEnds = false;
  add(linear, "linear");
  AlignmentOptions paper;
  paper.algorithm = manifest.alignment.algorithm;
  add(paper, "the paper's");
  add(manifest.alignment, "the manifest's");
  for (const std::string& features : search.features)
    for (AlignmentReference r : search.references) {
      AlignmentOptions dtw = manifest.alignment;
      dtw.method = AlignmentMethod::kDtw;
      dtw.features = features;
      dtw.reference = r;
      dtw.maxRun = search.maxRun;
      dtw.centreWindow = search.centreWindow;
      dtw.smooth = search.smooth;
      dtw.holdEnds = false;
      add(dtw, "candidate");
    }
  return out;
}

// Every variant scored on the same events: those all variants but "none" have (a warp can blur an event out of
// some cell).
void scoreVariants(AlignmentStudy& st) {
  std::vector<std::string> common;
  for (const EventSpread& e : st.variants[1].events) {
    bool everywhere = true;
    for (size_t k = 1; k < st.variants.size(); ++k)
      everywhere = everywhere && std::any_of(st.variants[k].events.begin(), st.variants[k].events.end(),
                                             [&](const EventSpread& x) { return x.name == e.name; });
    if (everywhere) common.push_back(e.name);
  }
  for (AlignmentVariant& v : st.variants) {
    double fraction = 0.0, frames = 0.0;
    int scored = 0;
    for (const EventSpread& x : v.events)
      if (std::find(common.begin(), common.end(), x.name) != common.end()) {
        fraction += x.fraction;
        frames += x.frames;
        ++scored;
      }
    v.scoredEvents = scored;
    v.meanSpreadFraction = scored ? fraction / scored : 0.0;
    v.meanSpreadFrames = scored ? frames / scored : 0.0;
  }
  st.commonEvents = static_cast<int>(common.size());
}

// Least spread (not "none"); the choice: the least spread of the variants but "none" whose E is within the slack
// of the paper's at every rank (the paper's own always is).
void chooseVariant(AlignmentStudy& st) {
  const AlignmentVariant& paper = st.variants[static_cast<size_t>(st.paper)];
  st.best = 1;
  st.chosen = st.paper;
  for (size_t k = 1; k < st.variants.size(); ++k) {
    const AlignmentVariant& v = st.variants[k];
    if (v.meanSpreadFraction < st.variants[static_cast<size_t>(st.best)].meanSpreadFraction)
      st.best = static_cast<int>(k);
    bool errorsHold = true;
    for (size_t r = 0; r < v.meanDegrees.size(); ++r)
      errorsHold = errorsHold && v.meanDegrees[r] <= paper.meanDegrees[r] * (1.0 + kAlignmentErrorSlack);
    if (errorsHold && v.meanSpreadFraction < st.variants[static_cast<size_t>(st.chosen)].meanSpreadFraction)
      st.chosen = static_cast<int>(k);
  }
}

}  // namespace

std::string alignmentName(const AlignmentOptions& a) {
  switch (a.method) {
    case AlignmentMethod::kNone:
      return "none";
    case AlignmentMethod::kLinear:
      return "linear";
    case AlignmentMethod::kDtw:
      break;
  }
  std::string name = "dtw " + a.algorithm + " " + a.features;
  if (a.reference == AlignmentReference::kTake && a.maxRun > 0) name += ", onto the take";
  if (a.reference == AlignmentReference::kStyle) name += ", per style";
  if (a.reference == AlignmentReference::kMean) name += ", mean template";
  if (a.maxRun > 0) name += ", max_run " + std::to_string(a.maxRun);
  if (a.centreWindow) name += ", centred";
  if (a.smooth > 0) name += ", smooth " + std::to_string(a.smooth);
  return name;
}

std::vector<std::string> candidateAlignmentFeatures() {
  return {AlignmentOptions{}.features, "hands_acc", "hands_pos:2,hands_vel,feet_pos", "feet_acc,feet_vel",
          "com_acc,feet_acc"};
}

AlignmentSearch defaultAlignmentSearch() {
  AlignmentSearch s;
  s.features = candidateAlignmentFeatures();
  return s;
}

Result<AlignmentStudy> studyAlignment(const Manifest& manifest, const std::vector<int>& dataRanks,
                                      const AlignmentSearch& search, const ProgressFn& progress) {
  AlignmentStudy st;
  st.dataSet = manifest.name;
  const std::vector<PlannedVariant> plan = planVariants(manifest, search);
  for (size_t k = 0; k < plan.size(); ++k) {
    if (progress) progress(double(k) / double(plan.size()), "alignment " + alignmentName(plan[k].options));
    MorphModel model;
    auto v = studyVariant(manifest, plan[k].options, dataRanks, &model);
    if (!v) return v.error();
    v->role = plan[k].role;
    if (v->role == "the paper's") st.paper = static_cast<int>(k);
    st.cells = model.cellCount() - model.estimatedCellCount();
    st.referenceFrames = model.frameCount();
    st.variants.push_back(std::move(*v));
  }
  scoreVariants(st);
  chooseVariant(st);
  if (progress) progress(1.0, "done");
  return st;
}

namespace {

void variantRow(std::ostringstream& o, const AlignmentStudy& st, size_t k) {
  const AlignmentVariant& v = st.variants[k];
  std::string marks;
  if (static_cast<int>(k) == st.chosen) marks += " **(chosen)**";
  if (static_cast<int>(k) == st.best) marks += " (least spread)";
  o << "| " << v.name << marks << " | " << v.role << " | " << fixedText(v.meanSpreadFraction, 3) << " | "
    << fixedText(v.meanSpreadFrames, 1) << " |";
  if (v.scoredEvents != st.commonEvents) o << " " << v.scoredEvents << " of " << st.commonEvents << " |";
  else o << " " << v.scoredEvents << " |";
  o << " " << fixedText(v.featureDistance, 3) << " |";
  for (double e : v.meanDegrees) o << " " << fixedText(e, 2) << " |";
  o << "\n";
}

void variantHeader(std::ostringstream& o, const AlignmentStudy& st) {
  o << "| alignment | role | mean spread | in frames | events | feature distance |";
  for (int r : st.variants.front().dataRanks) o << " E at data rank " << r << " |";
  o << "\n|---|---|---:|---:|---:|---:|";
  for (size_t k = 0; k < st.variants.front().dataRanks.size(); ++k) o << "---:|";
  o << "\n";
}

// The candidate with these features and this reference, or -1.
int findCandidate(const AlignmentStudy& st, const std::string& features, AlignmentReference reference) {
  for (size_t k = 0; k < st.variants.size(); ++k) {
    const AlignmentOptions& a = st.variants[k].options;
    const std::string& role = st.variants[k].role;
    if ((role == "candidate" || role == "the manifest's") && a.method == AlignmentMethod::kDtw &&
        a.features == features && a.reference == reference && a.maxRun > 0)
      return static_cast<int>(k);
  }
  return -1;
}

}  // namespace

std::string alignmentStudyMarkdown(const AlignmentStudy& st) {
  std::ostringstream o;
  o << "**Alignment of `" << st.dataSet << "`** (" << st.cells << " cells on a timeline of " << st.referenceFrames
    << " frames): the spread of each key event over the aligned cells (standard deviation of its frame, as a "
       "fraction of the timeline and in frames; \"-\" where not every cell of the style has the event), the feature "
       "distance of the aligned cells (the paper's 1 - <F1, F2> with its features, each cell against its style's "
       "mean at the same frame) and E of the data mode truncated to a few ranks. The mean spread is over the "
    << st.commonEvents
    << " events every variant but \"none\" has. Chosen: the least spread among the variants but \"none\" whose E "
       "is at every rank within "
    << fixedText(100.0 * kAlignmentErrorSlack, 0) << "% of the paper's alignment's.\n\n";
  variantHeader(o, st);
  for (size_t k = 0; k < st.variants.size(); ++k) variantRow(o, st, k);
  o << "\n| event |";
  for (const AlignmentVariant& v : st.variants) o << " " << v.name << " |";
  o << "\n|---|";
  for (size_t k = 0; k < st.variants.size(); ++k) o << "---:|";
  o << "\n";
  for (const EventSpread& e : st.variants[1].events) {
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

std::string alignmentSummaryMarkdown(const AlignmentStudy& st) {
  // The chosen candidate's features, or when linear was chosen those of the candidate with the least spread.
  const AlignmentVariant* featured = nullptr;
  for (const AlignmentVariant& v : st.variants)
    if (v.role == "candidate" && (!featured || v.meanSpreadFraction < featured->meanSpreadFraction)) featured = &v;
  if (const AlignmentVariant& c = st.variants[static_cast<size_t>(st.chosen)];
      c.options.method == AlignmentMethod::kDtw && c.role != "the paper's")
    featured = &c;
  std::vector<size_t> rows;
  for (size_t k = 0; k < st.variants.size(); ++k)
    if (st.variants[k].role != "candidate" && st.variants[k].role != "the manifest's") rows.push_back(k);
  if (featured)
    for (AlignmentReference r : {AlignmentReference::kTake, AlignmentReference::kStyle, AlignmentReference::kMean})
      if (const int k = findCandidate(st, featured->options.features, r); k >= 0)
        rows.push_back(static_cast<size_t>(k));
  std::ostringstream o;
  o << "**`" << st.dataSet << "`** (" << st.cells << " cells, " << st.referenceFrames << " frames, " << st.commonEvents
    << " events):\n\n";
  variantHeader(o, st);
  for (size_t k : rows) variantRow(o, st, k);
  const AlignmentVariant& chosen = st.variants[static_cast<size_t>(st.chosen)];
  if (chosen.role == "linear")
    o << "\nNo warp spreads the events of this set less than linear normalisation with an E no worse than the "
         "paper's: the manifest uses linear normalisation.\n";
  else if (chosen.meanSpreadFraction >= st.variants[1].meanSpreadFraction)
    o << "\nNo warp with an E no worse than the paper's spreads the events of this set less than linear "
         "normalisation, whose E is worse: the manifest keeps the paper's alignment.\n";
  return o.str();
}

}  // namespace mm
