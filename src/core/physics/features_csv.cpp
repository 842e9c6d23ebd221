#include "core/physics/features_csv.h"

#include <cstdio>

namespace mm {

std::string featuresCsv(const PhysicsFeatures& f) {
  std::string out = "frame,time,com_x,com_y,com_z,acc_x,acc_y,acc_z,L_x,L_y,L_z,flight\n";
  const int n = static_cast<int>(f.com.rows());
  const std::vector<int> flags = flightFlags(f.flight, n);
  out.reserve(out.size() + static_cast<size_t>(n) * 110);
  char line[256];
  for (int i = 0; i < n; ++i) {
    std::snprintf(line, sizeof line, "%d,%.6f,%.6f,%.6f,%.6f,%.5f,%.5f,%.5f,%.6f,%.6f,%.6f,%d\n", i + 1, i / f.fps,
                  f.com(i, 0), f.com(i, 1), f.com(i, 2), f.comAcceleration(i, 0), f.comAcceleration(i, 1),
                  f.comAcceleration(i, 2), f.localAngularMomentum(i, 0), f.localAngularMomentum(i, 1),
                  f.localAngularMomentum(i, 2), flags[static_cast<size_t>(i)]);
    out += line;
  }
  return out;
}

Status writeFeaturesCsv(const std::filesystem::path& path, const PhysicsFeatures& features,
                        const WriteOptions& options) {
  return writeFileAtomic(path, featuresCsv(features), options);
}

}  // namespace mm
