#include "hf/synth/Mesh.h"

#include <cmath>

#include "hf/core/Error.h"

namespace hf::synth {

Eigen::AlignedBox3f Mesh::bounds() const {
  Eigen::AlignedBox3f box;
  for (const Eigen::Vector3i& t : triangles)
    for (int k = 0; k < 3; ++k) box.extend(positions[std::size_t(t[k])]);
  return box;
}

void Mesh::transform(const Eigen::Affine3f& transform) {
  for (Eigen::Vector3f& p : positions) p = transform * p;
  const Eigen::Matrix3f normalMatrix = transform.linear().inverse().transpose();
  for (Eigen::Vector3f& n : normals) {
    n = normalMatrix * n;
    const float length = n.norm();
    if (length > 0.0f) n /= length;
  }
  // A mirroring transform turns triangles inside out; keep them counter-clockwise.
  if (transform.linear().determinant() < 0.0f)
    for (Eigen::Vector3i& t : triangles) std::swap(t[1], t[2]);
}

void Mesh::append(const Mesh& other) {
  const std::size_t base = positions.size();
  const std::size_t added = other.positions.size();
  // An attribute one side lacks gets neutral values, so the arrays stay aligned; a zero
  // normal means "none here" and makes the renderer use the face normal.
  auto merge = [&](auto& mine, const auto& theirs, const auto& neutral) {
    if (mine.empty() && theirs.empty()) return;
    if (mine.empty()) mine.assign(base, neutral);
    if (theirs.empty())
      mine.insert(mine.end(), added, neutral);
    else
      mine.insert(mine.end(), theirs.begin(), theirs.end());
  };
  merge(normals, other.normals, Eigen::Vector3f(0, 0, 0));
  merge(uvs, other.uvs, Eigen::Vector2f(0, 0));
  merge(colours, other.colours, Eigen::Vector3f(1, 1, 1));
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());

  const std::uint32_t materialBase = std::uint32_t(materials.size());
  for (const Eigen::Vector3i& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(int(base)));
  for (std::uint32_t m : other.triangleMaterials) triangleMaterials.push_back(m + materialBase);
  materials.insert(materials.end(), other.materials.begin(), other.materials.end());
}

void Mesh::validate(const std::string& context) const {
  const std::size_t n = positions.size();
  HF_REQUIRE(normals.empty() || normals.size() == n,
             context + ": " + std::to_string(normals.size()) + " normals for " + std::to_string(n) + " vertices");
  HF_REQUIRE(uvs.empty() || uvs.size() == n,
             context + ": " + std::to_string(uvs.size()) + " texture coordinates for " + std::to_string(n) + " vertices");
  HF_REQUIRE(colours.empty() || colours.size() == n,
             context + ": " + std::to_string(colours.size()) + " colours for " + std::to_string(n) + " vertices");
  HF_REQUIRE(triangleMaterials.size() == triangles.size(),
             context + ": " + std::to_string(triangleMaterials.size()) + " triangle materials for " +
                 std::to_string(triangles.size()) + " triangles");
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k)
      HF_REQUIRE(triangles[i][k] >= 0 && std::size_t(triangles[i][k]) < n,
                 context + ": triangle " + std::to_string(i) + " uses vertex " + std::to_string(triangles[i][k]) +
                     " of " + std::to_string(n));
    HF_REQUIRE(triangleMaterials[i] < materials.size(),
               context + ": triangle " + std::to_string(i) + " uses material " + std::to_string(triangleMaterials[i]) +
                   " of " + std::to_string(materials.size()));
  }
  for (std::size_t i = 0; i < n; ++i)
    HF_REQUIRE(positions[i].allFinite(), context + ": vertex " + std::to_string(i) + " is not finite");
}

Eigen::Vector3f normaliseToObjectFrame(Mesh& mesh, const ModelFrame& frame, const std::string& context) {
  HF_REQUIRE(!mesh.triangles.empty(), context + ": the model has no triangles");
  HF_REQUIRE(std::isfinite(frame.metresPerUnit) && frame.metresPerUnit > 0.0f,
             context + ": metres per unit must be positive, got " + std::to_string(frame.metresPerUnit));
  Eigen::Matrix3f upToZ = Eigen::Matrix3f::Identity();
  if (frame.up == UpAxis::Y) upToZ << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // +90° about x: y -> z, z -> -y
  const Eigen::Matrix3f yaw = Eigen::AngleAxisf(frame.yawRadians, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  Eigen::Affine3f orient = Eigen::Affine3f::Identity();
  orient.linear() = frame.metresPerUnit * yaw * upToZ;
  mesh.transform(orient);

  Eigen::AlignedBox3f box = mesh.bounds();
  HF_REQUIRE(box.sizes().z() > 0.0f, context + ": the model is flat (zero height)");
  float scale = 1.0f;
  if (frame.targetHeight > 0.0f) scale = frame.targetHeight / box.sizes().z();
  const Eigen::Vector3f baseCentre(box.center().x(), box.center().y(), box.min().z());
  Eigen::Affine3f place = Eigen::Affine3f::Identity();
  place.linear() *= scale;
  place.translation() = -scale * baseCentre;
  mesh.transform(place);
  return scale * box.sizes();
}

}  // namespace hf::synth
