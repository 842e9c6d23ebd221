// Per-frame CSV of the physics features:
//   frame,time,com_x,com_y,com_z,acc_x,acc_y,acc_z,L_x,L_y,L_z,flight
// frame: AMC numbering (first frame = 1); time in seconds from the first frame; com: whole-body CoM (world,
// metres); acc: CoM acceleration (world, m/s^2: gravity is -Y); L: whole-body angular momentum about the CoM in the
// root heading frame (kg m^2/s); flight: 1 inside a detected flight phase.
#pragma once

#include <filesystem>
#include <string>

#include "core/base/error.h"
#include "core/base/file_io.h"
#include "core/physics/physics_features.h"

namespace mm {

std::string featuresCsv(const PhysicsFeatures& features);

// Written atomically (writeFileAtomic).
Status writeFeaturesCsv(const std::filesystem::path& path, const PhysicsFeatures& features,
                        const WriteOptions& options = {});

}  // namespace mm
