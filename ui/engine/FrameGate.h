#pragma once
// FrameGate: lets the engine worker hand the display a frame only when the display has
// finished drawing the previous one (RTAB-Map's _processingOdometry). The worker never
// waits on it: a frame that finds the gate closed is simply not shown, so a slow display
// never slows the engine (and never the writer, which is inside the engine's step).

#include <atomic>

namespace hf::ui {

class FrameGate {
 public:
  /// Worker side: true (and the gate closes) when the display is free for a new frame.
  bool tryAcquire() {
    bool expected = false;
    return busy_.compare_exchange_strong(expected, true, std::memory_order_acq_rel);
  }
  /// Worker side: closes the gate for a frame that must be shown (the last before a
  /// pause, an edit's result), whether or not the display is busy.
  void force() { busy_.store(true, std::memory_order_release); }
  /// Display side: the frame handed over is drawn; the next one may come.
  void release() { busy_.store(false, std::memory_order_release); }
  bool busy() const { return busy_.load(std::memory_order_acquire); }

 private:
  std::atomic<bool> busy_{false};
};

}  // namespace hf::ui
