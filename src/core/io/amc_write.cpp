// Motion -> AMC text. See writeAmc in amc.h.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/io/amc.h"

namespace mm {

Status checkMotion(const Skeleton& skeleton, const Motion& motion) {
  if (motion.values.cols() != skeleton.dofCount())
    return makeError("motion has " + std::to_string(motion.values.cols()) + " values per frame; skeleton '" +
                     skeleton.name + "' expects " + std::to_string(skeleton.dofCount()));
  if (!motion.values.allFinite()) return makeError("motion contains NaN or infinite values");
  // Every value must also stay finite in the file's units (degrees, ASF length units): 1e307 radians is a finite
  // double but an infinite number of degrees, which writeAmc would print as "inf" (found by amc_fuzz).
  if (motion.frameCount() == 0) return okStatus();
  const double toDeg = 180.0 / std::numbers::pi;
  const double toUnits = 1.0 / skeleton.lengthToMetres;
  for (const Joint& j : skeleton.joints) {
    for (size_t k = 0; k < j.channels.size(); ++k) {
      const double scale = isRotation(j.channels[k]) ? toDeg : toUnits;
      const double biggest = motion.values.col(j.firstDof + static_cast<int>(k)).cwiseAbs().maxCoeff();
      if (!std::isfinite(biggest * scale)) {
        char value[32];
        std::snprintf(value, sizeof value, "%.3g", biggest);
        std::string msg = "bone '";
        msg += j.name;
        msg += "': a value (";
        msg += value;
        msg += ") is too large to write in the file's units (degrees or ASF lengths)";
        return makeError(msg);
      }
    }
  }
  return okStatus();
}

std::string writeAmc(const Skeleton& skeleton, const Motion& motion) {
  const double toDeg = 180.0 / std::numbers::pi;
  const double toUnits = 1.0 / skeleton.lengthToMetres;
  std::string out;
  out.reserve(static_cast<size_t>(motion.frameCount()) * static_cast<size_t>(skeleton.dofCount()) * 14 + 256);
  out += "#!OML:ASF ";
  out += skeleton.name.empty() ? "skeleton" : skeleton.name;
  out += "\n# written by modemorph\n:FULLY-SPECIFIED\n:DEGREES\n";
  char buf[64];
  for (int f = 0; f < motion.frameCount(); ++f) {
    const double* row = motion.values.row(f).data();
    auto r = std::to_chars(buf, buf + sizeof buf, f + 1);
    out.append(buf, r.ptr);
    out += '\n';
    for (const Joint& j : skeleton.joints) {
      if (j.channels.empty()) continue;
      out += j.name;
      for (size_t k = 0; k < j.channels.size(); ++k) {
        double v = row[j.firstDof + static_cast<int>(k)] * (isRotation(j.channels[k]) ? toDeg : toUnits);
        if (v == 0.0) v = 0.0;  // no "-0"
        out += ' ';
        auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 12);
        out.append(buf, res.ptr);
      }
      out += '\n';
    }
  }
  return out;
}

}  // namespace mm
