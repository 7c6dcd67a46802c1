#pragma once
// DetectionSession: Hough-forest detection (thesis chapter 5) over a frame source, as an
// engine object that a window and `hf detect` both drive. It owns the source and the
// Detector; each step() reads the next frame, detects in it and returns a plain value
// snapshot. Between steps the caller may change the threshold, depth, stride and
// orientation mode (from the next frame on, without copying the trees again), ask for
// the Hough projections, and seek.
//
//   session::DetectionSession s(io::openFrameSource(path), forest::readForest({"trees/"}), device);
//   s.setProjections(true);                       // a Hough-space view is open
//   while (auto snapshot = s.step()) {
//     show(snapshot->color, snapshot->found.detections, *snapshot->houghAlongZ);
//     if (sliderMoved) s.setThreshold(0.05f);     // holds from the next frame
//   }
//
// Threading: thread-confined. Every method is called from one thread (a window's engine
// worker, or the CLI's main thread); only FrameSource::interrupt() on source() and
// cancelling a Progress passed to runDetection may come from elsewhere. The detector
// makes its CUDA device current in every call, so that thread may be any one. Snapshots
// are plain values, safe to hand to another thread.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "hf/core/Device.h"
#include "hf/core/Image.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/PixelTypes.h"
#include "hf/core/Progress.h"
#include "hf/core/Timing.h"
#include "hf/detect/Detection.h"
#include "hf/detect/Detector.h"
#include "hf/forest/TreeModel.h"
#include "hf/io/FrameSource.h"

namespace hf::session {

/// How a detection's orientation is estimated (DetectorOptions::refineOrientation).
enum class OrientationMode {
  Modal,    ///< the modal bin of all the region's votes (the thesis)
  Refined,  ///< class-weighted votes, kernel-density mode refined by mean shift
};

/// One frame detected, as a plain value.
struct DetectionSnapshot {
  std::int64_t frameIndex = 0;             ///< source frame index
  std::optional<std::int64_t> frameCount;  ///< frames in the source; nullopt for a live device
  double timestamp = 0.0;                  ///< seconds, source clock
  Image<Rgb8> color;                       ///< the frame's colour image
  Image<float> depthImage;                 ///< the frame's depth, metres (0 = none): what was detected in
  Intrinsics intrinsics;                   ///< of color (and the depth detected in)
  detect::FrameDetections found;           ///< detections (strongest first), valid pixels, votes
  int depth = 0;                           ///< the tree depth detected at (resolved: never 0)
  int stride = 1;                          ///< the pixel stride detected with
  float threshold = 0.0f;                  ///< the normalised-mass threshold detected with
  double detectSeconds = 0.0;              ///< wall time of the detection (without reading)
  /// This frame's stage times ("reading", then the detector's "upload", "preprocessing",
  /// "voting", "mean shift", "second pass"); empty unless stage timing is on.
  std::vector<StageTiming> stageTimes;
  /// The Hough space summed along z and along y (reduced on the device); set when
  /// projections are on.
  std::optional<detect::HoughProjection> houghAlongZ, houghAlongY;
};

struct DetectionSessionOptions {
  detect::DetectorOptions detector;
  /// Frames to read at most (0: all; for a live source, until stopped).
  std::int64_t maxFrames = 0;
  /// Compute the Hough projections of each frame (setProjections changes it).
  bool projections = false;
  /// Time each stage; on CUDA this waits for the device after each stage, so it costs
  /// a little throughput.
  bool stageTimes = false;
  /// How long one read of a live source waits before trying again (a read returns
  /// early when the source is interrupted).
  std::chrono::milliseconds readTimeout{500};
};

class DetectionSession {
 public:
  /// Builds the detector (the trees are checked and copied to `device` once); throws
  /// hf::Error naming the bad tree or option.
  DetectionSession(std::unique_ptr<io::FrameSource> source, std::vector<forest::Tree> trees, const Device& device,
                   const DetectionSessionOptions& options = {});
  ~DetectionSession();
  DetectionSession(const DetectionSession&) = delete;
  DetectionSession& operator=(const DetectionSession&) = delete;

  // --- frames -----------------------------------------------------------------------
  /// Reads the next frame and detects in it; nullopt at the end of the source, after
  /// maxFrames, or when the source was interrupted. Throws hf::Error for a bad frame.
  std::optional<DetectionSnapshot> step();
  /// The next step() reads source frame `frame` (throws where the source cannot seek).
  void seek(std::int64_t frame);
  /// Frames step() has returned so far.
  std::int64_t framesDetected() const;
  /// Frames step() will still return when known (the source's rest, capped by
  /// maxFrames); nullopt for a live source without maxFrames.
  std::optional<std::int64_t> framesToGo() const;
  /// True once the source was interrupted while a step() was reading.
  bool interrupted() const;

  // --- options (checked now, applied from the next step() on) -------------------------
  /// Minimum normalised vote mass of a detection, in [0, 1].
  void setThreshold(float threshold);
  /// Tree depth to descend to (root = 1; 0 = the leaves); within the trained depth.
  void setDepth(int depth);
  /// Vote with every stride-th pixel in x and y (>= 1).
  void setStride(int stride);
  /// The orientation estimate; `kernelDegrees` in (0, 180] for Refined.
  void setOrientationMode(OrientationMode mode, float kernelDegrees = 45.0f);
  /// Any detector options at once (detect/DetectionSchema.h describes them).
  void setDetectorOptions(const detect::DetectorOptions& options);
  /// Whether snapshots carry the Hough projections.
  void setProjections(bool on);
  const detect::DetectorOptions& detectorOptions() const;
  /// The session's options as they stand (detector options and projections included).
  const DetectionSessionOptions& options() const;

  // --- queries ------------------------------------------------------------------------
  /// The detector: the last frame's Hough space, cells and second pass, tree uploads.
  detect::Detector& detector();
  const detect::Detector& detector() const;
  io::FrameSource& source();
  const io::FrameSource& source() const;
  const Device& device() const;
  /// Stage times of every frame so far (also what runDetection adds, e.g. "writing images").
  StageTimings& timings();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// What runDetection did.
struct DetectionRunSummary {
  std::int64_t frames = 0;               ///< frames detected
  std::int64_t framesWithoutDepth = 0;   ///< of those, frames without a valid depth pixel
  double detectSeconds = 0.0;            ///< wall time of the detections (without reading)
};

struct DetectionRunOptions {
  /// When set, each frame writes overlay-NNNNNN.png (boxes on the image),
  /// hough-NNNNNN.png (votes along z) and hough-top-NNNNNN.png (along y) here; needs
  /// the session's projections on.
  std::optional<std::filesystem::path> imageFolder;
};

/// Steps the session to its end, calling `onFrame` with each snapshot (before its
/// images are written); reports frames / frames known as progress under the stage
/// "detect" and honours its cancel flag (throws hf::Cancelled).
DetectionRunSummary runDetection(DetectionSession& session,
                                 const std::function<void(const DetectionSnapshot&)>& onFrame,
                                 const DetectionRunOptions& options = {}, const Progress& progress = Progress());

/// The three pictures of one snapshot into `folder` (see DetectionRunOptions); throws
/// hf::IoError naming the file that cannot be written, hf::Error without projections.
void writeDetectionImages(const std::filesystem::path& folder, const DetectionSnapshot& snapshot);

}  // namespace hf::session
