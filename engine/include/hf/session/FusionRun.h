#pragma once
// FusionRun: KinectFusion over a source as an engine object that a window and `hf fuse`
// both drive (docs/fusion.md). Each step() reads a frame, tracks and fuses it, counts it
// as tracked, lost or reset, and adds its pose to the trajectory; between steps the
// caller may render the model from any viewpoint, extract the mesh or reset.
//
//   session::FusionRun run(io::openFrameSource(path), options, device);
//   const session::FusionCounts counts = run.run(progress, [](const session::FusionSnapshot& s) {
//     if (!s.tracking.good()) std::cerr << s.tracking.message << "\n";
//   });
//   io::writeTumTrajectory("t.txt", run.trajectory());
//   fusion::writePlyBinary("m.ply", run.mesh());
//
// Threading: thread-confined. Every method is called from one thread (a GUI's engine
// worker, or the CLI's main thread); only cancelling a Progress passed to a method and
// FrameSource::interrupt() on the source may come from elsewhere. Snapshots are plain
// values, safe to hand to another thread.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "hf/core/Device.h"
#include "hf/core/Image.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/PixelTypes.h"
#include "hf/core/Pose.h"
#include "hf/core/Progress.h"
#include "hf/fusion/FusionOptions.h"
#include "hf/fusion/KinectFusion.h"
#include "hf/fusion/RaycastImages.h"
#include "hf/fusion/SurfaceMesh.h"
#include "hf/fusion/TrackingResult.h"
#include "hf/io/FrameSource.h"
#include "hf/io/TumTrajectory.h"

namespace hf::session {

/// How the frames of a run went so far.
struct FusionCounts {
  std::int64_t processed = 0;  ///< frames fused or tried
  std::int64_t tracked = 0;    ///< TrackingState::Tracked (the first frame is neither tracked nor lost)
  std::int64_t lost = 0;       ///< TrackingState::Lost: not integrated, no trajectory pose
  std::int64_t resets = 0;     ///< TrackingState::Reset: the model restarted at the last good pose
};

/// One processed frame, as a plain value.
struct FusionSnapshot {
  std::int64_t frameIndex = 0;             ///< source frame index
  std::optional<std::int64_t> frameCount;  ///< frames in the source; nullopt for a live device
  double timestamp = 0.0;                  ///< seconds, source clock
  fusion::TrackingResult tracking;
  FusionCounts counts;                     ///< including this frame
  std::optional<Pose> groundTruthPose;     ///< T_world_camera from the source, when it has one
  Image<Rgb8> color;                       ///< the live frame (FusionRunOptions::copyFrame)
  Image<float> depth;                      ///< metres, 0 = none (copyFrame)
  /// The model seen from the frame's pose (fusion's model view), the parts of
  /// FusionRunOptions::modelParts; empty without them or when the frame was lost.
  fusion::RaycastImages model;
};

struct FusionRunOptions {
  /// Frames to process at most (0: all; a live source then runs until stopped); no
  /// frame is read beyond them.
  std::int64_t maxFrames = 0;
  /// Start at the first frame's ground-truth pose, so the world is the ground truth's
  /// frame (FusionOptions::initialPose); otherwise the first camera's.
  bool startAtGroundTruth = false;
  bool copyFrame = true;  ///< copy each frame's colour and depth into its snapshot
  /// Parts of fusion's model view copied into each snapshot; none by default (a GPU then
  /// downloads nothing per frame).
  std::optional<fusion::ModelViewPart> modelParts;
};

class FusionRun {
 public:
  /// Reads the source's first frame (kept for the first step(); its ground-truth pose
  /// starts the run when asked) and allocates the volume on `device`. Throws hf::Error
  /// when the source has no frames, when a ground-truth start is asked for and the first
  /// frame has no pose, for bad options, or for a volume that does not fit.
  FusionRun(std::unique_ptr<io::FrameSource> source, const fusion::FusionOptions& options, const Device& device,
            const FusionRunOptions& runOptions = {});
  /// The same over a source the caller owns; it must outlive the run.
  FusionRun(io::FrameSource& source, const fusion::FusionOptions& options, const Device& device,
            const FusionRunOptions& runOptions = {});
  ~FusionRun();
  FusionRun(const FusionRun&) = delete;
  FusionRun& operator=(const FusionRun&) = delete;

  /// Reads, tracks and fuses the next frame. nullopt at the end of the source, after
  /// maxFrames, or when a live read was interrupted (FrameSource::interrupt()). Throws
  /// hf::Error for a bad frame.
  std::optional<FusionSnapshot> step();
  /// Steps until step() gives nullopt, calling onFrame after each frame and reporting
  /// progress (the share of expectedFrames(); 1 when unknown). Throws hf::Cancelled when
  /// asked, after the frame in progress: the model, trajectory and counts so far stay.
  FusionCounts run(const Progress& progress = Progress(),
                   const std::function<void(const FusionSnapshot&)>& onFrame = {});

  FusionCounts counts() const;
  /// Time and pose (T_world_camera) of every frame not lost, in processing order.
  const io::TumTrajectory& trajectory() const;
  /// The pose of the first frame not lost; nullopt before it.
  std::optional<Pose> firstPose() const;
  /// Frames the run will process when known: the source's count, at most maxFrames;
  /// maxFrames for a live source; nullopt for a live source without a limit.
  std::optional<std::int64_t> expectedFrames() const;
  /// Wall seconds spent in step() so far (reading and fusing).
  double seconds() const;

  /// The model rendered from any camera (T_world_camera, any intrinsics): vertices,
  /// normals, depth, shaded and colour images.
  fusion::RaycastImages render(const Pose& worldFromCamera, const Intrinsics& intrinsics) const;
  /// Marching cubes over the volume; honours cancel.
  fusion::SurfaceMesh mesh(const Progress* progress = nullptr) const;
  /// Clears the model; the next frame starts again at the initial pose. Counts and
  /// trajectory are kept.
  void reset();

  /// The reconstruction: options, pose, volume placement and bytes, stage timings.
  const fusion::KinectFusion& fusion() const;
  const io::FrameSource& source() const;
  io::FrameSource& source();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace hf::session
