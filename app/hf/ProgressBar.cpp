#include "ProgressBar.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace hf::cli {
namespace {

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int percentOf(double fraction) { return int(std::floor(std::clamp(fraction, 0.0, 1.0) * 100.0)); }

std::string stageOf(const ProgressReport& report) {
  // A long nested stage would wrap the terminal line and break the redraw.
  constexpr std::size_t kMaxStage = 40;
  std::string stage = report.stage.empty() ? std::string("working") : report.stage;
  if (stage.size() > kMaxStage) stage = "..." + stage.substr(stage.size() - (kMaxStage - 3));
  return stage;
}

}  // namespace

ProgressBar::ProgressBar(std::ostream& out, bool terminal, Clock clock)
    : out_(out), terminal_(terminal), clock_(clock ? std::move(clock) : Clock(steadySeconds)) {}

ProgressBar::~ProgressBar() {
  try {
    finish();
  } catch (...) {
    // A destructor must not throw; a failed write of the last line is not worth dying for.
  }
}

Progress::Callback ProgressBar::callback() {
  return [this](const ProgressReport& progressReport) { report(progressReport); };
}

std::string ProgressBar::formatDuration(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds)) return "--:--";
  const long total = std::lround(seconds);
  char text[32];
  if (total >= 3600)
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", total / 3600, (total / 60) % 60, total % 60);
  else
    std::snprintf(text, sizeof text, "%ld:%02ld", total / 60, total % 60);
  return text;
}

std::string ProgressBar::renderLine(const ProgressReport& report, int width) {
  const double fraction = std::clamp(report.fraction, 0.0, 1.0);
  const int filled = std::min(width, int(std::floor(fraction * width)));
  std::string line = stageOf(report) + " [" + std::string(std::size_t(filled), '#') +
                     std::string(std::size_t(width - filled), '.') + "] " + std::to_string(percentOf(fraction)) + "%";
  line += fraction >= 1.0 ? " done in " + formatDuration(report.elapsedSeconds)
                          : " ETA " + formatDuration(report.etaSeconds);
  return line;
}

std::string ProgressBar::renderPlain(const ProgressReport& report) {
  std::string line = stageOf(report) + ": " + std::to_string(percentOf(report.fraction)) + "% (elapsed " +
                     formatDuration(report.elapsedSeconds);
  if (report.fraction < 1.0) line += ", ETA " + formatDuration(report.etaSeconds);
  return line + ")";
}

void ProgressBar::report(const ProgressReport& progressReport) {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  last_ = progressReport;
  haveReport_ = true;
  const double now = clock_();
  const int tenth = int(std::floor(std::clamp(progressReport.fraction, 0.0, 1.0) * 10.0));
  bool due;
  if (terminal_) {
    // Once at 100% the line stays as it is until finish(): "done in" must not flicker.
    due = !drawn_ || (progressReport.fraction >= 1.0 && lastFraction_ < 1.0) ||
          (now - lastDrawTime_ >= kTerminalInterval && lastFraction_ < 1.0);
  } else {
    due = !drawn_ || tenth > lastTenth_ ||
          (now - lastDrawTime_ >= kPlainInterval && progressReport.fraction > lastFraction_);
  }
  if (!due) return;
  lastDrawTime_ = now;
  lastTenth_ = tenth;
  draw(progressReport);
}

void ProgressBar::finish() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  // The last report may have been throttled away; show where the work really ended.
  if (haveReport_ && (last_.fraction != lastFraction_ || last_.stage != lastStage_)) draw(last_);
  if (lineOpen_) out_ << "\n";
  lineOpen_ = false;
  out_.flush();
}

void ProgressBar::draw(const ProgressReport& progressReport) {
  if (terminal_) {
    // \r returns to the start of the line, ESC[K clears what a longer line left behind.
    out_ << "\r" << renderLine(progressReport) << "\x1b[K";
    lineOpen_ = true;
  } else {
    out_ << renderPlain(progressReport) << "\n";
  }
  out_.flush();
  drawn_ = true;
  lastFraction_ = progressReport.fraction;
  lastStage_ = progressReport.stage;
}

}  // namespace hf::cli
