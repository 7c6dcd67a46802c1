#include "hf/core/Progress.h"

#include <algorithm>

#include "hf/core/Error.h"

namespace hf {

struct Progress::State {
  std::mutex mutex;
  Callback callback;
  double fraction = 0.0;
  std::string stage;
  std::atomic<bool> cancelled{false};
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
};

Progress::Progress(Callback callback) : state_(std::make_shared<State>()) {
  state_->callback = std::move(callback);
}

Progress::Progress(std::shared_ptr<State> state, double begin, double span, std::string label)
    : state_(std::move(state)), begin_(begin), span_(span), label_(std::move(label)) {}

Progress Progress::portion(double begin, double end, const std::string& stage) const {
  begin = std::clamp(begin, 0.0, 1.0);
  end = std::clamp(end, begin, 1.0);
  std::string label = label_.empty() ? stage : (stage.empty() ? label_ : label_ + " / " + stage);
  Progress child(state_, begin_ + span_ * begin, span_ * (end - begin), std::move(label));
  if (!child.label_.empty()) {
    std::lock_guard lock(state_->mutex);
    state_->stage = child.label_;
  }
  return child;
}

void Progress::update(double fraction) const {
  const double whole = begin_ + span_ * std::clamp(fraction, 0.0, 1.0);
  {
    std::lock_guard lock(state_->mutex);
    state_->fraction = std::max(state_->fraction, whole);
    if (!label_.empty() && state_->stage.rfind(label_, 0) != 0) state_->stage = label_;
  }
  publish();
}

void Progress::setStage(const std::string& stage) const {
  {
    std::lock_guard lock(state_->mutex);
    state_->stage = label_.empty() ? stage : (stage.empty() ? label_ : label_ + " / " + stage);
  }
  publish();
}

void Progress::cancel() const {
  state_->cancelled = true;
  publish();
}

bool Progress::cancelled() const { return state_->cancelled.load(); }

void Progress::throwIfCancelled() const {
  if (cancelled()) throw Cancelled();
}

ProgressReport Progress::report() const {
  ProgressReport report;
  {
    std::lock_guard lock(state_->mutex);
    report.fraction = state_->fraction;
    report.stage = state_->stage;
  }
  report.cancelled = state_->cancelled.load();
  report.elapsedSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - state_->start).count();
  // Too early an estimate is noise; wait for 1% of the work.
  if (report.fraction >= 0.01 && report.fraction < 1.0)
    report.etaSeconds = report.elapsedSeconds * (1.0 - report.fraction) / report.fraction;
  else if (report.fraction >= 1.0)
    report.etaSeconds = 0.0;
  return report;
}

void Progress::publish() const {
  Callback callback;
  {
    std::lock_guard lock(state_->mutex);
    callback = state_->callback;
  }
  if (callback) callback(report());
}

}  // namespace hf
