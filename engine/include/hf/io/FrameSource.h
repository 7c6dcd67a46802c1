#pragma once
// FrameSource: a stream of RGB-D frames from a TUM folder, a 7-Scenes folder, a dataset
// folder, an .oni file or a live OpenNI2 device. openFrameSource() detects the kind
// from the path; session::openSource (hf/session/Sources.h) opens these and also
// synthetic sources (synth:<preset>) and a given OpenNI2 device (openni:<uri>).

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "hf/core/Intrinsics.h"
#include "hf/io/Frame.h"

namespace hf::io {

enum class SourceKind { Tum, SevenScenes, Dataset, Oni, OpenNIDevice, Synthetic };

/// "tum", "7scenes", "dataset", "oni", "openni" or "synthetic".
std::string toString(SourceKind kind);

/// What FrameSource::read() found.
enum class ReadStatus {
  Frame,        ///< a frame came
  End,          ///< the source has no more frames
  Timeout,      ///< a live device sent nothing within the timeout (try again)
  Interrupted,  ///< interrupt() was called while waiting
};

struct FrameRead {
  ReadStatus status = ReadStatus::End;
  std::optional<Frame> frame;  ///< set when status is Frame
};

/// Sources are thread-confined (one thread reads, seeks and asks), except interrupt(),
/// which any thread may call to make a waiting read() return.
class FrameSource {
 public:
  virtual ~FrameSource() = default;

  /// The next frame, or nullopt after the last. Throws hf::Error naming the file and
  /// the problem for a bad frame (corrupt image, wrong size, bad pose).
  virtual std::optional<Frame> next() = 0;
  /// Frames in the source when known (files), nullopt for a live device.
  virtual std::optional<std::int64_t> frameCount() const = 0;
  /// Goes back to frame `index`, so next() returns it; throws where the source cannot seek.
  virtual void seek(std::int64_t index) = 0;
  /// The index of the frame next() returns next: frames read since opening, or the
  /// frame sought.
  virtual std::int64_t position() const = 0;
  /// Like next(), but a live device waits at most `timeout` and returns Timeout when no
  /// frame came, and any wait ends early with Interrupted after interrupt(). Files never
  /// time out. The default waits as next() does.
  virtual FrameRead read(std::chrono::milliseconds timeout);
  /// Thread-safe: makes a read() that is waiting (or the next one) return Interrupted.
  /// The default does nothing (file sources do not wait).
  virtual void interrupt() {}
  /// Intrinsics of the depth camera, to which colour is registered.
  virtual Intrinsics intrinsics() const = 0;
  /// True when frames carry a ground-truth camera pose.
  virtual bool hasGroundTruth() const = 0;
  virtual SourceKind kind() const = 0;
  /// The path or URI the source was opened from.
  virtual std::string location() const = 0;
};

struct SourceOptions {
  /// Intrinsics file for TUM folders (a camera.json, or fx fy cx cy on one line); empty:
  /// camera.json in the folder if present, else the fr1/fr2/fr3 default from the folder name.
  std::string intrinsicsFile;
};

/// The kind of source at `location`; throws hf::Error when it is none of them.
SourceKind detectSourceKind(const std::string& location);
/// Opens any source: a folder path, an .oni file, or "openni" for the first live device.
std::unique_ptr<FrameSource> openFrameSource(const std::string& location, const SourceOptions& options = {});

}  // namespace hf::io
