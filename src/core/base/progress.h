// Progress reporting and cancellation for long work (model building), safe to poll from another thread.
#pragma once

#include <atomic>
#include <functional>
#include <string>

namespace mm {

// Called with a fraction in [0, 1] and what is being done; may be called from a worker thread.
using ProgressFn = std::function<void(double fraction, const std::string& stage)>;

struct CancelToken {
  std::atomic<bool> cancelled{false};
  bool operator()() const { return cancelled.load(std::memory_order_relaxed); }
};

}  // namespace mm
