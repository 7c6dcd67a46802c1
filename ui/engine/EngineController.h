#pragma once
// EngineController: the GUI thread's handle on the engine worker. It owns the worker's
// QThread, forwards commands to it as queued signals, keeps the newest results (so a
// widget created later, or a screenshot, finds them) and re-emits the worker's signals
// on the GUI thread. Commands return at once; their results arrive as signals.
//
//   EngineController engine;
//   connect(&engine, &EngineController::snapshotReady, view, &RgbView::show);
//   engine.open({.location = "synth:tiny"});
//   engine.play();

#include <QObject>
#include <QThread>
#include <memory>
#include <optional>

#include "ui/engine/EngineTypes.h"
#include "ui/engine/FrameGate.h"
#include "ui/engine/ReviewTypes.h"

namespace hf::ui {

class EngineWorker;

class EngineController : public QObject {
  Q_OBJECT

 public:
  explicit EngineController(QObject* parent = nullptr);
  /// Interrupts a waiting live read, stops the worker thread and closes the session.
  ~EngineController() override;

  void open(const OpenRequest& request) { emit commandOpen(request); }
  void close() { emit commandClose(); }
  /// Plays `frames` frames (0: until the end or pause()).
  void play(qint64 frames = 0) { emit commandPlay(frames); }
  void pause() { emit commandPause(); }
  void step() { emit commandStep(); }
  void seek(qint64 frame) { emit commandSeek(frame); }
  /// x real time; kFastestSpeed (0): as fast as the engine goes.
  void setSpeed(double speed) { emit commandSpeed(speed); }
  void reset() { emit commandReset(); }
  void setBox(const annotate::WorldBox& box) { emit commandSetBox(box); }
  void removeBox(int id) { emit commandRemoveBox(id); }
  void placeBoxAtClick(const PlaceRequest& request) { emit commandPlace(request); }
  void placeInView(const PlaceInViewRequest& request) { emit commandPlaceInView(request); }
  void startWriting(const QString& folder) { emit commandStartWriting(folder); }
  void stopWriting() { emit commandStopWriting(); }
  /// Review: writes `request.frames` (none: all written so far) again with `request.boxes` holding from
  /// `request.fromFrame` on; rewriteProgress / rewriteFinished report it.
  void rewriteFrames(const RewriteRequest& request) { emit commandRewrite(request); }
  /// Asks for the source frames written so far: writtenFramesListed() answers.
  void listWrittenFrames() { emit commandListWritten(); }
  /// Stops a re-write between two frames.
  void cancelRewrite() { emit commandCancelRewrite(); }
  /// Refine: asks for `box` aligned to the model; refined() answers (the box is not changed).
  void refineBox(const annotate::WorldBox& box) { emit commandRefine(box); }
  bool isRewriting() const { return rewriting_; }
  /// Asks for a free-view render; returns the id that rendered() will carry.
  quint64 render(const Pose& worldFromCamera, const Intrinsics& intrinsics);

  bool isOpen() const { return source_.has_value(); }
  bool isPlaying() const { return playing_; }
  const std::optional<SourceInfo>& source() const { return source_; }
  const SnapshotPtr& current() const { return current_; }
  const PlaybackStats& stats() const { return stats_; }
  const session::WriterStatus& writer() const { return writer_; }
  const std::optional<VolumeInfo>& volume() const { return volume_; }

 signals:
  // Results, on the GUI thread.
  void opened(const hf::ui::SourceInfo& info);
  void closed();
  void snapshotReady(const hf::ui::SnapshotPtr& snapshot, const hf::ui::PlaybackStats& stats);
  void volumeChanged(const hf::ui::VolumeInfo& volume);
  void rendered(const hf::ui::RenderPtr& images, quint64 requestId);
  void placed(const hf::annotate::PlacementResult& placement);
  void placementFound(const hf::annotate::PlacementResult& placement);
  void editApplied();
  void playbackChanged(bool playing);
  void playbackStopped(qint64 framesPlayed, bool atEnd);
  void writerChanged(const hf::session::WriterStatus& status);
  void failed(hf::ErrorKind kind, const QString& message);
  void rewriteProgress(const hf::ui::RewriteProgress& progress);
  void rewriteFinished(qint64 done, qint64 total, bool cancelled);
  void refined(const hf::ui::RefineOutcome& outcome);
  void writtenFramesListed(const QList<qint64>& sourceFrames);

  // Commands, connected to the worker (queued); call the methods above instead.
  void commandOpen(const hf::ui::OpenRequest& request);
  void commandClose();
  void commandPlay(qint64 frames);
  void commandPause();
  void commandStep();
  void commandSeek(qint64 frame);
  void commandSpeed(double speed);
  void commandReset();
  void commandSetBox(const hf::annotate::WorldBox& box);
  void commandRemoveBox(int id);
  void commandPlace(const hf::ui::PlaceRequest& request);
  void commandPlaceInView(const hf::ui::PlaceInViewRequest& request);
  void commandStartWriting(const QString& folder);
  void commandStopWriting();
  void commandRender(const hf::ui::RenderRequest& request);
  void commandRewrite(const hf::ui::RewriteRequest& request);
  void commandCancelRewrite();
  void commandListWritten();
  void commandRefine(const hf::annotate::WorldBox& box);

 private:
  void connectCommands();
  void connectResults();

  QThread thread_;
  std::shared_ptr<FrameGate> gate_ = std::make_shared<FrameGate>();
  EngineWorker* worker_ = nullptr;  // lives on thread_, deleted there when it finishes
  std::optional<SourceInfo> source_;
  SnapshotPtr current_;
  PlaybackStats stats_;
  session::WriterStatus writer_;
  std::optional<VolumeInfo> volume_;
  bool playing_ = false;
  bool rewriting_ = false;
  quint64 nextRenderId_ = 1;
};

}  // namespace hf::ui
