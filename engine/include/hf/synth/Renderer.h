#pragma once
// Ray-cast rendering of a RenderScene through a pinhole camera: one ray through the
// centre of every pixel, exact closest hits (BVH + Möller–Trumbore, the room
// analytically), multi-threaded over image tiles. Per pixel it gives the noise-free
// ground truth: linear radiance (Lambert + ambient), depth as z in the camera frame,
// instance id, class id, triangle id and the cosine of the incidence angle.

#include <Eigen/Core>
#include <cstdint>

#include "hf/core/Image.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"
#include "hf/synth/RenderScene.h"

namespace hf::synth {

/// triangleId of a pixel that sees nothing (no room or no ceiling).
inline constexpr std::uint32_t kNoSurface = 0xFFFFFFFFu;
/// triangleId of a pixel that sees a room face: kRoomSurfaceBase + int(RoomFace).
inline constexpr std::uint32_t kRoomSurfaceBase = 0xFFFFFFF0u;

struct RenderResult {
  Image<Eigen::Vector3f> radiance;   ///< linear RGB at exposure 1 (sRGB-encode for display)
  Image<float> depth;                ///< z in the camera frame, metres; 0 = nothing seen
  Image<std::uint16_t> instanceId;   ///< 0 = background (room, furniture, clutter)
  Image<std::uint16_t> classId;      ///< 0 = background
  Image<std::uint32_t> triangleId;   ///< RenderScene triangle id, kRoomSurfaceBase + face, or kNoSurface
  Image<float> incidenceCos;         ///< |cos| of the angle between the ray and the face normal; 0 = nothing seen

  /// Sizes every image to width x height (keeps the allocation when it already fits).
  void resize(int width, int height);
};

/// Renders `scene` (built) seen from T_world_camera (`worldFromCamera`, metres) with
/// the camera's intrinsics into `out`, reusing its images.
void render(const RenderScene& scene, const Intrinsics& intrinsics, const Pose& worldFromCamera, RenderResult& out);
/// As above, returning a new result.
RenderResult render(const RenderScene& scene, const Intrinsics& intrinsics, const Pose& worldFromCamera);

/// The closest triangle hit of one world-frame ray with t in (tMin, tMax) (t in units of
/// `direction`), through the BVH; the room is ignored. For tests and picking.
Hit castRay(const RenderScene& scene, const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
            float tMin = 0.0f, float tMax = 3.0e38f);
/// The same by testing every triangle (the reference for castRay and render).
Hit castRayBruteForce(const RenderScene& scene, const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                      float tMin = 0.0f, float tMax = 3.0e38f);

}  // namespace hf::synth
