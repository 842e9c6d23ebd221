// Independent items of a batch job (the model build's cells) on a few threads. Results go to per-item slots, so
// they do not depend on the number of threads or on the order in which the items finish.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace mm {

// Threads for `items` independent items when `requested` are asked for (0: one per hardware thread), at least 1.
inline int workerCount(int requested, std::size_t items) {
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t wanted = requested > 0 ? static_cast<std::size_t>(requested) : hardware;
  return static_cast<int>(std::max<std::size_t>(1, std::min(wanted, items)));
}

// Threads for a build that runs beside an interactive thread (the app's UI): one per hardware thread but one,
// at least 1, so that the window keeps a core of its own.
inline int backgroundWorkerCount() { return static_cast<int>(std::max(2u, std::thread::hardware_concurrency()) - 1); }

// Calls f(i) once for every i in [0, n) on `threads` threads (the calling thread is one of them) and returns
// when all calls are done. Items are handed out in increasing order. The first exception thrown stops the
// handing out and is rethrown here after every thread has finished.
template <class F>
void parallelFor(std::size_t n, int threads, F&& f) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        f(i);
      } catch (...) {
        std::lock_guard lock(failureMutex);
        if (!failure) failure = std::current_exception();
        next.store(n);
      }
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads && static_cast<std::size_t>(t) < n; ++t) helpers.emplace_back(work);
  work();
  for (std::thread& h : helpers) h.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace mm
