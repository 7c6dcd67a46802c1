#pragma once
// How long playback waits between two frames: the source's own frame interval divided by
// the speed, so 1x plays a recording at the rate it was recorded.

#include <algorithm>
#include <cmath>

namespace hf::ui {

/// Speed value meaning "as fast as the engine goes".
inline constexpr double kFastestSpeed = 0.0;

/// Milliseconds to wait after a frame at `timestamp` (seconds) that followed one at
/// `previousTimestamp`, at `speed` (x real time; kFastestSpeed or less: 0). An interval
/// that is missing, negative or over a second (a gap, a seek) counts as 1/30 s.
inline int playbackIntervalMs(double previousTimestamp, double timestamp, double speed) {
  if (!(speed > 0.0)) return 0;
  double interval = timestamp - previousTimestamp;
  if (!std::isfinite(interval) || interval <= 0.0 || interval > 1.0) interval = 1.0 / 30.0;
  return int(std::lround(std::min(interval / speed, 10.0) * 1000.0));
}

}  // namespace hf::ui
