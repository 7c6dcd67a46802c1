#include "hf/synth/RenderScene.h"

#include <cmath>

#include "hf/core/Error.h"

namespace hf::synth {

std::uint32_t RenderScene::addMesh(const Mesh& mesh, const Eigen::Affine3f& worldFromObject, std::uint16_t instanceId,
                                   std::uint16_t classId) {
  HF_REQUIRE(!built_, "RenderScene::addMesh: the scene was already built");
  mesh.validate("RenderScene::addMesh");
  const int vertexBase = int(positions_.size());
  const std::uint32_t materialBase = std::uint32_t(materials_.size());
  const std::uint32_t firstTriangle = std::uint32_t(triangles_.size());
  const Eigen::Matrix3f normalMatrix = worldFromObject.linear().inverse().transpose();
  const bool mirrored = worldFromObject.linear().determinant() < 0.0f;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    positions_.push_back(worldFromObject * mesh.positions[i]);
    Eigen::Vector3f n = mesh.normals.empty() ? Eigen::Vector3f::Zero() : Eigen::Vector3f(normalMatrix * mesh.normals[i]);
    if (n.squaredNorm() > 0.0f) n.normalize();
    normals_.push_back(n);
    uvs_.push_back(mesh.uvs.empty() ? Eigen::Vector2f::Zero() : mesh.uvs[i]);
    colours_.push_back(mesh.colours.empty() ? Eigen::Vector3f::Ones() : mesh.colours[i]);
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    Eigen::Vector3i tri = mesh.triangles[t] + Eigen::Vector3i::Constant(vertexBase);
    if (mirrored) std::swap(tri[1], tri[2]);
    triangles_.push_back(tri);
    triangleMaterial_.push_back(materialBase + mesh.triangleMaterials[t]);
    triangleInstance_.push_back(instanceId);
    triangleClass_.push_back(classId);
  }
  materials_.insert(materials_.end(), mesh.materials.begin(), mesh.materials.end());
  return firstTriangle;
}

void RenderScene::build(const BvhOptions& options) {
  HF_REQUIRE(!built_, "RenderScene::build: the scene was already built");
  const std::size_t n = triangles_.size();
  std::vector<Eigen::AlignedBox3f> bounds(n);
  faceNormals_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& a = positions_[std::size_t(triangles_[i][0])];
    const Eigen::Vector3f& b = positions_[std::size_t(triangles_[i][1])];
    const Eigen::Vector3f& c = positions_[std::size_t(triangles_[i][2])];
    bounds[i] = Eigen::AlignedBox3f(a);
    bounds[i].extend(b);
    bounds[i].extend(c);
    const Eigen::Vector3f normal = (b - a).cross(c - a);
    const float length = normal.norm();
    faceNormals_[i] = length > 0.0f ? Eigen::Vector3f(normal / length) : Eigen::Vector3f::UnitZ();
  }
  // Texel density per triangle, for choosing mipmap levels: sqrt(texture area / surface area).
  texelsPerMetre_.assign(n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    const Material& material = materials_[triangleMaterial_[i]];
    if (!material.texture) continue;
    const Eigen::Vector3i& t = triangles_[i];
    const Eigen::Vector2f a = uvs_[std::size_t(t[0])], b = uvs_[std::size_t(t[1])], c = uvs_[std::size_t(t[2])];
    const float uvArea = std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x()) *
                         std::abs(material.uvTransform.leftCols<2>().determinant());
    const Eigen::Vector3f& p0 = positions_[std::size_t(t[0])];
    const float worldArea = (positions_[std::size_t(t[1])] - p0).cross(positions_[std::size_t(t[2])] - p0).norm();
    if (worldArea > 0.0f)
      texelsPerMetre_[i] = std::sqrt(uvArea / worldArea) *
                           std::sqrt(float(material.texture->width()) * float(material.texture->height()));
  }
  bvh_ = Bvh::build(bounds, options);
  packed_.resize(n);
  for (std::size_t slot = 0; slot < n; ++slot) {
    const std::uint32_t id = bvh_.empty() ? std::uint32_t(slot) : bvh_.order()[slot];
    const Eigen::Vector3f& a = positions_[std::size_t(triangles_[id][0])];
    const Eigen::Vector3f e1 = positions_[std::size_t(triangles_[id][1])] - a;
    const Eigen::Vector3f e2 = positions_[std::size_t(triangles_[id][2])] - a;
    PackedTriangle& p = packed_[slot];
    for (int k = 0; k < 3; ++k) {
      p.v0[k] = a[k];
      p.e1[k] = e1[k];
      p.e2[k] = e2[k];
    }
    p.id = id;
  }
  built_ = true;
}

void RenderScene::surfaceAt(std::uint32_t id, float u, float v, float footprintMetres, Eigen::Vector3f& albedo,
                            Eigen::Vector3f& normal) const {
  const Eigen::Vector3i& tri = triangles_[id];
  const float w = 1.0f - u - v;
  const std::size_t a = std::size_t(tri[0]), b = std::size_t(tri[1]), c = std::size_t(tri[2]);
  const Material& material = materials_[triangleMaterial_[id]];
  albedo = material.albedo.cwiseProduct(w * colours_[a] + u * colours_[b] + v * colours_[c]);
  if (material.texture) {
    const Eigen::Vector2f uv = w * uvs_[a] + u * uvs_[b] + v * uvs_[c];
    const Eigen::Vector2f mapped = material.uvTransform * uv.homogeneous();
    const int level = Texture::levelFor(footprintMetres * texelsPerMetre_[id]);
    albedo = albedo.cwiseProduct(material.texture->sample(mapped.x(), mapped.y(), level));
  }
  normal = w * normals_[a] + u * normals_[b] + v * normals_[c];
  const float length2 = normal.squaredNorm();
  // Vertices without smooth normals (zero) fall back to the face normal.
  if (length2 < 1e-6f)
    normal = faceNormals_[id];
  else
    normal /= std::sqrt(length2);
}

}  // namespace hf::synth
