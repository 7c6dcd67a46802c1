#pragma once
// DetectionWorker: the window's detection session, on a worker thread (the detection
// counterpart of ui/engine/EngineWorker). It owns the session::DetectionSession
// (thread-confined: every call happens in this object's thread), takes commands through
// queued slots and answers with immutable frames through signals. Playback is a timer on
// this thread, so commands (pause, a slider moved, seek) are handled between two frames;
// option changes hold from the next frame on and never copy the trees again. Engine
// errors never escape: they become failed(kind, message) and playback stops.
//
// The display gets a frame only when the gate says it has drawn the previous one
// (FrameGate): a slow display drops frames, it never slows detection.

#include <QObject>
#include <QString>
#include <deque>
#include <memory>
#include <mutex>

#include "hf/io/FrameSource.h"
#include "ui/detect/DetectionTypes.h"
#include "ui/engine/FrameGate.h"

class QTimer;

namespace hf::ui {


class DetectionWorker : public QObject {
  Q_OBJECT

 public:
  explicit DetectionWorker(std::shared_ptr<FrameGate> gate, QObject* parent = nullptr);
  ~DetectionWorker() override;

  /// Thread-safe: makes a live source's waiting read return at once (closing, quitting).
  void interruptSource();

 public slots:
  /// Closes what is open, reads the forest and opens the source.
  void open(const hf::ui::DetectOpenRequest& request);
  void close();
  /// Detects in `frames` frames (0: until the end or pause()).
  void play(qint64 frames);
  void pause();
  /// Detects in the next frame and shows it.
  void step();
  /// The next frame is source frame `frame`; when paused it is detected and shown.
  void seek(qint64 frame);
  /// Playback speed, x real time (kFastestSpeed: as fast as detection goes).
  void setSpeed(double speed);
  void setThreshold(float threshold);
  void setDepth(int depth);
  void setStride(int stride);
  void setOrientation(const hf::ui::OrientationChoice& choice);
  /// Whether frames carry the Hough projections (the Hough dock is visible).
  void setProjections(bool on);
  /// Whether frames carry the cells above a threshold (the 3D Hough view is visible).
  void setCells(const hf::ui::HoughCellRequest& request);

 signals:
  void opened(const hf::ui::DetectionInfo& info);
  void closed();
  void frameReady(const hf::ui::DetectionFramePtr& frame, const hf::ui::PlaybackStats& stats);
  /// The detector's options changed (a slider); `info` holds them and the tree uploads.
  void optionsChanged(const hf::ui::DetectionInfo& info);
  void playbackChanged(bool playing);
  void playbackStopped(qint64 framesPlayed, bool atEnd);
  void failed(hf::ErrorKind kind, const QString& message);

 private:
  void advance();
  bool stepOnce(bool show);
  void publish(DetectionFramePtr frame, bool force);
  void stopPlayback(bool atEnd);
  void optionsApplied();
  void scheduleRefresh();
  void refresh();
  void closeSession();
  bool requireSession(const char* what);
  template <class Work>
  void guarded(Work&& work);

  std::shared_ptr<FrameGate> gate_;
  std::unique_ptr<session::DetectionSession> session_;
  io::FrameSource* source_ = nullptr;  // the session's, for interruptSource() from other threads
  std::mutex sourceMutex_;         // guards source_ against interruptSource()
  DetectionInfo info_;
  HoughCellRequest cells_;
  bool projections_ = false;
  bool refreshScheduled_ = false;
  int nextWaitMs_ = 0;  // until the next frame while playing
  QTimer* timer_ = nullptr;
  bool playing_ = false;
  std::int64_t playLimit_ = 0, played_ = 0;
  double speed_ = 1.0;
  std::optional<double> lastTimestamp_;
  std::optional<std::int64_t> lastFrameIndex_;
  PlaybackStats stats_;
  std::deque<std::int64_t> stepTimesMs_;  // for the frame rate
  DetectionFramePtr undelivered_;         // newest frame the display skipped
};

}  // namespace hf::ui
