#include "core/studies/blend_study.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <tuple>

#include "core/morph/clip_synthesis.h"
#include "core/motion/kinematics.h"
#include "core/tensor/synthesis.h"

namespace mm {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string weightsText(const Manifest& m, const std::vector<Eigen::VectorXd>& w) {
  std::string s;
  for (size_t k = 0; k < w.size(); ++k) {
    if (k) s += ' ';
    s += m.modes[k].name;
    s += '=';
    const auto& labels = m.modes[k].labels;
    const bool uniform = labels.size() > 2 && (w[k].array() == 1.0 / static_cast<double>(labels.size())).all();
    if (uniform) {
      s += "mean";
      continue;
    }
    bool first = true;
    for (size_t l = 0; l < labels.size(); ++l) {
      const double v = w[k][static_cast<Eigen::Index>(l)];
      if (v == 0.0) continue;
      if (!first) s += ',';
      first = false;
      s += labels[l];
      if (v != 1.0) {
        s += ':';
        s += number(v);
      }
    }
  }
  return s;
}

int findMode(const Manifest& m, const std::string& name) {
  for (size_t k = 0; k < m.modes.size(); ++k)
    if (m.modes[k].name == name && m.modes[k].labels.size() >= 2) return static_cast<int>(k);
  return -1;
}

// Contact speeds per foot point, pooled over clips.
struct SlidePool {
  std::vector<std::vector<double>> speeds;  // per point, m/s
  std::vector<std::string> names;

  // `given`: contact frames to use (inherited), else the detector's (`detected` receives them when not null).
  Status add(const Skeleton& sk, const Motion& clip, const FootSkatingOptions& o, BlendRow& row,
             const ContactMask* given = nullptr, ContactMask* detected = nullptr) {
    std::vector<std::vector<double>> one;
    auto fs = given ? measureFootSlideAt(sk, clip, *given, &one) : measureFootSkating(sk, clip, o, &one, detected);
    if (!fs) return fs.error();
    if (given) {
      row.inheritedContactFrames += fs->contactFrames;
    } else {
      row.frames += fs->frames;
      row.contactFrames += fs->contactFrames;
    }
    if (speeds.empty()) {
      speeds.resize(one.size());
      for (const FootPointSkating& p : fs->points) names.push_back(p.point);
    }
    for (size_t p = 0; p < one.size() && p < speeds.size(); ++p)
      speeds[p].insert(speeds[p].end(), one[p].begin(), one[p].end());
    return okStatus();
  }

  void finishInherited(BlendRow& row) const {
    std::vector<double> all;
    for (const auto& p : speeds) all.insert(all.end(), p.begin(), p.end());
    row.inheritedSlide = slideStats(std::move(all));
  }

  void finish(BlendRow& row) const {
    std::vector<double> all;
    for (size_t p = 0; p < speeds.size(); ++p) {
      all.insert(all.end(), speeds[p].begin(), speeds[p].end());
      const SlideStats s = slideStats(speeds[p]);
      if (s.samples > 0 && (row.worstPointName.empty() || s.meanCmPerS > row.worstPoint.meanCmPerS)) {
        row.worstPoint = s;
        row.worstPointName = names[p];
      }
    }
    row.slide = slideStats(std::move(all));
  }
};

}  // namespace

std::vector<BlendSpec> standardBlends(const MorphModel& model) {
  const Manifest& m = model.manifest();
  const size_t n = m.modes.size();
  std::vector<Eigen::VectorXd> reference(n);
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Index size = static_cast<Eigen::Index>(m.modes[k].labels.size());
    const int at = k < m.reference.size() ? m.reference[k] : 0;
    reference[k] = oneHotWeights(size, std::clamp<Eigen::Index>(at, 0, size - 1));
  }
  std::vector<BlendSpec> out;
  auto add = [&](const std::string& name, std::vector<Eigen::VectorXd> w) {
    out.push_back({name, weightsText(m, w), std::move(w)});
  };
  std::vector<Eigen::VectorXd> mean(n);
  for (size_t k = 0; k < n; ++k) mean[k] = meanWeights(static_cast<Eigen::Index>(m.modes[k].labels.size()));
  add("mean", mean);
  int style = findMode(m, "style");
  if (style < 0)
    for (size_t k = 0; k < n && style < 0; ++k)
      if (m.modes[k].labels.size() >= 2 && m.modes[k].name != "actor") style = static_cast<int>(k);
  auto pairBlends = [&](int mode, const std::string& what) {
    const auto& labels = m.modes[static_cast<size_t>(mode)].labels;
    const Eigen::Index size = static_cast<Eigen::Index>(labels.size());
    for (const auto& [a, b, label] : {std::tuple<double, double, std::string>{0.5, 0.5, "halfway "},
                                      {1.5, -0.5, "extrapolated "},
                                      {-0.5, 1.5, "extrapolated "}}) {
      std::vector<Eigen::VectorXd> w = reference;
      w[static_cast<size_t>(mode)] = Eigen::VectorXd::Zero(size);
      w[static_cast<size_t>(mode)][0] = a;
      w[static_cast<size_t>(mode)][1] = b;
      std::string name = label;
      name += what;
      name += labels[0];
      if (a != 0.5) {
        name += ' ';
        name += number(a);
      }
      name += " / ";
      name += labels[1];
      if (b != 0.5) {
        name += ' ';
        name += number(b);
      }
      add(name, w);
    }
  };
  if (style >= 0) pairBlends(style, "");
  if (int actor = findMode(m, "actor"); actor >= 0) pairBlends(actor, "actors ");
  return out;
}

namespace {
// The inherited contact frames of a blend (see blend_study.h).
ContactMask inheritedContacts(const BlendStudy& st, const MorphModel& model, const std::vector<Eigen::VectorXd>& w) {
  const size_t cells = static_cast<size_t>(model.cellCount());
  ContactMask out;
  if (st.cellContacts.empty() || cells != st.cellContacts.size()) return out;
  const ContactMask& first = st.cellContacts[0];
  std::vector<std::vector<double>> weight(first.size(), std::vector<double>(first.empty() ? 0 : first[0].size(), 0.0));
  double total = 0.0;
  for (size_t c = 0; c < cells; ++c) {
    const std::vector<int>& at = model.cellLabels(static_cast<int>(c));
    double wc = 1.0;
    for (size_t k = 0; k < w.size() && k < at.size(); ++k) wc *= w[k][at[k]];
    wc = std::abs(wc);
    total += wc;
    for (size_t p = 0; p < weight.size() && p < st.cellContacts[c].size(); ++p)
      for (size_t f = 0; f < weight[p].size() && f < st.cellContacts[c][p].size(); ++f)
        weight[p][f] += wc * st.cellContacts[c][p][f];
  }
  out.assign(weight.size(), std::vector<unsigned char>(weight.empty() ? 0 : weight[0].size(), 0));
  for (size_t p = 0; p < weight.size(); ++p)
    for (size_t f = 0; f < weight[p].size(); ++f) out[p][f] = total > 0.0 && weight[p][f] >= 0.5 * total ? 1 : 0;
  return out;
}
}  // namespace

namespace {

// BlendRow's usable-clip columns: the clip with and without the cleanup, slid at its voted contacts.
Status addUsableClip(const MorphModel& model, const std::vector<Eigen::VectorXd>& weights, BlendRow& row) {
  ClipSynthesisOptions o;
  o.plantFeet = false;
  auto raw = synthesizeClip(model, weights, o);
  if (!raw) return raw.error();
  o.plantFeet = true;
  auto planted = synthesizeClip(model, weights, o);
  if (!planted) return planted.error();
  row.usable = true;
  row.usableFps = planted->motion.fps;
  if (planted->contacts.empty()) return okStatus();
  for (const auto& point : planted->contacts)
    for (unsigned char c : point) row.votedContactFrames += c;
  std::vector<std::vector<double>> before, after;
  auto a = measureFootSlideAt(raw->skeleton, raw->motion, raw->contacts, &before);
  auto b = measureFootSlideAt(planted->skeleton, planted->motion, planted->contacts, &after);
  if (!a) return a.error();
  if (!b) return b.error();
  std::vector<double> x, y;
  for (const auto& v : before) x.insert(x.end(), v.begin(), v.end());
  for (const auto& v : after) y.insert(y.end(), v.begin(), v.end());
  row.unplantedSlide = slideStats(std::move(x));
  row.plantedSlide = slideStats(std::move(y));
  const Eigen::MatrixXd origins = jointOrigins(planted->skeleton, planted->motion);
  const std::vector<FootPoint> points = footPoints(planted->skeleton);
  for (size_t p = 0; p < points.size() && p < planted->contacts.size(); ++p)
    for (size_t f = 0; f < planted->contacts[p].size(); ++f)
      if (planted->contacts[p][f])
        row.plantedHeightErrorCm = std::max(
            row.plantedHeightErrorCm,
            100.0 * std::abs(origins(static_cast<Eigen::Index>(f), 3 * points[p].joint + 1) - planted->pinY[p]));
  return okStatus();
}

}  // namespace

Status addBlendRows(BlendStudy& st, const MorphModel& model, const std::string& modelLabel) {
  FootSkatingOptions skating = st.skating;
  for (const BlendSpec& b : standardBlends(model)) {
    auto clip = model.synthesize(b.vectors);
    if (!clip) return clip.error();
    BlendRow row;
    row.blend = b.name;
    row.weights = b.weights;
    row.model = modelLabel;
    const JointJumps j = measureJointJumps(model.skeleton(), *clip, st.flipDegrees, &st.allowedJump);
    row.flipFrames = j.flipFrames;
    row.maxJumpDegrees = j.maxJumpDegrees;
    row.maxJumpJoint = j.maxJoint;
    SlidePool pool;
    if (Status s = pool.add(model.skeleton(), *clip, skating, row); !s) return s;
    pool.finish(row);
    const ContactMask mask = inheritedContacts(st, model, b.vectors);
    if (!mask.empty()) {
      SlidePool inherited;
      if (Status s = inherited.add(model.skeleton(), *clip, skating, row, &mask); !s) return s;
      inherited.finishInherited(row);
    }
    if (Status s = addUsableClip(model, b.vectors, row); !s) return s;
    st.rows.push_back(std::move(row));
  }
  return okStatus();
}

Result<BlendStudy> studyBlends(const MorphModel& model, const std::string& modelLabel,
                               const BlendStudyOptions& options) {
  if (!model.hasClips())
    return makeError("the blend study needs the original clips: build the model from its manifest");
  BlendStudy st;
  st.name = model.manifest().name;
  st.representation = toString(model.manifest().representation);
  st.flipDegrees = options.flipDegrees;
  st.skating = options.skating;

  // Originals: per-joint largest jump (the allowance for blends), pooled slides.
  std::vector<double> allowed(static_cast<size_t>(model.skeleton().jointCount()), 0.0);
  BlendRow orig;
  orig.blend = "originals";
  orig.model = "aligned clips";
  orig.clips = model.cellCount();
  orig.weights = std::to_string(orig.clips) + " clips";
  SlidePool origPool;
  for (int c = 0; c < model.cellCount(); ++c) {
    const JointJumps j = measureJointJumps(model.cellSkeleton(c), model.alignedClip(c), options.flipDegrees);
    for (size_t k = 0; k < allowed.size() && k < j.perJointMax.size(); ++k)
      allowed[k] = std::max(allowed[k], j.perJointMax[k]);
    orig.flipFrames += j.flipFrames;
    if (j.maxJumpDegrees > orig.maxJumpDegrees) {
      orig.maxJumpDegrees = j.maxJumpDegrees;
      orig.maxJumpJoint = j.maxJoint;
    }
    ContactMask mask;
    if (Status s = origPool.add(model.cellSkeleton(c), model.alignedClip(c), options.skating, orig, nullptr, &mask); !s)
      return s.error();
    st.cellContacts.push_back(std::move(mask));
  }
  origPool.finish(orig);
  orig.inheritedContactFrames = orig.contactFrames;
  orig.inheritedSlide = orig.slide;
  st.rows.push_back(orig);

  st.allowedJump = std::move(allowed);
  if (Status s = addBlendRows(st, model, modelLabel); !s) return s.error();
  return st;
}

namespace {
std::string fixed1(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}
std::string worstText(const BlendRow& r) {
  if (r.worstPointName.empty()) return "-";
  std::string s = r.worstPointName;
  s += ": ";
  s += fixed1(r.worstPoint.meanCmPerS);
  return s;
}
}  // namespace

std::string blendStudyMarkdown(const std::vector<BlendStudy>& studies) {
  std::ostringstream o;
  for (const BlendStudy& s : studies) {
    o << "\n### `" << s.name << "` (" << s.representation << ")\n\n"
      << "Flip frames: some joint turns by more than " << fixed1(s.flipDegrees)
      << " degrees in one frame and by more than that joint ever does in the originals (originals: the threshold "
         "alone). Foot contact: a foot point within "
      << fixed1(100.0 * s.skating.contactHeightMetres) << " cm of its floor level, moving up or down by at most "
      << fixed1(100.0 * s.skating.contactVerticalSpeed)
      << " cm/s (own contacts); inherited contacts: where the blended source clips (weighted) stand. Slide: the "
         "horizontal speed (cm/s) between two consecutive contact frames. As written: the clip `synth` writes "
         "(blended timing and skeleton, the source rate) at the contacts its cells vote for, before and after the "
         "footplant cleanup; the planted height is measured against where the sources' points stood.\n\n"
      << "| model | blend | frames | flip frames | largest jump (degrees, joint) | own contact frames | slide mean "
         "| slide p95 | inherited contact frames | slide mean | slide p95 | worst point (own): mean | as written: "
         "voted contact frames | slide mean / p95 | planted: slide mean / p95 | planted height off (cm) |\n"
      << "|---|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|\n";
    for (const BlendRow& r : s.rows) {
      o << "| " << r.model << " | " << r.blend << " | " << r.frames << " | " << r.flipFrames << " | "
        << fixed1(r.maxJumpDegrees) << " (" << r.maxJumpJoint << ") | " << r.contactFrames << " | "
        << fixed1(r.slide.meanCmPerS) << " | " << fixed1(r.slide.p95CmPerS) << " | " << r.inheritedContactFrames
        << " | " << fixed1(r.inheritedSlide.meanCmPerS) << " | " << fixed1(r.inheritedSlide.p95CmPerS) << " | "
        << worstText(r) << " | ";
      if (r.usable)
        o << r.votedContactFrames << " at " << fixed1(r.usableFps) << " Hz | " << fixed1(r.unplantedSlide.meanCmPerS)
          << " / " << fixed1(r.unplantedSlide.p95CmPerS) << " | " << fixed1(r.plantedSlide.meanCmPerS) << " / "
          << fixed1(r.plantedSlide.p95CmPerS) << " | " << fixed1(r.plantedHeightErrorCm) << " |\n";
      else o << "- | - | - | - |\n";
    }
    o << "\nWeights of the blends:\n\n";
    for (const BlendRow& r : s.rows)
      if (s.rows.size() > 1 && r.model == s.rows[1].model) o << "- " << r.blend << ": `" << r.weights << "`\n";
  }
  return o.str();
}

std::string blendStudyCsv(const std::vector<BlendStudy>& studies) {
  std::ostringstream o;
  o << "data_set,representation,model,blend,weights,clips,frames,flip_frames,max_jump_degrees,max_jump_joint,"
       "contact_frames,slide_samples,slide_mean_cm_s,slide_p95_cm_s,slide_max_cm_s,worst_point,worst_point_mean_cm_s,"
       "inherited_contact_frames,inherited_slide_samples,inherited_slide_mean_cm_s,inherited_slide_p95_cm_s,"
       "written_fps,voted_contact_frames,unplanted_slide_mean_cm_s,unplanted_slide_p95_cm_s,planted_slide_mean_cm_s,"
       "planted_slide_p95_cm_s,planted_height_error_cm\n";
  char buf[256];
  for (const BlendStudy& s : studies)
    for (const BlendRow& r : s.rows) {
      std::snprintf(buf, sizeof buf, ",%d,%d,%d,%.3f,", r.clips, r.frames, r.flipFrames, r.maxJumpDegrees);
      o << s.name << ',' << s.representation << ',' << r.model << ",\"" << r.blend << "\",\"" << r.weights << '"' << buf
        << r.maxJumpJoint;
      std::snprintf(buf, sizeof buf, ",%d,%d,%.3f,%.3f,%.3f,", r.contactFrames, r.slide.samples, r.slide.meanCmPerS,
                    r.slide.p95CmPerS, r.slide.maxCmPerS);
      o << buf << r.worstPointName;
      std::snprintf(buf, sizeof buf, ",%.3f,%d,%d,%.3f,%.3f", r.worstPoint.meanCmPerS, r.inheritedContactFrames,
                    r.inheritedSlide.samples, r.inheritedSlide.meanCmPerS, r.inheritedSlide.p95CmPerS);
      o << buf;
      std::snprintf(buf, sizeof buf, ",%.1f,%d,%.3f,%.3f,%.3f,%.3f,%.3f\n", r.usableFps, r.votedContactFrames,
                    r.unplantedSlide.meanCmPerS, r.unplantedSlide.p95CmPerS, r.plantedSlide.meanCmPerS,
                    r.plantedSlide.p95CmPerS, r.plantedHeightErrorCm);
      o << buf;
    }
  return o.str();
}

}  // namespace mm
