#pragma once
// EngineWorker: the window's annotation session, on a worker thread. It owns the
// session::AnnotationSession (thread-confined: every call happens in this object's
// thread), takes commands through queued slots and answers with immutable snapshots
// through signals. Playback is a timer on this thread, so commands (pause, seek, a box
// edit, a render) are handled between two frames. Engine errors never escape: they
// become failed(kind, message) and playback stops.
//
// The display gets a frame only when the gate says it has drawn the previous one
// (FrameGate); the writer is inside the session's step and never loses a frame.

#include <QObject>
#include <QString>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>

#include "ui/engine/EngineTypes.h"
#include "ui/engine/FrameGate.h"
#include "ui/engine/ReviewTypes.h"

class QTimer;

namespace hf::ui {

class EngineWorker : public QObject {
  Q_OBJECT

 public:
  explicit EngineWorker(std::shared_ptr<FrameGate> gate, QObject* parent = nullptr);
  ~EngineWorker() override;

  /// Thread-safe: makes a live source's waiting read return at once (closing, quitting).
  void interruptSource();

 public slots:
  /// Closes what is open and opens the request's source and project.
  void open(const hf::ui::OpenRequest& request);
  /// Stops writing (waiting for queued frames) and closes the session.
  void close();
  /// Plays `frames` frames (0: until the end or pause()).
  void play(qint64 frames);
  void pause();
  /// Processes one frame and shows it.
  void step();
  /// The next frame is source frame `frame`; when paused it is processed and shown.
  void seek(qint64 frame);
  /// Playback speed, x real time (kFastestSpeed: as fast as the engine goes).
  void setSpeed(double speed);
  /// Clears the reconstruction (after tracking is lost); when paused the next frame starts it.
  void reset();
  void setBox(const hf::annotate::WorldBox& box);
  void removeBox(int id);
  void placeBoxAtClick(const hf::ui::PlaceRequest& request);
  /// Places a box at a pixel of any view of the model without adding it: placementFound().
  void placeInView(const hf::ui::PlaceInViewRequest& request);
  /// Annotated frames from the next one on go to the dataset folder `folder`.
  void startWriting(const QString& folder);
  void stopWriting();
  /// Renders the model from a free viewpoint; requests that pile up are merged (newest
  /// wins). Every request that is rendered is answered, with null images when there is no
  /// model yet or the render failed.
  void render(const hf::ui::RenderRequest& request);
  /// Review: makes the request's boxes hold from its fromFrame on and writes its frames
  /// (none: every frame written so far) again (AnnotationSession::setBoxFrom, rewrite;
  /// each frame is its own rewrite, so frames done stay written), one frame per turn of this thread's
  /// event loop, so cancelRewrite() and other commands are handled between two frames.
  /// Playback pauses; rewriteProgress after each frame, rewriteFinished at the end.
  void rewriteFrames(const hf::ui::RewriteRequest& request);
  /// Answers writtenFramesListed() with the source frames written so far (ascending).
  void listWrittenFrames();
  /// Stops a re-write after the frame being written; the frames done stay written.
  void cancelRewrite();
  /// Refine: aligns `box` to the model (AnnotationSession::refineBox) without changing
  /// it: refined() carries the refined box, its fitness and RMSE for the user to accept.
  void refineBox(const hf::annotate::WorldBox& box);

 signals:
  void opened(const hf::ui::SourceInfo& info);
  void closed();
  void snapshotReady(const hf::ui::SnapshotPtr& snapshot, const hf::ui::PlaybackStats& stats);
  void volumeChanged(const hf::ui::VolumeInfo& volume);
  void rendered(const hf::ui::RenderPtr& images, quint64 requestId);
  void placed(const hf::annotate::PlacementResult& placement);
  void placementFound(const hf::annotate::PlacementResult& placement);
  /// A setBox() or removeBox() was handled (after its snapshot, or its error).
  void editApplied();
  void playbackChanged(bool playing);
  /// Playback ended: `framesPlayed` since play(), `atEnd` when the source ran out.
  void playbackStopped(qint64 framesPlayed, bool atEnd);
  void writerChanged(const hf::session::WriterStatus& status);
  void failed(hf::ErrorKind kind, const QString& message);
  void rewriteProgress(const hf::ui::RewriteProgress& progress);
  /// A re-write ended: `done` of `total` frames written again; `cancelled` when stopped
  /// early (by cancelRewrite() or an error, which came as failed()).
  void rewriteFinished(qint64 done, qint64 total, bool cancelled);
  void refined(const hf::ui::RefineOutcome& outcome);
  void writtenFramesListed(const QList<qint64>& sourceFrames);

 private:
  void advance();
  bool stepOnce(bool show);
  void publish(const session::AnnotationSnapshot& snapshot, bool force);
  void publishVolume();
  void stopPlayback(bool atEnd);
  void renderNewest();
  void closeSession();
  void rewriteNext();
  void finishRewrite(bool cancelled);
  bool requireSession(const char* what);
  template <class Work>
  void guarded(Work&& work);

  std::shared_ptr<FrameGate> gate_;
  std::unique_ptr<session::AnnotationSession> session_;
  std::mutex sourceMutex_;             // guards source_ against interruptSource()
  io::FrameSource* source_ = nullptr;  // the session's source
  QTimer* timer_ = nullptr;
  bool playing_ = false;
  std::int64_t playLimit_ = 0, played_ = 0;
  double speed_ = 1.0;
  std::optional<double> lastTimestamp_;
  PlaybackStats stats_;
  std::deque<std::int64_t> stepTimesMs_;  // for the frame rate
  SnapshotPtr undelivered_;               // newest frame the display skipped
  std::optional<RenderRequest> pendingRender_;
  bool renderScheduled_ = false;
  std::optional<VolumeInfo> volume_;
  std::optional<Intrinsics> projectIntrinsics_;  // asked for at open, checked at the first frame
  std::deque<std::int64_t> rewriteQueue_;        // source frames still to re-write
  qint64 rewriteDone_ = 0, rewriteTotal_ = 0;
  bool rewriting_ = false;
};

}  // namespace hf::ui
