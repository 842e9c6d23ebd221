// Report sections on single clips: the paper's Figure 1 (centre-of-mass acceleration with flight phases) and
// Figure 2 (DTW cost matrices of two walks with and without the feet). The figures are made by the same core
// calls, with the same settings, as `modemorph features --plot` and `modemorph dtw --png`.
#include <algorithm>
#include <sstream>

#include "app/report/report_sections.h"
#include "core/align/dtw.h"
#include "core/align/feature_distance.h"
#include "core/align/imdtw.h"
#include "core/io/clip_io.h"
#include "core/physics/flight.h"
#include "core/physics/physics_features.h"
#include "core/plot/dtw_image.h"
#include "core/plot/feature_plot.h"

namespace mm::app {
namespace {

struct HopClip {
  const char* motion;
  const char* skeleton;
  const char* what;
};

constexpr HopClip kHops[] = {
    {"hdm05/amc/hopBothLegs1hops/HDM_bd_hopBothLegs1hops_004_120.amc", "hdm05/asf/HDM_bd.asf",
     "HDM05 hop on both legs (actor bd, take 4)"},
    {"cmu/amc/131_03.amc", "cmu/asf/131.asf", "CMU 131_03, start, hop, stop (several hops)"},
};

Result<SectionOutput> runCom(ReportContext& ctx) {
  SectionOutput out;
  std::ostringstream md;
  md << "The whole-body centre of mass (de Leva's segment masses, 75 kg) is differentiated twice (cubic "
        "Savitzky-Golay, 0.1 s window). In flight the body falls freely, so its acceleration is (0, -9.81, 0) m/s^2: "
        "flight phases are the frames where |a - g| is small. The paper shows a CMU dance (05_16, not in our data); "
        "we show hops, where the physics is clearest.\n";
  const int count = ctx.quick() ? 1 : 2;
  for (int k = 0; k < count; ++k) {
    const HopClip& h = kHops[k];
    const auto root = ctx.settings().dataRoot;
    Result<Clip> clip = loadAsfAmc(root / h.skeleton, root / h.motion, 120.0);
    if (!clip) return clip.error();
    PhysicsOptions o;
    o.segmentMomenta = false;
    Result<PhysicsFeatures> f = computePhysicsFeatures(clip->skeleton, clip->motion, o);
    if (!f) return f.error();
    const std::string stem = std::filesystem::path(h.motion).stem().string();
    PlotOptions po;
    po.title = stem + "  COM ACCELERATION";
    const std::string png = "fig1_com_" + stem + ".png";
    if (Status s = ctx.writeImage(png, plotComAcceleration(f->comAcceleration, f->fps, f->flight, po), out); !s)
      return s.error();
    md << "\n**" << h.what << "**: " << clip->motion.frameCount() << " frames at 120 Hz, " << f->flight.size()
       << " flight phase(s).\n\n";
    if (!f->flight.empty()) {
      md << "| phase | frames (1-based) | seconds | duration (s) | mean a_y in flight (m/s^2) |\n"
            "|---:|---|---|---:|---:|\n";
      int n = 0;
      for (const FrameInterval& p : f->flight) {
        md << "| " << ++n << " | " << p.first + 1 << "-" << p.last + 1 << " | " << fixedNumber(p.first / f->fps, 3)
           << "-" << fixedNumber(p.last / f->fps, 3) << " | " << fixedNumber(p.length() / f->fps, 3) << " | "
           << fixedNumber(meanOverPhases(f->comAcceleration, 1, {p}, 0), 2) << " |\n";
      }
    }
    md << "\n" << ctx.image(png, stem + ": centre-of-mass acceleration, flight phases shaded") << "\n";
    out.commands.push_back(ctx.cli() + " features " + ctx.dataArg() + "/" + h.motion + " -o /tmp/" + stem +
                           ".csv --plot " + ctx.outArg() + "/" + png);
    out.data.push_back(h.skeleton);
    out.data.push_back(h.motion);
  }
  md << "\nIn each flight the vertical acceleration stays near -g, as physics demands; the core test "
        "`PhysicsReal*` checks it on all 36 HDM05 hops.\n";
  out.markdown = md.str();
  return out;
}

// The step diagonals of a cost matrix (as tests/core/align/dtw_figure2_test.cpp): local minima of the mean cost
// along the diagonals j - i, below the median, at least 20 frames apart; "dark" ones below 60 % of the median.
struct DiagonalCount {
  int minima = 0, dark = 0;
};

DiagonalCount countDiagonals(const FeaturePair& f) {
  const int shorter = static_cast<int>(std::min(f.a.rows(), f.b.rows()));
  const DiagonalProfile p = diagonalMeans(f.a, f.b, shorter / 3);
  std::vector<double> sorted = p.mean;
  std::sort(sorted.begin(), sorted.end());
  DiagonalCount c;
  if (sorted.empty()) return c;
  const double median = sorted[sorted.size() / 2];
  for (int k : profileMinima(p.mean, median, 20)) {
    ++c.minima;
    if (p.mean[static_cast<size_t>(k)] < 0.6 * median) ++c.dark;
  }
  return c;
}

Result<SectionOutput> runDtw(ReportContext& ctx) {
  SectionOutput out;
  const auto root = ctx.settings().dataRoot;
  const char* asf = "cmu/asf/35.asf";
  const char* amcA = "cmu/amc/35_01.amc";
  const char* amcB = "cmu/amc/35_02.amc";
  Result<Clip> a = loadAsfAmc(root / asf, root / amcA);
  if (!a) return a.error();
  Result<Clip> b = loadAsfAmc(root / asf, root / amcB);
  if (!b) return b.error();
  std::ostringstream md;
  md << "Two CMU walks of subject 35 (35_01 against 35_02), exact DTW over windows of 4 frames, the whole cost "
        "matrix drawn (dark = similar, the path red). Left: the centre-of-mass acceleration alone; right: with the "
        "feet's accelerations added (weight 2).\n\n"
        "| features | frames (windows) | path cost | path length | step diagonals | dark (< 60 % of median) |\n"
        "|---|---|---:|---:|---:|---:|\n";
  const std::pair<const char*, const char*> variants[] = {{"com_acc", "fig2_dtw_com.png"},
                                                          {"com_acc,feet_acc:2", "fig2_dtw_com_feet.png"}};
  std::string images;
  for (const auto& [features, png] : variants) {
    DtwFeatureOptions fo;
    auto set = parseFeatureSet(features, "--features");
    if (!set) return set.error();
    fo.features = *set;
    fo.window = 4;
    Result<FeaturePair> f = dtwFeatures(defaultFeatureExtractor(), fo, a->skeleton, a->motion, b->skeleton, b->motion);
    if (!f) return f.error();
    Result<DtwResult> r = exactDtw(f->a, f->b);
    if (!r) return r.error();
    DtwImageOptions io;
    io.maxSize = ctx.quick() ? 160 : 200;
    const Tube tube = fullTube(static_cast<int>(f->a.rows()), static_cast<int>(f->b.rows()));
    if (Status s = ctx.writeImage(png, drawDtwImage(f->a, f->b, tube, r->path, io), out); !s) return s.error();
    const DiagonalCount d = countDiagonals(*f);
    md << "| `" << features << "` | " << f->a.rows() << " x " << f->b.rows() << " | " << fixedNumber(r->cost, 2)
       << " | " << r->path.size() << " | " << d.minima << " | " << d.dark << " |\n";
    images += ctx.image(png, std::string("DTW cost matrix, ") + features) + " ";
    out.commands.push_back(ctx.cli() + " dtw " + ctx.dataArg() + "/" + amcA + " " + ctx.dataArg() + "/" + amcB +
                           " --features " + features + " --algorithm exact --image-size " + std::to_string(io.maxSize) +
                           " --png " + ctx.outArg() + "/" + png);
  }
  md << "\n"
     << images << "\n\n"
     << "With the centre of mass alone every step matches every other step (a checkerboard of diagonals one step "
        "apart: left and right steps cannot be told apart, as in the paper's left picture); with the feet only steps "
        "of the same foot match, so the dark diagonals are one stride apart (the paper's right picture, five dark "
        "diagonals). The core test `DtwFigure2*` checks the spacing and the contrast.\n";
  out.markdown = md.str();
  out.data = {asf, amcA, amcB};
  return out;
}

}  // namespace

ReportSection comSection() {
  return {"com", "Centre-of-mass acceleration and flight phases (the paper's Figure 1)",
          "fig1_com_*.png and the flight phases of hop clips", runCom};
}

ReportSection dtwSection() {
  return {"dtw", "DTW cost matrices with and without the feet (the paper's Figure 2)",
          "fig2_dtw_com.png, fig2_dtw_com_feet.png and the path costs of two walks", runDtw};
}

}  // namespace mm::app
