#pragma once
// KinectFusion (Newcombe et al. 2011) on the CPU or a CUDA GPU: each depth frame is
// filtered, tracked against the raycast model (point-to-plane ICP, frame-to-model,
// coarse to fine) and fused into a TSDF volume; the model can be raycast from any
// pose and exported as a mesh. One object per reconstruction; no global state. Not
// thread-safe: drive one KinectFusion from one thread (e.g. a GUI's engine worker).
//
//   fusion::KinectFusion fusion(source->intrinsics(), options, Device::parse("auto"));
//   while (auto frame = source->next()) {
//     const fusion::TrackingResult result = fusion.processFrame(*frame);
//     if (!result.good()) std::cerr << result.message << "\n";
//   }
//   const fusion::RaycastImages& model = fusion.modelView();  // the model at fusion.pose()
//   fusion::RaycastImages view = fusion.raycast(anyPose, anyIntrinsics);
//   fusion::writePlyBinary("mesh.ply", fusion.extractMesh());

#include <cstdint>
#include <memory>

#include "hf/core/Device.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"
#include "hf/core/Progress.h"
#include "hf/core/Timing.h"
#include "hf/fusion/FusionOptions.h"
#include "hf/fusion/RaycastImages.h"
#include "hf/fusion/SurfaceMesh.h"
#include "hf/fusion/TrackingResult.h"
#include "hf/io/Frame.h"

namespace hf::fusion {

/// Images of KinectFusion::modelView() to bring to the host; combine with |.
enum class ModelViewPart : unsigned { Vertices = 1u, Normals = 2u, Depth = 4u, All = 7u };
constexpr ModelViewPart operator|(ModelViewPart a, ModelViewPart b) {
  return ModelViewPart(unsigned(a) | unsigned(b));
}

class KinectFusion {
 public:
  /// Allocates the volume on `device`. Throws hf::Error for bad intrinsics or options,
  /// and when the volume does not fit (naming the bytes asked for and what is free).
  KinectFusion(const Intrinsics& intrinsics, const FusionOptions& options = {}, const Device& device = Device::cpu());
  ~KinectFusion();
  KinectFusion(KinectFusion&&) noexcept;
  KinectFusion& operator=(KinectFusion&&) noexcept;
  KinectFusion(const KinectFusion&) = delete;
  KinectFusion& operator=(const KinectFusion&) = delete;

  /// Tracks the frame against the model and, when tracked, integrates it. Frames whose
  /// depth is missing or NaN count as "no depth" pixels. Throws hf::Error for a frame
  /// whose depth (or non-empty colour) is not the size of the intrinsics; the model
  /// is then unchanged.
  TrackingResult processFrame(const io::Frame& frame);
  /// Integrates the frame at a known pose (T_world_camera) without tracking (mapping
  /// only, e.g. with ground-truth poses); the pose becomes the current one.
  TrackingResult integrateAtPose(const io::Frame& frame, const Pose& T_world_camera);

  /// Clears the volume; the next frame starts again at the initial pose (state First).
  void reset();

  /// The current camera pose T_world_camera (the last good one).
  Pose pose() const;
  /// T_world_volume: where the volume sits (its corner voxel at the volume origin).
  /// Before the first frame this is where it will sit if the first pose is the initial one.
  Pose volumePose() const;
  /// Frames processed since construction or reset().
  std::int64_t frameCount() const;
  /// True until the first frame after construction or reset() has been integrated.
  bool empty() const;

  /// Renders the model from any camera (T_world_camera, any intrinsics): world-frame
  /// vertices and normals, depth, shaded and colour images (RaycastImages.h).
  RaycastImages raycast(const Pose& T_world_camera, const Intrinsics& intrinsics) const;

  /// The model seen from pose(): the raycast made at the end of the last integrated
  /// frame (processFrame or integrateAtPose, after fusing it), which is what the next
  /// frame is tracked against. Vertices and normals in the world frame and depth, as
  /// raycast() gives them at every pixel (shaded and colour stay empty); its pose and
  /// intrinsics are that frame's (a lost frame leaves it unchanged). Only the parts asked
  /// for are copied to the host, once per frame, so a GPU downloads nothing per frame
  /// unless asked; parts not asked for since that frame are empty. All images are empty
  /// before the first frame and after reset(). The reference stays valid for the life of
  /// this object; its contents change when modelView() is next called after a frame.
  const RaycastImages& modelView(ModelViewPart parts = ModelViewPart::All) const;

  /// Marching cubes over the whole volume; reports progress and honours cancel
  /// (throws hf::Cancelled) when given one.
  SurfaceMesh extractMesh(const Progress* progress = nullptr) const;

  const FusionOptions& options() const;
  const Intrinsics& intrinsics() const;
  const Device& device() const;
  /// Per-stage wall times of all frames so far ("preprocess", "track", "integrate",
  /// "raycast"); GPU stages are synchronised only when options.profile is set.
  const StageTimings& timings() const;
  /// Bytes of the volume (TSDF + weights, plus colour when kept).
  std::uint64_t volumeBytes() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Bytes a volume of `voxelsPerSide`^3 voxels needs (TSDF + weight, and colour).
std::uint64_t volumeBytes(int voxelsPerSide, bool colorVolume);

}  // namespace hf::fusion
