#pragma once
// A triangle mesh with diffuse materials, as loaded from a model file or built
// procedurally. Positions are in metres once a model is normalised (see
// normaliseToObjectFrame): object frame z up, origin at the centre of the base.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hf/core/Pose.h"
#include "hf/synth/Texture.h"

namespace hf::synth {

/// A Lambertian material: albedo (linear RGB) times the texture when there is one.
struct Material {
  std::string name;
  Eigen::Vector3f albedo = Eigen::Vector3f::Constant(0.8f);  ///< linear RGB factor in [0, 1]
  std::shared_ptr<const Texture> texture;                    ///< null: albedo only
  /// Applied to texture coordinates before sampling (glTF KHR_texture_transform): uv' = A [u v 1]^T.
  Eigen::Matrix<float, 2, 3> uvTransform = Eigen::Matrix<float, 2, 3>::Identity();
};

struct Mesh {
  std::vector<Eigen::Vector3f> positions;        ///< metres (in the mesh's own frame)
  std::vector<Eigen::Vector3f> normals;          ///< unit, per vertex; empty: faceted shading
  std::vector<Eigen::Vector2f> uvs;              ///< per vertex; empty: no texture coordinates
  std::vector<Eigen::Vector3f> colours;          ///< linear RGB per vertex, multiplies albedo; may be empty
  std::vector<Eigen::Vector3i> triangles;        ///< vertex indices, counter-clockwise seen from outside
  std::vector<std::uint32_t> triangleMaterials;  ///< [triangles], index into materials
  std::vector<Material> materials;

  std::size_t vertexCount() const { return positions.size(); }
  std::size_t triangleCount() const { return triangles.size(); }
  /// Axis-aligned bounds of the vertices used by triangles; empty box for an empty mesh.
  Eigen::AlignedBox3f bounds() const;
  /// Maps positions by `transform` (which may scale) and normals by its inverse transpose.
  void transform(const Eigen::Affine3f& transform);
  /// Appends another mesh, re-indexing its vertices and materials.
  void append(const Mesh& other);
  /// Throws hf::Error naming `context` for indices out of range, attribute arrays of
  /// the wrong length or non-finite positions.
  void validate(const std::string& context) const;
};

/// Up axis of a model file.
enum class UpAxis { Y, Z };

/// How a model file maps to the object frame.
struct ModelFrame {
  UpAxis up = UpAxis::Z;
  float metresPerUnit = 1.0f;  ///< e.g. 0.01 for centimetres
  float yawRadians = 0.0f;     ///< turn about the up axis after the up-axis change
  float targetHeight = 0.0f;   ///< metres; > 0 rescales uniformly to this height
};

/// Brings a mesh into the object frame: the up axis becomes +z (a Y-up model turns
/// about +x by 90°, so glTF's +Y becomes +z and +Z becomes -y), units become metres,
/// the yaw is applied, and the mesh is moved so that its tight axis-aligned box is
/// [-sx/2, sx/2] x [-sy/2, sy/2] x [0, sz]. Returns the box size (sx, sy, sz) in metres.
Eigen::Vector3f normaliseToObjectFrame(Mesh& mesh, const ModelFrame& frame, const std::string& context);

/// The centre of an object's box in its object frame (the base centre is the origin), metres.
inline Eigen::Vector3f boxCentreInObject(const Eigen::Vector3f& size) { return {0.0f, 0.0f, 0.5f * size.z()}; }

}  // namespace hf::synth
