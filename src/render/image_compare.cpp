#include "render/image_compare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace mm::render {

std::string ImageDiff::summary() const {
  if (!sameSize) return "the images differ in size";
  char buf[160];
  std::snprintf(buf, sizeof buf, "%d pixels differ (%.3f %% of the image), largest channel difference %d",
                differingPixels, 100.0 * differingShare, maxChannelDifference);
  return buf;
}

ImageDiff compareImages(const Image& expected, const Image& actual, int channelThreshold) {
  ImageDiff d;
  d.sameSize = expected.width == actual.width && expected.height == actual.height &&
               expected.pixels.size() == actual.pixels.size();
  if (!d.sameSize) return d;
  d.diff = Image(expected.width, expected.height);
  d.maxChannelDifference = 0;
  const size_t n = expected.pixels.size() / 3;
  for (size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (size_t c = 0; c < 3; ++c)
      worst = std::max(worst, std::abs(int(expected.pixels[3 * i + c]) - int(actual.pixels[3 * i + c])));
    d.maxChannelDifference = std::max(d.maxChannelDifference, worst);
    std::uint8_t* out = &d.diff.pixels[3 * i];
    if (worst > channelThreshold) {
      ++d.differingPixels;
      out[0] = 255, out[1] = 0, out[2] = 255;
    } else {
      for (size_t c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>(160 + expected.pixels[3 * i + c] * 95 / 255);
    }
  }
  d.differingShare = n > 0 ? static_cast<double>(d.differingPixels) / static_cast<double>(n) : 0.0;
  return d;
}

}  // namespace mm::render
