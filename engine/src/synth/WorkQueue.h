#pragma once
// A bounded queue of jobs run by a few worker threads, for encoding and writing files
// while the next frame renders. submit() blocks while the queue is full (frames are
// never dropped); the first exception of a job is rethrown by the next submit() or by
// finish(). Internal to the synth module.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace hf::synth::detail {

class WorkQueue {
 public:
  WorkQueue(int threads, std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {
    for (int i = 0; i < (threads < 1 ? 1 : threads); ++i) workers_.emplace_back([this] { loop(); });
  }
  WorkQueue(const WorkQueue&) = delete;
  WorkQueue& operator=(const WorkQueue&) = delete;
  ~WorkQueue() {
    try {
      finish();
    } catch (...) {  // destructors never throw; finish() already reported it to whoever called it
    }
  }

  void submit(std::function<void()> job) {
    std::unique_lock lock(mutex_);
    notFull_.wait(lock, [&] { return jobs_.size() < capacity_ || error_; });
    rethrowLocked();
    jobs_.push_back(std::move(job));
    notEmpty_.notify_one();
  }

  /// Runs every queued job, stops the workers and rethrows the first job error.
  void finish() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    notEmpty_.notify_all();
    for (std::thread& worker : workers_)
      if (worker.joinable()) worker.join();
    std::lock_guard lock(mutex_);
    rethrowLocked();
  }

 private:
  void rethrowLocked() {
    if (error_ && !reported_) {
      reported_ = true;
      std::rethrow_exception(error_);
    }
  }

  void loop() {
    for (;;) {
      std::function<void()> job;
      {
        std::unique_lock lock(mutex_);
        notEmpty_.wait(lock, [&] { return !jobs_.empty() || stopping_; });
        if (jobs_.empty()) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
        notFull_.notify_one();
      }
      try {
        job();
      } catch (...) {
        std::lock_guard lock(mutex_);
        if (!error_) error_ = std::current_exception();
        notFull_.notify_all();
      }
    }
  }

  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable notEmpty_, notFull_;
  std::deque<std::function<void()>> jobs_;
  std::exception_ptr error_;
  bool reported_ = false;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace hf::synth::detail
