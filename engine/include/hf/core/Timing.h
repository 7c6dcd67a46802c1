#pragma once
// Named stage timings: ScopedTimer adds the wall time of a scope to a StageTimings
// table, which sums calls per stage (thread-safe). GPU stages must synchronise
// before the timer ends for the number to mean anything.

#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace hf {

struct StageTiming {
  std::string name;
  double totalSeconds = 0.0;
  long calls = 0;
  double meanMilliseconds() const { return calls ? 1e3 * totalSeconds / double(calls) : 0.0; }
};

class StageTimings {
 public:
  void add(const std::string& stage, double seconds);
  /// Stages in the order they were first reported.
  std::vector<StageTiming> stages() const;
  double totalSeconds() const;
  void clear();
  /// A fixed-width table: stage, calls, total ms, mean ms, share of the total.
  std::string table() const;

 private:
  mutable std::mutex mutex_;
  std::vector<StageTiming> stages_;
};

class ScopedTimer {
 public:
  /// Times until destruction; a null table makes the timer free.
  ScopedTimer(StageTimings* timings, std::string stage)
      : timings_(timings), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;
  ~ScopedTimer() { stop(); }
  /// Records now instead of at destruction; later calls do nothing.
  void stop() noexcept;
  double elapsedSeconds() const;

 private:
  StageTimings* timings_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
  bool stopped_ = false;
};

}  // namespace hf
