// Differential libFuzzer target for the quaternion -> Euler conversion: the block conversion quaternionsToEuler
// (lane loops at the widest width this CPU has) must give what its plain twin quaternionsToEulerFrames gives (one
// quaternionToEuler per joint per frame), bit for bit, for any layouts, quaternions (unit or not, tiny, huge,
// near gimbal lock, infinite or NaN) and seed. NaN results only need to be NaN on both sides: the sign bit of a
// NaN carries no value, and the lane widths need not agree on it.
// Input: byte 0 the joint count (1-4), then per joint a count (1-3) and three axes, a seed flag, then doubles.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/motion/rotation_batch.h"
#include "core/motion/rotations.h"

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : p_(data), end_(data + size) {}
  bool empty() const { return p_ == end_; }
  std::uint8_t byte() { return p_ < end_ ? *p_++ : 0; }
  double number() {  // eight bytes as a double, or a small value from one byte when few are left
    if (end_ - p_ >= 8) {
      double d;
      std::memcpy(&d, p_, 8);
      p_ += 8;
      return d;
    }
    return (static_cast<int>(byte()) - 128) / 64.0;
  }

 private:
  const std::uint8_t* p_;
  const std::uint8_t* end_;
};

bool same(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const int joints = 1 + in.byte() % 4;
  std::vector<mm::RotationLayout> layouts(static_cast<size_t>(joints));
  int columns = 0;
  for (mm::RotationLayout& l : layouts) {
    l.count = 1 + in.byte() % 3;
    int previous = -1;
    for (int k = 0; k < 3; ++k) {
      int axis = in.byte() % 3;
      if (axis == previous) axis = (axis + 1) % 3;  // successive rotations never share an axis (rotationLayout)
      if (k < l.count) {
        l.axis[static_cast<size_t>(k)] = axis;
        l.column[static_cast<size_t>(k)] = columns++;
        previous = axis;
      }
    }
  }
  const bool seeded = in.byte() & 1;
  std::vector<double> seed(static_cast<size_t>(columns));
  for (double& s : seed) s = seeded ? in.number() : 0.0;
  std::vector<double> quats;
  while (!in.empty() && quats.size() < 4 * static_cast<size_t>(joints) * 64) quats.push_back(in.number());
  const int n = static_cast<int>(quats.size() / (4 * static_cast<size_t>(joints)));
  if (n == 0) return 0;
  const std::ptrdiff_t quatStride = 4 * joints;
  std::vector<double> block(static_cast<size_t>(n * columns), 0.0), plain(block.size(), 0.0);
  mm::EulerScratch scratch;
  const double* s = seeded ? seed.data() : nullptr;
  mm::quaternionsToEuler(layouts, quats.data(), quatStride, n, s, block.data(), columns, scratch);
  mm::quaternionsToEulerFrames(layouts, quats.data(), quatStride, n, s, plain.data(), columns);
  for (size_t i = 0; i < block.size(); ++i)
    if (!same(block[i], plain[i])) __builtin_trap();
  return 0;
}
