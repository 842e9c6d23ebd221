#include "app/gui/com_plot.h"

#include "app/shared/clip_files.h"
#include "core/plot/feature_plot.h"

namespace mm::app {

void makeComPlot(PlotsView& p, const Manifest& manifest, int cell, const std::string& title) {
  p.cell = cell;
  p.error.clear();
  p.flight.clear();
  p.flightPhases = 0;
  auto clip = loadCellClip(manifest, cell);
  if (!clip) {
    p.error = clip.error().what();
    return;
  }
  PhysicsOptions options;
  options.body.massKg = manifest.bodyMass;
  options.segmentMomenta = false;
  auto f = computePhysicsFeatures(clip->skeleton, clip->motion, options);
  if (!f) {
    p.error = f.error().what();
    return;
  }
  PlotOptions plot;
  plot.width = 800;
  plot.height = 360;
  plot.title = title;
  p.comPlot = plotComAcceleration(f->comAcceleration, f->fps, f->flight, plot);
  p.textureStale = true;
  p.duration = clip->motion.duration();
  p.flight = f->flight;
  p.flightPhases = static_cast<int>(f->flight.size());
}

}  // namespace mm::app
