#pragma once
// The TSDF volume's memory layout and the plain parameters kernels take.
// Voxel (x, y, z) is element (z * n + y) * n + x (x fastest, so the threads of one
// warp walking their z columns read consecutive words). Its centre sits at volume-frame
// coordinates ((x + 0.5) s, (y + 0.5) s, (z + 0.5) s), s the voxel size.

#include <cstdint>

#include "hf/core/HostDevice.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"

namespace hf::fusion::detail {

/// TSDF value in [-1, 1] stored as tsdf * 32767, and its weight (0 = never observed).
struct TsdfVoxel {
  std::int16_t tsdf = 0;
  std::uint16_t weight = 0;
};
static_assert(sizeof(TsdfVoxel) == 4, "TsdfVoxel must pack into one 32-bit word");

/// Running-average colour and its weight (capped at 255).
struct ColorVoxel {
  std::uint8_t r = 0, g = 0, b = 0, weight = 0;
};
static_assert(sizeof(ColorVoxel) == 4, "ColorVoxel must pack into one 32-bit word");

inline constexpr float kTsdfScale = 32767.0f;

/// Bricks of 8^3 voxels summarise the volume for empty-space skipping: brick (bx, by, bz)
/// holds voxels [8 bx, 8 bx + 7] x ... (the last bricks of a side may be partial).
inline constexpr int kBrickShift = 3;

struct VolumeParams {
  int n = 256;               ///< voxels per side
  float voxelSize = 2.0f / 256.0f;  ///< metres
  float truncation = 0.03f;  ///< metres
  float maxWeight = 128.0f;
  Rigid3f worldFromVolume;   ///< T_world_volume
  Rigid3f volumeFromWorld;   ///< its inverse

  HF_HD_INLINE std::int64_t index(int x, int y, int z) const {
    return (std::int64_t(z) * n + y) * n + x;
  }
  HF_HD_INLINE std::int64_t voxelCount() const { return std::int64_t(n) * n * n; }
  /// Bricks per side, and the index of brick (bx, by, bz) (x fastest).
  HF_HD_INLINE int bricksPerSide() const { return (n + (1 << kBrickShift) - 1) >> kBrickShift; }
  HF_HD_INLINE std::int64_t brickIndex(int bx, int by, int bz) const {
    const std::int64_t b = bricksPerSide();
    return (std::int64_t(bz) * b + by) * b + bx;
  }
  HF_HD_INLINE std::int64_t brickCount() const {
    const std::int64_t b = bricksPerSide();
    return b * b * b;
  }
};

/// Pinhole camera plus its pose, as kernels take them.
struct CameraParams {
  float fx = 525, fy = 525, cx = 319.5f, cy = 239.5f;
  int width = 640, height = 480;
  Rigid3f worldFromCamera;  ///< T_world_camera
  Rigid3f cameraFromWorld;  ///< its inverse

  static CameraParams make(const Intrinsics& k, const Pose& T_world_camera) {
    CameraParams c;
    c.fx = k.fx;
    c.fy = k.fy;
    c.cx = k.cx;
    c.cy = k.cy;
    c.width = k.width;
    c.height = k.height;
    c.worldFromCamera = Rigid3f::fromPose(T_world_camera);
    c.cameraFromWorld = Rigid3f::fromPose(T_world_camera.inverse());
    return c;
  }
};

}  // namespace hf::fusion::detail
