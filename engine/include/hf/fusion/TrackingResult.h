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
  Degenerate,         ///< the ICP system was ill-conditioned (e.g. a single plane)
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
  std::string message;          ///< one line for a person, e.g. "lost: too few inliers (42 < 100)"

  bool good() const { return state != TrackingState::Lost; }
};

}  // namespace hf::fusion
