#pragma once
// Recorder: copies the frames of a source into a dataset folder (docs/architecture.md,
// "Dataset folder"): colour PNG, depth PNG in millimetres, an all-background mask and an empty
// object list per frame, camera.json from the source's intrinsics. What `hf convert`
// runs, and a window's "record" button.
//
//   session::Recorder recorder(session::openSource("openni"), "out/take-1", {.maxFrames = 300});
//   recorder.run(progress);          // or: while (recorder.step()) { ...show status()... }
//
// Threading: thread-confined (one thread calls step(), run() and finish()), except
// cancel() and status(), which any thread may call: cancel() stops recording after the
// frame in hand (interrupting a live source's wait); the frames already written stay.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>

#include "hf/core/Intrinsics.h"
#include "hf/core/Progress.h"
#include "hf/io/DatasetWriter.h"
#include "hf/io/FrameSource.h"

namespace hf::session {

struct RecorderOptions {
  /// Frames to write at most; 0: all the source has (a live source: until cancel()).
  std::int64_t maxFrames = 0;
  /// Keep every every-th frame of the source (1: all), counting from its first.
  std::int64_t every = 1;
  /// How a live source's read waits in step() before it returns to the caller.
  std::chrono::milliseconds readTimeout{100};
  /// The dataset writer's threads, queue, PNG levels and append mode.
  io::DatasetWriter::Options writer;
};

/// How far a recording has come, as a plain value.
struct RecorderStatus {
  std::int64_t framesRead = 0;     ///< source frames read (kept or skipped)
  std::int64_t framesWritten = 0;  ///< frames handed to the writer
  std::int64_t framesOnDisk = 0;   ///< frames whose files are completely written
  std::int64_t queued = 0;         ///< handed to the writer and not yet on disk
  std::optional<std::int64_t> expectedFrames;  ///< frames it will write; nullopt: until cancelled
  bool finished = false;           ///< the source ended, maxFrames were written or cancel() came
  bool cancelled = false;
};

class Recorder {
 public:
  /// Creates the dataset folder and camera.json. Throws hf::Error for every < 1 or
  /// maxFrames < 0, or a folder the writer refuses (a dataset there without append,
  /// other intrinsics when appending).
  Recorder(std::unique_ptr<io::FrameSource> source, const std::filesystem::path& dataset,
           const RecorderOptions& options = {});
  /// Closes the writer; never throws.
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Reads one source frame and hands it to the writer when kept; a live source waits at
  /// most options.readTimeout (nothing read when none came). Returns false once
  /// finished: the source ended, maxFrames are written, or cancel() came. Throws
  /// hf::Error for a bad frame or a failed write.
  bool step();
  /// Steps until finished, reporting the fraction of expectedFrames written to
  /// `progress`, then waits for the writer (finish()). progress.cancel() stops it like
  /// cancel(). Returns the final status.
  RecorderStatus run(const Progress& progress = Progress());
  /// Waits for every queued frame to be on disk and closes the dataset; rethrows the
  /// writer's first error. Later calls do nothing; step() then returns false.
  void finish();
  /// Thread-safe: stop after the frame in hand.
  void cancel();
  /// Thread-safe: the counts so far.
  RecorderStatus status() const;

  const io::FrameSource& source() const { return *source_; }
  /// The intrinsics written to camera.json (the source's).
  const Intrinsics& intrinsics() const { return intrinsics_; }
  /// The dataset folder written to.
  const std::filesystem::path& folder() const { return writer_->folder(); }

 private:
  void markFinished();

  std::unique_ptr<io::FrameSource> source_;
  RecorderOptions options_;
  Intrinsics intrinsics_;
  std::optional<std::int64_t> expected_;
  std::unique_ptr<io::DatasetWriter> writer_;
  std::atomic<std::int64_t> read_{0};
  std::atomic<std::int64_t> written_{0};
  std::atomic<bool> finished_{false};
  std::atomic<bool> cancelled_{false};
  bool closed_ = false;
};

}  // namespace hf::session
