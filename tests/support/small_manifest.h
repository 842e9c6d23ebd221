// A small real data set for model tests: 2 actors (bd, bk) x 1 style x 2 repetitions of HDM05
// rotateArmsBothBackward1Reps (about 23 frames each at 30 Hz), aligned on kinematic features.
#pragma once

#include <string>

#include "core/dataset/manifest.h"
#include "support/test_data.h"

namespace mm::test {

inline Manifest rotateArmsManifest(Representation rep = Representation::kEuler,
                                   Arrangement arr = Arrangement::kFrameDof,
                                   AlignmentMethod align = AlignmentMethod::kDtw) {
  Manifest m;
  m.name = "test-rotate-arms";
  m.dataRoot = dataRoot();
  m.modes = {{"actor", {"bd", "bk"}}, {"style", {"rotateArms"}}, {"repetition", {"1", "2"}}};
  const char* files[2][2] = {
      {"HDM_bd_rotateArmsBothBackward1Reps_001_120.amc", "HDM_bd_rotateArmsBothBackward1Reps_002_120.amc"},
      {"HDM_bk_rotateArmsBothBackward1Reps_005_120.amc", "HDM_bk_rotateArmsBothBackward1Reps_006_120.amc"}};
  const char* asf[2] = {"hdm05/asf/HDM_bd.asf", "hdm05/asf/HDM_bk.asf"};
  for (int a = 0; a < 2; ++a)
    for (int r = 0; r < 2; ++r) {
      ManifestCell c;
      c.at = {a, 0, r};
      c.motion = std::string("hdm05/amc/rotateArmsBothBackward1Reps/") + files[a][r];
      c.skeleton = asf[a];
      m.cells.push_back(c);
    }
  m.reference = {0, 0, 0};
  m.representation = rep;
  m.arrangement = arr;
  m.alignment.method = align;
  m.alignment.features = "feet_acc:2,hands_acc";
  return m;
}

}  // namespace mm::test
