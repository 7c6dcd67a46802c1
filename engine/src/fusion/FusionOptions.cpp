#include "hf/fusion/FusionOptions.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hf/core/Error.h"
#include "hf/fusion/RaycastImages.h"
#include "hf/fusion/TrackingResult.h"

namespace hf::fusion {

float FusionOptions::effectiveTruncation() const {
  if (truncation > 0.0f) return truncation;
  return std::max(0.01f, 4.0f * voxelSize());
}

void FusionOptions::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw Error("fusion options: " + what);
  };
  require(std::isfinite(volumeSize) && volumeSize > 0.0f,
          "volumeSize must be a positive number of metres, got " + std::to_string(volumeSize));
  require(voxelsPerSide >= 8 && voxelsPerSide <= 4096,
          "voxelsPerSide must be in [8, 4096], got " + std::to_string(voxelsPerSide));
  require(std::isfinite(truncation) && truncation >= 0.0f,
          "truncation must be >= 0 metres (0: 4 voxels), got " + std::to_string(truncation));
  require(effectiveTruncation() >= voxelSize(), "truncation " + std::to_string(effectiveTruncation()) +
                                                    " m is smaller than one voxel (" + std::to_string(voxelSize()) + " m)");
  require(std::isfinite(maxWeight) && maxWeight >= 1.0f && maxWeight <= 65535.0f,
          "maxWeight must be in [1, 65535], got " + std::to_string(maxWeight));
  require(std::isfinite(nearWeightDepth) && nearWeightDepth >= 0.0f,
          "nearWeightDepth must be >= 0 metres (0: off), got " + std::to_string(nearWeightDepth));
  require(std::isfinite(volumeNearDistance), "volumeNearDistance must be finite");
  if (volumePose) require(isFinite(*volumePose), "volumePose has non-finite entries");
  if (initialPose) require(isFinite(*initialPose), "initialPose has non-finite entries");
  require(minDepth > 0.0f && maxDepth > minDepth, "depth range must satisfy 0 < minDepth < maxDepth, got [" +
                                                      std::to_string(minDepth) + ", " + std::to_string(maxDepth) + "]");
  require(bilateralSigmaSpace > 0.0f && bilateralSigmaDepth > 0.0f, "bilateral sigmas must be positive");
  require(normalDepthJump > 0.0f, "normalDepthJump must be positive");
  for (int i = 0; i < 3; ++i)
    require(icpIterations[i] >= 0 && icpIterations[i] <= 100,
            "icpIterations[" + std::to_string(i) + "] must be in [0, 100], got " + std::to_string(icpIterations[i]));
  require(icpIterations[0] + icpIterations[1] + icpIterations[2] > 0, "icpIterations must not all be 0");
  require(icpDistanceThreshold > 0.0f, "icpDistanceThreshold must be positive");
  require(std::isfinite(icpHuber) && icpHuber >= 0.0f, "icpHuber must be >= 0 metres (0: off)");
  require(std::isfinite(photometricWeight) && photometricWeight >= 0.0f,
          "photometricWeight must be >= 0 (0: off), got " + std::to_string(photometricWeight));
  require(std::isfinite(photometricHuber) && photometricHuber >= 0.0f, "photometricHuber must be >= 0 (0: off)");
  for (std::size_t i = 0; i < photometricIterations.size(); ++i)
    require(photometricIterations[i] >= 0 && photometricIterations[i] <= 100,
            "photometricIterations[" + std::to_string(i) + "] must be in [0, 100], got " +
                std::to_string(photometricIterations[i]));
  require(icpAngleThreshold > 0.0f && icpAngleThreshold <= 3.1416f, "icpAngleThreshold must be in (0, pi]");
  require(minInlierFraction >= 0.0f && minInlierFraction <= 1.0f, "minInlierFraction must be in [0, 1]");
  require(minInliers >= 6, "minInliers must be at least 6 (six unknowns)");
  require(maxResidual > 0.0f && maxTranslation > 0.0f && maxRotation > 0.0f, "failure limits must be positive");
  require(std::isfinite(maxPoseStd) && maxPoseStd >= 0.0f, "maxPoseStd must be >= 0 metres (0: off)");
  require(minConstraint >= 0.0f && minConstraint <= 1.0f / 3.0f, "minConstraint must be in [0, 1/3] (0: off)");
  require(resetAfterLostFrames >= 0, "resetAfterLostFrames must be >= 0");
  require(raycastStepFactor > 0.0f && raycastStepFactor <= 1.0f, "raycastStepFactor must be in (0, 1]");
  require(normalSpan >= 1 && normalSpan <= 4, "normalSpan must be 1 to 4 voxels, got " + std::to_string(normalSpan));
}

std::string toString(TrackingState state) {
  switch (state) {
    case TrackingState::First: return "first";
    case TrackingState::Tracked: return "tracked";
    case TrackingState::Lost: return "lost";
    case TrackingState::Reset: return "reset";
  }
  return "unknown";
}

std::string toString(LostReason reason) {
  switch (reason) {
    case LostReason::None: return "none";
    case LostReason::NoDepth: return "no depth";
    case LostReason::TooFewInliers: return "too few inliers";
    case LostReason::LargeResidual: return "large residual";
    case LostReason::ImplausibleMotion: return "implausible motion";
    case LostReason::Degenerate: return "degenerate";
  }
  return "unknown";
}

std::int64_t RaycastImages::hitCount() const {
  std::int64_t hits = 0;
  for (int y = 0; y < depth.height(); ++y)
    for (int x = 0; x < depth.width(); ++x) hits += depth(x, y) > 0.0f;
  return hits;
}

}  // namespace hf::fusion
