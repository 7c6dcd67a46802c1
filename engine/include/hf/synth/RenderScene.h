#pragma once
// RenderScene: everything the renderer needs, in the world frame (metres, z up):
// triangle meshes placed by their poses and merged into one BVH, an optional
// axis-aligned room intersected analytically (floor, four walls, optional ceiling),
// and the lights. Objects are static within a sequence, so one flat BVH over
// world-space triangles serves every frame.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "hf/synth/Bvh.h"
#include "hf/synth/Mesh.h"
#include "hf/synth/RayKernels.h"

namespace hf::synth {

enum class RoomFace : int { Floor = 0, Ceiling = 1, WallMinusX = 2, WallPlusX = 3, WallMinusY = 4, WallPlusY = 5 };

/// One face of the room: a material tiled every `uvMetres` along the face's axes.
struct RoomSurface {
  Material material;
  float uvMetres = 1.0f;
};

/// The box [-sx/2, sx/2] x [-sy/2, sy/2] x [0, sz] (metres) seen from inside.
struct Room {
  Eigen::Vector3f size = Eigen::Vector3f(6.0f, 6.0f, 2.7f);
  bool ceiling = true;                ///< false: rays leaving through the top hit nothing
  std::array<RoomSurface, 6> faces;   ///< indexed by RoomFace

  /// True when the point (metres) is strictly inside the room.
  bool contains(const Eigen::Vector3f& p) const {
    return std::abs(p.x()) < 0.5f * size.x() && std::abs(p.y()) < 0.5f * size.y() && p.z() > 0.0f && p.z() < size.z();
  }
};

/// Irradiance (linear RGB, 1 = a white surface at full exposure) falling off with the
/// inverse square of the distance: `intensity` is the irradiance at 1 m facing the light.
struct PointLight {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  ///< metres
  Eigen::Vector3f intensity = Eigen::Vector3f::Ones();
};

/// Irradiance (linear RGB) from a direction, such as a window or the sun.
struct DirectionalLight {
  Eigen::Vector3f direction = -Eigen::Vector3f::UnitZ();  ///< unit, the way the light travels
  Eigen::Vector3f irradiance = Eigen::Vector3f::Ones();
};

/// Lambert lighting: ambient + sum of the lights' cosine-weighted irradiance (no shadows).
struct Lighting {
  Eigen::Vector3f ambient = Eigen::Vector3f::Constant(0.3f);
  std::vector<PointLight> points;
  std::vector<DirectionalLight> directionals;
};

class RenderScene {
 public:
  void setRoom(std::optional<Room> room) { room_ = std::move(room); }
  void setLighting(Lighting lighting) { lighting_ = std::move(lighting); }

  /// Adds a mesh placed by `worldFromObject` (which may scale); instance and class id 0
  /// mean background. Returns the id of its first triangle (ids are consecutive).
  std::uint32_t addMesh(const Mesh& mesh, const Eigen::Affine3f& worldFromObject, std::uint16_t instanceId,
                        std::uint16_t classId);
  /// Builds the BVH; call once after the last addMesh and before rendering.
  void build(const BvhOptions& options = {});
  bool built() const { return built_; }

  const std::optional<Room>& room() const { return room_; }
  const Lighting& lighting() const { return lighting_; }
  std::size_t triangleCount() const { return triangles_.size(); }
  const Bvh& bvh() const { return bvh_; }
  /// Triangles in BVH leaf order, for traversal.
  const std::vector<PackedTriangle>& packedTriangles() const { return packed_; }

  /// World-space data per triangle id (the order of addMesh calls).
  const Eigen::Vector3i& triangle(std::uint32_t id) const { return triangles_[id]; }
  const Eigen::Vector3f& position(int vertex) const { return positions_[std::size_t(vertex)]; }
  std::uint16_t instanceOf(std::uint32_t id) const { return triangleInstance_[id]; }
  std::uint16_t classOf(std::uint32_t id) const { return triangleClass_[id]; }
  /// Unit geometric normal (counter-clockwise side) of a triangle.
  const Eigen::Vector3f& faceNormal(std::uint32_t id) const { return faceNormals_[id]; }

  /// Linear RGB albedo and unit shading normal at barycentrics (u, v) of a triangle;
  /// `footprintMetres` (the size of one pixel on the surface) picks the mipmap level.
  void surfaceAt(std::uint32_t id, float u, float v, float footprintMetres, Eigen::Vector3f& albedo,
                 Eigen::Vector3f& normal) const;

 private:
  std::optional<Room> room_;
  Lighting lighting_;
  std::vector<Eigen::Vector3f> positions_, normals_, colours_;
  std::vector<Eigen::Vector2f> uvs_;
  std::vector<Eigen::Vector3i> triangles_;
  std::vector<std::uint32_t> triangleMaterial_;
  std::vector<std::uint16_t> triangleInstance_, triangleClass_;
  std::vector<Material> materials_;
  std::vector<Eigen::Vector3f> faceNormals_;
  std::vector<float> texelsPerMetre_;  ///< per triangle: level-0 texels per metre of surface (0: untextured)
  Bvh bvh_;
  std::vector<PackedTriangle> packed_;
  bool built_ = false;
};

}  // namespace hf::synth
