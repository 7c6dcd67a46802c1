#pragma once
// The outcome of one frame of KinectFusion, as a plain value: what the tracker
// concluded (state and, when lost, why), the camera pose, and tracking statistics.

#include <cstdint>
#include <string>

#include "hf/core/Pose.h"

namespace hf::fusion {

enum class TrackingState {
  First,    ///< first frame (or first after reset()): integrated at the initial pose
  Tracked,  ///< ICP converged and passed every check; the frame was integrated
  Lost,     ///< tracking failed (see LostReason); pose is the last good one; not integrated
  Reset,    ///< lost too long (resetAfterLostFrames): the volume was cleared and restarted here
};

enum class LostReason {
  None,
  NoDepth,            ///< under 1% of the pixels (or under minInliers) have valid depth
  TooFewInliers,      ///< too few live points matched the model
  LargeResidual,      ///< RMS point-to-plane residual above the limit
  ImplausibleMotion,  ///< the estimated motion since the last good pose is too large
  /// The final ICP system leaves the pose poorly determined: the weakest translation
  /// direction holds under FusionOptions::minConstraint of the normals' information (a
  /// single plane), the pose std along it is above FusionOptions::maxPoseStd (a floor and
  /// one small far object: sliding along the floor and turning about its normal are nearly
  /// free), or the system is singular.
  Degenerate,
};

/// "first", "tracked", "lost", "reset".
std::string toString(TrackingState state);
/// "none", "no depth", "too few inliers", "large residual", "implausible motion", "degenerate".
std::string toString(LostReason reason);

struct TrackingResult {
  std::int64_t frameIndex = 0;  ///< the frame's index in its source
  double timestamp = 0.0;       ///< seconds, copied from the frame
  TrackingState state = TrackingState::First;
  LostReason reason = LostReason::None;
  /// T_world_camera (camera-to-world): the estimate for First/Tracked/Reset, the last
  /// good pose when Lost.
  Pose pose = Pose::Identity();
  bool integrated = false;      ///< the frame was fused into the volume
  int validPixels = 0;          ///< live pixels with depth at full resolution
  int inliers = 0;              ///< matched pairs in the last ICP iteration at full resolution
  float residualRms = 0.0f;     ///< RMS point-to-plane residual of those pairs, metres
  float motionTranslation = 0.0f;  ///< metres moved since the last good pose
  float motionRotation = 0.0f;     ///< radians turned since the last good pose
  /// How well the final full-resolution ICP system pins the pose down: the standard
  /// deviations of the pose covariance s^2 A^-1 (A the weighted normal equations, s^2 the
  /// residual variance at A's mean weight), the twist taken about the camera centre.
  /// Metres along the weakest translation direction (a turn about a far point shows here
  /// as its sideways lever) and radians about the weakest rotation axis. They treat the
  /// pairs as independent, so they are formal figures (far under the real error), useful
  /// relative to each other; infinity when the system is singular, 0 when not evaluated
  /// (first frame, no depth, too few pairs).
  float poseStdTranslation = 0.0f;
  float poseStdRotation = 0.0f;
  /// The share of the pairs' normal information along the least constrained translation
  /// direction (smallest eigenvalue of sum w n n^T over its trace): 1/3 for normals spread
  /// evenly, 0 for a single plane; free of noise level and pair count. 0 when not evaluated.
  float weakestConstraint = 0.0f;
  std::string message;          ///< one line for a person, e.g. "lost: too few inliers (42 < 100)"

  bool good() const { return state != TrackingState::Lost; }
};

}  // namespace hf::fusion
