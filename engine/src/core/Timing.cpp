#include "hf/core/Timing.h"

#include <algorithm>
#include <cstdio>

namespace hf {

void StageTimings::add(const std::string& stage, double seconds) {
  std::lock_guard lock(mutex_);
  auto it = std::find_if(stages_.begin(), stages_.end(), [&](const StageTiming& s) { return s.name == stage; });
  if (it == stages_.end()) {
    stages_.push_back(StageTiming{stage, seconds, 1});
  } else {
    it->totalSeconds += seconds;
    ++it->calls;
  }
}

std::vector<StageTiming> StageTimings::stages() const {
  std::lock_guard lock(mutex_);
  return stages_;
}

double StageTimings::totalSeconds() const {
  std::lock_guard lock(mutex_);
  double total = 0.0;
  for (const auto& s : stages_) total += s.totalSeconds;
  return total;
}

void StageTimings::clear() {
  std::lock_guard lock(mutex_);
  stages_.clear();
}

std::string StageTimings::table() const {
  const auto all = stages();
  double total = 0.0;
  std::size_t width = 5;
  for (const auto& s : all) {
    total += s.totalSeconds;
    width = std::max(width, s.name.size());
  }
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-*s %8s %12s %10s %7s\n", int(width), "stage", "calls", "total ms",
                "mean ms", "share");
  out += line;
  for (const auto& s : all) {
    std::snprintf(line, sizeof line, "%-*s %8ld %12.3f %10.3f %6.1f%%\n", int(width), s.name.c_str(), s.calls,
                  1e3 * s.totalSeconds, s.meanMilliseconds(), total > 0 ? 100.0 * s.totalSeconds / total : 0.0);
    out += line;
  }
  return out;
}

void ScopedTimer::stop() noexcept {
  if (stopped_) return;
  stopped_ = true;
  if (timings_) {
    try {
      timings_->add(stage_, elapsedSeconds());
    } catch (...) {
      // Timing is best effort; never throw from a destructor.
    }
  }
}

double ScopedTimer::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace hf
