#pragma once
// FusionOptions: every setting of the KinectFusion engine, in metres and radians.
// The defaults are the thesis's annotation tool (2 m cube, 256 voxels per side) with
// KinectFusion's tracking settings (ICP 10/5/4 iterations, coarse to fine).

#include <array>
#include <optional>
#include <string>

#include "hf/core/Pose.h"

namespace hf::fusion {

struct FusionOptions {
  // --- TSDF volume ---
  float volumeSize = 2.0f;  ///< edge length of the cubic volume, metres
  int voxelsPerSide = 256;  ///< voxels along each edge (256 and 512 are the usual choices)
  /// Truncation distance of the signed distance, metres; 0 picks 4 voxels, at least 1 cm.
  float truncation = 0.0f;
  float maxWeight = 128.0f;  ///< running-average weight cap (older frames fade beyond it)
  /// Metres: a pixel of depth d < nearWeightDepth adds round((nearWeightDepth / d)^2) to
  /// the weight of the voxels it updates, farther pixels 1 (depth noise grows with d^2);
  /// 0: every pixel adds 1, as in KinectFusion. (7-Scenes, docs/fusion.md.)
  float nearWeightDepth = 2.5f;
  bool colorVolume = true;   ///< keep an RGB volume (for colour renders and mesh colours)
  /// T_world_volume: the volume's corner voxel sits at the origin of the volume frame,
  /// voxels run along +x, +y, +z. Absent: axis-aligned with the first camera, centred
  /// on its optical axis, its near face `volumeNearDistance` in front of the camera.
  std::optional<Pose> volumePose;
  float volumeNearDistance = 0.2f;  ///< metres; used only when volumePose is absent; may be negative
  /// T_world_camera of the first frame (and after reset()); absent: identity, so the
  /// world frame is the first camera's.
  std::optional<Pose> initialPose;

  // --- depth preprocessing ---
  float minDepth = 0.3f;  ///< metres; depth outside [minDepth, maxDepth] counts as missing
  float maxDepth = 5.0f;
  float bilateralSigmaSpace = 2.0f;    ///< pixels (5x5 window)
  float bilateralSigmaDepth = 0.03f;   ///< metres
  /// Neighbours further apart than this along z (metres, at 1 m; scales with depth)
  /// make a normal invalid (depth edges).
  float normalDepthJump = 0.05f;

  // --- ICP tracking (point-to-plane, frame-to-model, projective association) ---
  /// Iterations per pyramid level, finest level first (level 0 = full resolution).
  std::array<int, 3> icpIterations{10, 5, 4};
  float icpDistanceThreshold = 0.10f;  ///< metres: pairs further apart are rejected
  float icpAngleThreshold = 0.35f;     ///< radians (20 deg): pairs whose normals differ more are rejected
  /// Weight each pair by (1 m / z)^3, z its live depth: Kinect depth noise grows with
  /// z^2, so near pairs count more (docs/fusion.md). False: every pair weighs 1, as in
  /// KinectFusion.
  bool icpDepthWeights = true;
  /// Metres: pairs whose point-to-plane residual exceeds it weigh icpHuber / |r| (Huber);
  /// 0: off.
  float icpHuber = 0.01f;
  /// Photometric refinement (RGB-D odometry), m^2 per intensity^2: after the geometric
  /// levels, photometricIterations more Gauss-Newton steps per level (coarse to fine,
  /// from the geometric estimate) add each pair's grey-intensity residual against the
  /// frame the model maps were rendered at, with this weight against the metres of the
  /// point-to-plane rows. It pins the motions depth cannot see (a slide along a floor,
  /// an orbit about a lone object: docs/fusion.md "Far chair video"). 0: off; frames
  /// without colour are tracked by depth alone.
  float photometricWeight = 0.0f;
  /// Finest level first, as icpIterations, and a fourth, coarser level (80x60 at 640x480).
  std::array<int, 4> photometricIterations{2, 3, 4, 8};
  float photometricHuber = 0.1f;  ///< intensity (0-1): |r_I| beyond it weighs photometricHuber / |r_I|; 0: off
  /// With the photometric term: also run both stages from the last frame's motion repeated
  /// (constant velocity) and keep the start whose intensity cost is lower. A fast
  /// camera's step (4 frames/s orbits, 6-12 cm) leaves both basins from the last pose;
  /// doubles the tracking work.
  bool photometricVelocityStart = true;

  // --- tracking failure detection ---
  float minInlierFraction = 0.20f;   ///< inliers / valid live pixels at level 0, below: Lost
  int minInliers = 100;              ///< absolute minimum of inliers at level 0
  float maxResidual = 0.02f;         ///< RMS point-to-plane residual (metres) above which: Lost
  /// Metres per frame (counted by source index since the last good frame, so dropped
  /// frames allow more): more is implausible motion.
  float maxTranslation = 0.20f;
  float maxRotation = 0.35f;         ///< radians per frame (20 deg), counted the same way
  /// Metres at 640x480 (the limit grows as sqrt(640 * 480 / pixels) for smaller images:
  /// the formal std falls as 1 / sqrt(pairs)): a frame whose pose standard deviation along
  /// the weakest translation direction (TrackingResult::poseStdTranslation) exceeds it is
  /// Lost (Degenerate); 0: off (only a singular system is). Off by default: it scales
  /// with the depth noise, and at 160x120 Kinect-like depth a well-tracked frame's std is
  /// 3.4 mm. 0.00035 at 640x480 flags the far chair video from frame 9 and no frame of
  /// the near one or 7-Scenes redkitchen (docs/fusion.md "Far chair video").
  float maxPoseStd = 0.0f;
  /// A frame whose least constrained translation direction holds less than this share of
  /// the pairs' normal information (TrackingResult::weakestConstraint; 1/3 = even) is Lost
  /// (Degenerate): a single plane. 0: off.
  float minConstraint = 0.0025f;
  /// Consecutive lost frames after which the volume is cleared and fusion restarts at
  /// the last good pose (state Reset); 0 never resets automatically.
  int resetAfterLostFrames = 0;

  // --- raycasting ---
  /// March step in free space, as a fraction of the truncation distance.
  float raycastStepFactor = 0.8f;
  /// Model normals are central differences of the TSDF over +-normalSpan voxels (1-4).
  /// 2 averages out the voxel noise that, on floor-dominated views, damped every ICP step
  /// along the floor so the tracker fell behind (docs/fusion.md); 1 keeps corners sharper.
  int normalSpan = 2;

  /// Time each stage (synchronising the GPU after each) into KinectFusion::timings().
  bool profile = false;

  /// The truncation distance actually used (metres), resolving 0 to its default.
  float effectiveTruncation() const;
  float voxelSize() const { return volumeSize / float(voxelsPerSide); }
  /// Throws hf::Error naming the field for a value out of range.
  void validate() const;
};

}  // namespace hf::fusion
