#pragma once
// DetectionController: the GUI thread's handle on the detection worker (the Detect
// mode's counterpart of ui/engine/EngineController). It owns the worker's thread, keeps
// the newest results (so a view shown later, or a screenshot, finds them) and re-emits
// the worker's signals on the GUI thread. Commands return at once; results arrive as
// signals.
//
//   DetectionController detection;
//   connect(&detection, &DetectionController::frameReady, view, &DetectionView::showFrame);
//   detection.open({.forest = "trees/", .location = "synth:tiny"});
//   detection.play();

#include <QObject>
#include <QThread>
#include <memory>
#include <optional>

#include "ui/detect/DetectionTypes.h"
#include "ui/engine/FrameGate.h"

namespace hf::ui {

class DetectionWorker;

class DetectionController : public QObject {
  Q_OBJECT

 public:
  explicit DetectionController(QObject* parent = nullptr);
  /// Interrupts a waiting live read, stops the worker thread and closes the session.
  ~DetectionController() override;

  void open(const DetectOpenRequest& request) { emit commandOpen(request); }
  void close() { emit commandClose(); }
  /// Detects in `frames` frames (0: until the end or pause()).
  void play(qint64 frames = 0) { emit commandPlay(frames); }
  void pause() { emit commandPause(); }
  void step() { emit commandStep(); }
  void seek(qint64 frame) { emit commandSeek(frame); }
  void setSpeed(double speed) { emit commandSpeed(speed); }
  /// Minimum normalised vote mass of a detection, in [0, 1]; from the next frame on.
  void setThreshold(float threshold) { emit commandThreshold(threshold); }
  /// Tree depth (root = 1; 0 = the leaves); from the next frame on.
  void setDepth(int depth) { emit commandDepth(depth); }
  /// Pixel stride (>= 1); from the next frame on.
  void setStride(int stride) { emit commandStride(stride); }
  void setOrientation(const OrientationChoice& choice) { emit commandOrientation(choice); }
  void setProjections(bool on) { emit commandProjections(on); }
  void setCells(const HoughCellRequest& request) { emit commandCells(request); }

  bool isOpen() const { return info_.has_value(); }
  bool isPlaying() const { return playing_; }
  const std::optional<DetectionInfo>& info() const { return info_; }
  const DetectionFramePtr& current() const { return current_; }
  const PlaybackStats& stats() const { return stats_; }

 signals:
  // Results, on the GUI thread.
  void opened(const hf::ui::DetectionInfo& info);
  void closed();
  void frameReady(const hf::ui::DetectionFramePtr& frame, const hf::ui::PlaybackStats& stats);
  void optionsChanged(const hf::ui::DetectionInfo& info);
  void playbackChanged(bool playing);
  void playbackStopped(qint64 framesPlayed, bool atEnd);
  void failed(hf::ErrorKind kind, const QString& message);

  // Commands, connected to the worker (queued); call the methods above instead.
  void commandOpen(const hf::ui::DetectOpenRequest& request);
  void commandClose();
  void commandPlay(qint64 frames);
  void commandPause();
  void commandStep();
  void commandSeek(qint64 frame);
  void commandSpeed(double speed);
  void commandThreshold(float threshold);
  void commandDepth(int depth);
  void commandStride(int stride);
  void commandOrientation(const hf::ui::OrientationChoice& choice);
  void commandProjections(bool on);
  void commandCells(const hf::ui::HoughCellRequest& request);

 private:
  QThread thread_;
  std::shared_ptr<FrameGate> gate_ = std::make_shared<FrameGate>();
  DetectionWorker* worker_ = nullptr;  // lives on thread_, deleted there when it finishes
  std::optional<DetectionInfo> info_;
  DetectionFramePtr current_;
  PlaybackStats stats_;
  bool playing_ = false;
};

}  // namespace hf::ui
