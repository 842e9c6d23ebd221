// One real clip of the data root (test_data.h) with its paired skeleton, for the tests that read a few.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "core/io/clip_io.h"
#include "support/test_data.h"

namespace mm::test {

// `rel` (e.g. "hdm05/amc/grabHighR/HDM_bd_grabHighR_001_120.amc") read with its ASF; a test failure and an empty
// clip when it cannot be read.
inline Clip loadRealClip(const std::string& rel) {
  const std::filesystem::path path = dataRoot() / rel;
  auto asf = pairedAsf(path);
  if (!asf.ok()) {
    ADD_FAILURE() << rel << ": " << asf.error().what();
    return {};
  }
  auto clip = loadAsfAmc(*asf, path);
  if (!clip.ok()) {
    ADD_FAILURE() << rel << ": " << clip.error().what();
    return {};
  }
  return std::move(*clip);
}

}  // namespace mm::test
