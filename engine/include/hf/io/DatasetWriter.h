#pragma once
// DatasetWriter: writes frames into a dataset folder (DESIGN.md) on worker threads.
// write() hands a frame to a bounded queue and blocks while it is full (back-pressure:
// frames are never dropped); workers encode the PNGs and the JSON and write every file
// atomically. camera.json is written first, so a folder with frames always has one.
// The first error of a worker is rethrown by the next write() or by close().

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <vector>

#include "hf/io/DatasetFrame.h"
#include "hf/io/Png.h"

namespace hf::io {

class DatasetWriter {
 public:
  struct Options {
    int threads = 0;                 ///< worker threads; 0: one per CPU this process may use
    std::size_t queueCapacity = 32;  ///< frames waiting for a worker before write() blocks
    /// Depth and mask PNGs: zlib level 1 (depth compresses 5x, masks 100x).
    PngWriteOptions png;
    /// The colour PNG. Stored uncompressed by default: deflate on camera colour costs
    /// 14-19 ms a frame for a 1.8x size gain, which alone would cap a 2-core writer
    /// below 120 frames/s and a reader below 200 (measured, README "Performance").
    /// Give {1} or higher for smaller datasets.
    PngWriteOptions colorPng{0};
    /// Add frames to a folder that already holds a dataset (its camera.json must match);
    /// otherwise such a folder is refused.
    bool append = false;
    /// Name files after DatasetFrame::index; otherwise frames are numbered 0, 1, ... in
    /// write order (after the highest existing frame when appending). Writing an index
    /// that already exists is an error either way.
    bool keepFrameIndex = false;
  };

  /// Creates the folder (and parents) if needed and writes camera.json; throws
  /// hf::Error when the folder holds a dataset and append is off, when appending with
  /// other intrinsics, or when it cannot be written.
  DatasetWriter(const std::filesystem::path& folder, const DatasetInfo& info, Options options);
  /// A writer with the default options (all cores, queue of 32, fast PNG, no append).
  DatasetWriter(const std::filesystem::path& folder, const DatasetInfo& info)
      : DatasetWriter(folder, info, Options{}) {}
  DatasetWriter(const DatasetWriter&) = delete;
  DatasetWriter& operator=(const DatasetWriter&) = delete;
  /// Closes; never throws (an error not yet reported is logged to stderr).
  ~DatasetWriter();

  /// Queues a frame and returns the index its files get; blocks while the queue is
  /// full. Throws hf::Error for a frame whose size differs from camera.json, an index
  /// already present, after close(), or when a worker has failed.
  std::int64_t write(DatasetFrame frame);
  /// Waits for every queued frame to be written, stops the workers and rethrows the
  /// first worker error. Later calls do nothing.
  void close();

  /// Frames whose files are completely written so far.
  std::int64_t framesWritten() const;
  /// Frames write() has accepted whose files are not completely written yet: those
  /// waiting in the queue plus those a worker is writing. Safe from any thread.
  std::int64_t queued() const;
  /// The dataset folder written to.
  const std::filesystem::path& folder() const { return folder_; }

 private:
  void workerLoop();
  void writeFrame(const DatasetFrame& frame) const;
  void rethrowIfFailed();

  std::filesystem::path folder_;
  DatasetInfo info_;
  Options options_;
  std::vector<std::uint8_t> emptyMaskPng_;  // encoded once: frames without a mask share it

  mutable std::mutex mutex_;
  std::condition_variable notEmpty_;
  std::condition_variable notFull_;
  std::deque<DatasetFrame> queue_;
  std::set<std::int64_t> usedIndices_;
  std::int64_t nextIndex_ = 0;
  std::int64_t written_ = 0;
  std::int64_t pending_ = 0;  // queued or being written; what queued() reports
  std::exception_ptr error_;
  bool errorReported_ = false;
  bool stopping_ = false;
  bool closed_ = false;
  std::vector<std::thread> workers_;
};

/// New labels for a frame already in a dataset folder: its mask and objects (the colour
/// and depth stay as written).
struct FrameLabels {
  std::int64_t index = 0;                ///< the frame's file index (frame-NNNNNN)
  Image<std::uint16_t> mask;             ///< empty: an all-zero mask
  std::vector<ObjectAnnotation> objects;
};

/// Overwrites the mask and JSON of frames already complete in `folder` (re-annotation).
/// All or nothing as far as the file system allows: every frame is checked (it exists,
/// the mask's size is camera.json's, the objects are valid) and every new file is written
/// beside its target first; only then are they renamed over the old ones, each frame's
/// JSON after its mask. Any failure before the renames removes the new files and leaves
/// every old one. Throws hf::Error naming the folder and frame. Not for frames a
/// DatasetWriter is still writing (see datasetFrameComplete).
void rewriteFrameLabels(const std::filesystem::path& folder, const std::vector<FrameLabels>& frames,
                        const PngWriteOptions& png = {});
/// True when frame `index` of `folder` is complete (its JSON, written last, is there).
bool datasetFrameComplete(const std::filesystem::path& folder, std::int64_t index);
/// The depth image of frame `index` of `folder`, in the units of its camera.json.
Image<std::uint16_t> readDatasetFrameDepth(const std::filesystem::path& folder, std::int64_t index);

}  // namespace hf::io
