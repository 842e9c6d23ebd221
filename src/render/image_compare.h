// Screenshot comparison with a tolerance, for golden images: a pixel differs when any channel differs by more
// than `channelThreshold`; two images match when the share of differing pixels is at most `maxDifferingShare`.
#pragma once

#include <string>

#include "core/plot/image.h"

namespace mm::render {

struct ImageTolerance {
  int channelThreshold = 16;         // 0..255 per channel
  double maxDifferingShare = 0.002;  // 0.2 % of the pixels
};

struct ImageDiff {
  bool sameSize = false;
  int differingPixels = 0;
  double differingShare = 1.0;  // differing / all pixels (1 when the sizes differ)
  int maxChannelDifference = 255;
  Image diff;  // the expected image faded, differing pixels in magenta (empty when the sizes differ)

  bool within(const ImageTolerance& t) const { return sameSize && differingShare <= t.maxDifferingShare; }
  std::string summary() const;
};

ImageDiff compareImages(const Image& expected, const Image& actual, int channelThreshold);

}  // namespace mm::render
