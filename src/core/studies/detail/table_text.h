// Small text helpers of the study tables (error tables, decomposition and hold-out reports): numbers with a fixed
// count of decimals, rank lists as "60 x 62 x 3". Private to studies/.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "core/tensor/tensor.h"

namespace mm::detail {

// v with `digits` decimals ("%.*f").
inline std::string fixedText(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// The ranks joined by `sep`: "60 x 62 x 3".
inline std::string dimsText(const std::vector<int>& r, const char* sep = " x ") {
  std::string s;
  for (size_t k = 0; k < r.size(); ++k) {
    if (k) s += sep;
    s += std::to_string(r[k]);
  }
  return s;
}

// Tensor dimensions as ints (they are small: ranks and mode sizes).
inline std::vector<int> toInts(const TensorDims& d) {
  std::vector<int> v;
  for (Eigen::Index x : d) v.push_back(static_cast<int>(x));
  return v;
}

}  // namespace mm::detail
