#pragma once
// ProgressBar: turns hf::Progress reports into terminal output.
//
// On a terminal it redraws one line, `stage [#########.........] 42% ETA 0:13`, at most
// ten times a second. Elsewhere (a log file, CI) it writes plain lines, one when the work
// crosses a tenth of the whole or at most every few seconds, so logs stay short. Reports
// may come from any thread.

#include <functional>
#include <mutex>
#include <ostream>
#include <string>

#include "hf/core/Progress.h"

namespace hf::cli {

class ProgressBar {
 public:
  /// Monotonic seconds; tests pass a fake clock.
  using Clock = std::function<double()>;

  /// Seconds between redraws on a terminal (10 Hz).
  static constexpr double kTerminalInterval = 0.1;
  /// Seconds between plain lines when the work is slow to cross the next tenth.
  static constexpr double kPlainInterval = 5.0;

  /// Draws on `out`: a redrawn bar when `terminal`, else plain lines.
  ProgressBar(std::ostream& out, bool terminal, Clock clock = {});
  /// Finishes the line if it is still open; never throws.
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// A callback for hf::Progress; this bar must outlive every report through it.
  Progress::Callback callback();
  /// Shows a report, unless it comes too soon after the previous one.
  void report(const ProgressReport& report);
  /// Shows the last report in full and ends the terminal line; later reports are ignored.
  void finish();

  /// "0:13", "12:05", "1:02:03"; "--:--" for a negative (unknown) duration.
  static std::string formatDuration(double seconds);
  /// The terminal line for a report: `stage [#####.....] 42% ETA 0:13`, bar `width` cells.
  static std::string renderLine(const ProgressReport& report, int width = 30);
  /// A plain line for a report: `stage: 42% (elapsed 0:05, ETA 0:13)`.
  static std::string renderPlain(const ProgressReport& report);

 private:
  void draw(const ProgressReport& report);

  std::mutex mutex_;
  std::ostream& out_;
  bool terminal_;
  Clock clock_;
  ProgressReport last_;
  bool haveReport_ = false;
  bool drawn_ = false;
  bool lineOpen_ = false;
  bool finished_ = false;
  double lastDrawTime_ = 0.0;
  int lastTenth_ = -1;
  double lastFraction_ = -1.0;
  std::string lastStage_;
};

}  // namespace hf::cli
