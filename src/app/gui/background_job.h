// One piece of work of type T on a background thread (std::thread), polled by the UI thread once a frame:
// progress and stage are readable at any time, cancel() asks the work to stop at its next check, and the
// finished value (or its Error) is handed over exactly once with take(). All shared fields sit under one mutex;
// the work itself sees only its own inputs (captured by value), the ProgressFn and the CancelToken.
//
// start() never joins a running worker (that would freeze the window until it reaches a cancel check): it
// cancels it and returns false; the caller keeps its request and starts again once running() is false.
#pragma once

#include <algorithm>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/base/error.h"
#include "core/base/progress.h"

namespace mm::app {

template <class T>
class BackgroundJob {
 public:
  using Work = std::function<Result<T>(const ProgressFn&, const CancelToken&)>;

  BackgroundJob() = default;
  ~BackgroundJob() {
    cancel();
    wait();
  }
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  // Starts `work` unless a worker is still running (then cancels that one and returns false).
  bool start(std::string name, Work work) {
    if (running()) {
      cancel();
      return false;
    }
    wait();  // the previous worker has finished: joining is immediate
    auto token = std::make_shared<CancelToken>();
    {
      std::lock_guard lock(mutex_);
      cancel_ = token;
      name_ = std::move(name);
      running_ = true;
      progress_ = 0.0;
      stage_ = "starting";
      result_.reset();
    }
    thread_ = std::thread([this, work = std::move(work), token] {
      ProgressFn report = [this](double f, const std::string& stage) {
        std::lock_guard lock(mutex_);
        progress_ = std::clamp(f, 0.0, 1.0);
        stage_ = stage;
      };
      Result<T> out = makeError("cancelled");
      try {
        out = work(report, *token);
        if (out && (*token)()) out = makeError("cancelled");
      } catch (const std::exception& e) {
        out = makeError(this->name() + " failed: " + e.what());
      }
      std::lock_guard lock(mutex_);
      result_ = std::move(out);
      running_ = false;
      progress_ = 1.0;
    });
    return true;
  }

  void cancel() {
    std::lock_guard lock(mutex_);
    if (cancel_) cancel_->cancelled = true;
  }
  // Blocks until the worker ends (headless runs, shutdown).
  void wait() {
    if (thread_.joinable()) thread_.join();
  }

  bool running() const {
    std::lock_guard lock(mutex_);
    return running_;
  }
  double progress() const {
    std::lock_guard lock(mutex_);
    return progress_;
  }
  std::string stage() const {
    std::lock_guard lock(mutex_);
    return stage_;
  }
  std::string name() const {
    std::lock_guard lock(mutex_);
    return name_;
  }
  // The finished result, once (nullopt while running or after it was taken).
  std::optional<Result<T>> take() {
    std::lock_guard lock(mutex_);
    if (running_ || !result_) return std::nullopt;
    std::optional<Result<T>> out = std::move(result_);
    result_.reset();
    return out;
  }

 private:
  mutable std::mutex mutex_;
  std::thread thread_;
  std::shared_ptr<CancelToken> cancel_;
  std::string name_;
  bool running_ = false;
  double progress_ = 0.0;
  std::string stage_;
  std::optional<Result<T>> result_;
};

}  // namespace mm::app
