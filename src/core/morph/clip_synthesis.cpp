#include "core/morph/clip_synthesis.h"

#include <algorithm>
#include <cmath>

#include "core/align/warp.h"
#include "core/morph/detail/morph_cell_traits.h"
#include "core/morph/detail/morph_model_data.h"
#include "core/physics/foot_contacts.h"
#include "core/physics/foot_plant.h"

namespace mm {

namespace {

constexpr double kMaxOutputFps = 1000.0;
constexpr double kNoWeight = 1e-9;

// Out of line: GCC 12 warns falsely (-Warray-bounds) about a string literal pushed inline into a vector<string>.
[[gnu::noinline]] void addNote(std::vector<std::string>& notes, const char* text) { notes.emplace_back(text); }

bool hasCellTraits(const MorphModelData& d, size_t cells) {
  return d.warpTimes.size() == cells && d.contacts.size() == cells && d.bones.size() == cells;
}

// Seconds of real time at each timeline frame, increasing from 0.
std::vector<double> blendedTiming(const MorphModelData& d, const std::vector<double>& w, bool blended,
                                  std::vector<std::string>& notes, double& tail) {
  tail = 0.0;
  const int n = d.frames;
  std::vector<double> tau(static_cast<size_t>(n));
  for (int t = 0; t < n; ++t) tau[static_cast<size_t>(t)] = t / d.fps;
  if (!blended) return tau;
  if (!hasCellTraits(d, w.size())) {
    addNote(notes, "the model file has no warps (made before version 3): the reference take's timing");
    return tau;
  }
  double sum = 0.0;
  for (size_t c = 0; c < w.size(); ++c)
    if (d.warpTimes[c].size() == static_cast<size_t>(n)) sum += w[c];
  if (std::abs(sum) < kNoWeight) {
    addNote(notes, "the weights of the cells with a warp sum to 0: the reference take's timing");
    return tau;
  }
  for (int t = 0; t < n; ++t) {
    double v = 0.0;
    for (size_t c = 0; c < w.size(); ++c)
      if (d.warpTimes[c].size() == static_cast<size_t>(n)) v += w[c] * d.warpTimes[c][static_cast<size_t>(t)];
    tau[static_cast<size_t>(t)] = v / sum / d.fps;
  }
  // The tail the 30 Hz resampling dropped (each clip ends up to a frame after its last 30 Hz frame): the blended
  // clip holds its last pose over the blended tail, so that it lasts as long as the blend of the clips' durations.
  tail = 0.0;
  if (d.cellSeconds.size() == w.size())
    for (size_t c = 0; c < w.size(); ++c)
      if (d.warpTimes[c].size() == static_cast<size_t>(n))
        tail += w[c] / sum * std::max(0.0, d.cellSeconds[c] - d.warpTimes[c].back() / d.fps);
  const double start = tau[0];
  for (int t = 0; t < n; ++t) {
    double& v = tau[static_cast<size_t>(t)];
    v -= start;
    if (t > 0) v = std::max(v, tau[static_cast<size_t>(t - 1)] + kMinTimingRate / d.fps);
  }
  return tau;
}

// For each output frame (every 1/fps s of `tau` and then of the tail, which holds the last frame), the fractional
// timeline frame shown there.
std::vector<double> outputTimes(const std::vector<double>& tau, double tail, double fps) {
  const int frames = std::max(2, static_cast<int>(std::floor((tau.back() + std::max(0.0, tail)) * fps + 1e-9)) + 1);
  std::vector<double> out(static_cast<size_t>(frames));
  size_t t = 0;
  for (int k = 0; k < frames; ++k) {
    const double s = std::min(k / fps, tau.back());
    while (t + 2 < tau.size() && tau[t + 1] < s) ++t;
    const double span = tau[t + 1] - tau[t];
    out[static_cast<size_t>(k)] = std::clamp(t + (span > 0.0 ? (s - tau[t]) / span : 0.0), 0.0, tau.size() - 1.0);
  }
  return out;
}

// The bones (offset and tip vectors) blended with the actor weights; the root translation scaled by the blended
// leg length over the weighted mean of the actors' leg lengths.
void blendSkeleton(const MorphModelData& d, const std::vector<Eigen::VectorXd>& weights, SynthesizedClip& clip) {
  int actorMode = -1;
  for (size_t k = 0; k < d.manifest.modes.size(); ++k)
    if (d.manifest.modes[k].name == "actor") actorMode = static_cast<int>(k);
  if (actorMode < 0) return;
  const size_t cells = d.manifest.cellCount();
  const Eigen::VectorXd& a = weights[static_cast<size_t>(actorMode)];
  const size_t joints = clip.skeleton.joints.size();
  const std::vector<FootPoint> feet = footPoints(clip.skeleton);
  const auto leg = [&](const std::vector<double>& bones) {  // hip to ankle at rest: the femur and tibia offsets
    if (feet.empty()) return 0.0;
    const int ankle = feet[0].joint, knee = clip.skeleton.joints[static_cast<size_t>(ankle)].parent;
    const auto length = [&](int j) {
      return Eigen::Map<const Eigen::Vector3d>(&bones[3 * static_cast<size_t>(j)]).norm();
    };
    return length(ankle) + (knee >= 0 ? length(knee) : 0.0);
  };
  std::vector<double> blended(6 * joints, 0.0);
  double meanLeg = 0.0;
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    const std::vector<double>* bones = nullptr;
    for (size_t c = 0; c < cells && !bones; ++c)
      if (d.manifest.cellLabels(c)[static_cast<size_t>(actorMode)] == k && d.bones[c].size() == 6 * joints)
        bones = &d.bones[c];
    if (!bones) {
      clip.notes.push_back("actor '" + d.manifest.modes[static_cast<size_t>(actorMode)].labels[static_cast<size_t>(k)] +
                           "' has no skeleton in the model: the reference skeleton");
      return;
    }
    for (size_t i = 0; i < blended.size(); ++i) blended[i] += a[k] * (*bones)[i];
    meanLeg += a[k] * leg(*bones);
  }
  for (size_t j = 0; j < joints; ++j) {  // extrapolated bones keep at least kMinBoneShare of the reference's
    Joint& joint = clip.skeleton.joints[j];
    for (const auto& [vec, at] : {std::pair{&joint.offset, 3 * j}, std::pair{&joint.tip, 3 * (joints + j)}}) {
      const Eigen::Vector3d v(blended[at], blended[at + 1], blended[at + 2]);
      const double ref = vec->norm();
      *vec = ref > 0.0 && v.norm() < kMinBoneShare * ref ? vec->normalized() * kMinBoneShare * ref : v;
    }
  }
  const double newLeg = leg(detail::bonesOf(clip.skeleton));
  if (meanLeg > 0.0 && newLeg > 0.0 && std::abs(newLeg / meanLeg - 1.0) > 1e-12) {
    const double scale = newLeg / meanLeg;
    const Joint& root = clip.skeleton.joints[0];
    for (size_t c = 0; c < root.channels.size(); ++c)
      if (isTranslation(root.channels[c]))
        clip.motion.values.col(root.firstDof + static_cast<Eigen::Index>(c)) *= scale;
  }
}

// The cells' contacts voted with their weights clamped to [0, 1], cleaned, carried to the output frames.
void contactVote(const MorphModelData& d, const std::vector<double>& w, const std::vector<double>& times,
                 SynthesizedClip& clip) {
  if (!hasCellTraits(d, w.size())) {
    addNote(clip.notes, "the model file has no foot contacts (made before version 3): no footplants");
    return;
  }
  size_t points = 0;
  for (const ContactMask& m : d.contacts) points = std::max(points, m.size());
  const size_t n = static_cast<size_t>(d.frames);
  double total = 0.0;
  std::vector<std::vector<double>> vote(points, std::vector<double>(n, 0.0));
  std::vector<double> pin(points, 0.0);
  for (size_t c = 0; c < w.size(); ++c) {
    if (d.contacts[c].size() != points) continue;
    const double share = std::clamp(w[c], 0.0, 1.0);
    total += share;
    for (size_t p = 0; p < points; ++p) {
      for (size_t t = 0; t < n && t < d.contacts[c][p].size(); ++t) vote[p][t] += share * d.contacts[c][p][t];
      pin[p] += share * d.contactY[c][p];
    }
  }
  clip.contacts.assign(points, std::vector<unsigned char>(times.size(), 0));
  clip.pinY.assign(points, 0.0);
  if (total < kNoWeight || points == 0) {
    addNote(clip.notes, "no cell with foot contacts has a positive weight: no footplants");
    return;
  }
  bool any = false;
  for (size_t p = 0; p < points; ++p) {
    std::vector<unsigned char> mask(n, 0);
    for (size_t t = 0; t < n; ++t) mask[t] = vote[p][t] >= 0.5 * total ? 1 : 0;
    cleanContactRuns(mask, 2, 1);  // no one-frame blips or gaps on the timeline
    for (size_t k = 0; k < times.size(); ++k) {
      const size_t t = std::min(n - 1, static_cast<size_t>(std::lround(times[k])));
      clip.contacts[p][k] = mask[t];
      any = any || mask[t];
    }
    clip.pinY[p] = pin[p] / total;
  }
  if (!any) addNote(clip.notes, "the weights' vote leaves no foot contact: no footplants");
}

}  // namespace

std::vector<double> cellWeights(const MorphModel& model, const std::vector<Eigen::VectorXd>& weights) {
  const Manifest& m = model.manifest();
  std::vector<double> w(m.cellCount(), 1.0);
  for (size_t c = 0; c < w.size(); ++c) {
    const std::vector<int> at = m.cellLabels(c);
    for (size_t k = 0; k < at.size() && k < weights.size(); ++k)
      w[c] *= at[k] < weights[k].size() ? weights[k][at[k]] : 0.0;
  }
  return w;
}

Result<SynthesizedClip> synthesizeClip(const MorphModel& model, const std::vector<Eigen::VectorXd>& weights,
                                       const ClipSynthesisOptions& options) {
  const MorphModelData& d = model.data();
  const double fps = options.fps > 0.0 ? options.fps : d.sourceFps;
  if (!(options.fps >= 0.0) || !(fps > 0.0) || fps > kMaxOutputFps)
    return makeError("synthesis: the frame rate must be in (0, " + std::to_string(int(kMaxOutputFps)) + "] Hz");
  auto timeline = model.synthesize(weights);
  if (!timeline) return timeline.error();
  SynthesizedClip out;
  const std::vector<double> w = cellWeights(model, weights);
  double tail = 0.0;
  const std::vector<double> tau = blendedTiming(d, w, options.timing == SynthesisTiming::kBlended, out.notes, tail);
  const std::vector<double> times = outputTimes(tau, tail, fps);
  auto motion = sampleMotion(model.skeleton(), *timeline, times, fps);
  if (!motion) return motion.error();
  out.motion = std::move(*motion);
  out.motion.name = timeline->name;
  out.seconds = (out.motion.frameCount() - 1) / fps;
  out.skeleton = model.skeleton();
  if (options.blendSkeleton && hasCellTraits(d, w.size())) blendSkeleton(d, weights, out);
  contactVote(d, w, times, out);
  bool anyContact = false;
  for (const auto& point : out.contacts)
    for (unsigned char c : point) anyContact = anyContact || c;
  if (options.plantFeet && anyContact) {
    auto planted = plantFeet(out.skeleton, out.motion, out.contacts, out.pinY);
    if (!planted) return planted.error();
    out.motion = std::move(planted->motion);
    out.plantedSpans = planted->spans;
    out.plantResidualCm = planted->maxResidualCm;
    out.rootLoweringCm = planted->maxRootLoweringCm;
  }
  return out;
}

}  // namespace mm
