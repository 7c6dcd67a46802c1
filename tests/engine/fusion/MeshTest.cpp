// Mesh extraction of a sphere seen from six sides: vertices on the sphere, outward
// normals and windings, a closed two-manifold, and the binary PLY layout.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>

#include "FusionTestScene.h"
#include "TestSupport.h"
#include "hf/fusion/KinectFusion.h"
#include "fusion/MarchingCubes.h"
#include "hf/io/AtomicFile.h"

namespace hf::fusion {
namespace {

const Eigen::Vector3f kCentre(0.0f, 0.0f, 1.0f);
constexpr float kRadius = 0.3f;

KinectFusion sphereFusion(bool color = true) {
  synth::RenderScene scene;
  synth::Material red;
  red.albedo = Eigen::Vector3f(0.9f, 0.1f, 0.1f);
  scene.addMesh(synth::makeSphere(kCentre, kRadius, 64, red), Eigen::Affine3f::Identity(), 1, 1);
  scene.build();
  const Intrinsics k = Intrinsics::kinectV1().resized(160, 120);
  FusionOptions options;
  options.volumeSize = 1.0f;
  options.voxelsPerSide = 64;
  options.colorVolume = color;
  Pose volume = Pose::Identity();
  volume.translation() = kCentre - Eigen::Vector3f::Constant(0.5f);
  options.volumePose = volume;
  KinectFusion fusion(k, options);
  const Eigen::Vector3f eyes[6] = {{1.2f, 0.1f, 1.0f}, {-1.2f, 0.1f, 1.05f}, {0.1f, 1.2f, 1.0f},
                                   {0.1f, -1.2f, 0.95f}, {0.3f, 0.2f, 2.2f}, {0.2f, 0.3f, -0.2f}};
  int index = 0;
  for (const Eigen::Vector3f& eye : eyes) {
    const Pose pose = synth::lookAt(eye, kCentre);
    fusion.integrateAtPose(test::renderFrame(scene, k, pose, index++), pose);
  }
  return fusion;
}

// The exact truncated signed distance of the sphere written into a volume directly.
SurfaceMesh exactSphereMesh(int n, float size) {
  detail::VolumeParams vol;
  vol.n = n;
  vol.voxelSize = size / float(n);
  vol.truncation = 4.0f * vol.voxelSize;
  Pose worldFromVolume = Pose::Identity();
  worldFromVolume.translation() = kCentre - Eigen::Vector3f::Constant(0.5f * size);
  vol.worldFromVolume = Rigid3f::fromPose(worldFromVolume);
  vol.volumeFromWorld = Rigid3f::fromPose(worldFromVolume.inverse());
  std::vector<detail::TsdfVoxel> tsdf(std::size_t(n) * n * n);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const Eigen::Vector3f p = worldFromVolume * (vol.voxelSize * Eigen::Vector3f(x + 0.5f, y + 0.5f, z + 0.5f));
        const float sdf = (p - kCentre).norm() - kRadius;
        if (sdf < -vol.truncation) continue;  // never observed, as behind a surface
        tsdf[std::size_t(vol.index(x, y, z))] =
            detail::TsdfVoxel{std::int16_t(std::lround(std::min(1.0f, sdf / vol.truncation) * 32767.0f)), 1};
      }
  return detail::marchingCubes(vol, tsdf.data(), nullptr, nullptr);
}

TEST(Mesh, ExactSphereIsAClosedTwoManifoldOnTheSphereWithOutwardWindings) {
  const SurfaceMesh mesh = exactSphereMesh(48, 0.8f);
  ASSERT_GT(mesh.triangles.size(), 1000u);
  const float voxel = 0.8f / 48.0f;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3f p = mesh.positions[i].toEigen() - kCentre;
    ASSERT_NEAR(p.norm(), kRadius, 0.05f * voxel) << i;
    ASSERT_GT(mesh.normals[i].toEigen().dot(p.normalized()), 0.99f) << i;
    ASSERT_EQ(mesh.colors[i], (Rgb8{200, 200, 200}));
  }
  int outward = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f a = mesh.positions[t[0]].toEigen(), b = mesh.positions[t[1]].toEigen(),
                          c = mesh.positions[t[2]].toEigen();
    outward += (b - a).cross(c - a).dot((a + b + c) / 3.0f - kCentre) > 0.0f;
  }
  EXPECT_EQ(outward, int(mesh.triangles.size()));
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[std::size_t(k)], b = t[std::size_t((k + 1) % 3)];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  int nonManifold = 0;
  for (const auto& [edge, count] : edges) nonManifold += count != 2;
  EXPECT_EQ(nonManifold, 0);
  // Euler characteristic of a sphere: V - E + F = 2.
  EXPECT_EQ(int(mesh.positions.size()) - int(edges.size()) + int(mesh.triangles.size()), 2);
}

TEST(Mesh, FusedSphereMeshLiesOnTheSphereWithItsColour) {
  const KinectFusion fusion = sphereFusion();
  const SurfaceMesh mesh = fusion.extractMesh();
  ASSERT_GT(mesh.triangles.size(), 1000u);
  const float voxel = fusion.options().voxelSize();
  int close = 0, outwardNormals = 0, red = 0;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3f p = mesh.positions[i].toEigen() - kCentre;
    close += std::abs(p.norm() - kRadius) < 0.5f * voxel;
    outwardNormals += mesh.normals[i].toEigen().dot(p.normalized()) > 0.7f;
    red += mesh.colors[i].r > mesh.colors[i].g + 60;
  }
  const int n = int(mesh.positions.size());
  // Projective distances at grazing views leave a few stray pieces near the silhouettes.
  EXPECT_GT(close, n * 95 / 100);
  EXPECT_GT(outwardNormals, n * 95 / 100);
  EXPECT_GT(red, n * 95 / 100);
  int outward = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f a = mesh.positions[t[0]].toEigen(), b = mesh.positions[t[1]].toEigen(),
                          c = mesh.positions[t[2]].toEigen();
    outward += (b - a).cross(c - a).dot((a + b + c) / 3.0f - kCentre) > 0.0f;
  }
  EXPECT_GT(outward, int(mesh.triangles.size()) * 95 / 100);
}

TEST(Mesh, BinaryPlyHasTheDeclaredLayout) {
  const SurfaceMesh mesh = sphereFusion().extractMesh();
  const auto path = hf::test::freshTempDir("ply") / "sphere.ply";
  writePlyBinary(path, mesh);
  const std::vector<std::uint8_t> bytes = io::readFileBytes(path);
  const std::string text(bytes.begin(), bytes.end());
  const std::size_t end = text.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  EXPECT_NE(text.find("format binary_little_endian 1.0"), std::string::npos);
  EXPECT_NE(text.find("element vertex " + std::to_string(mesh.positions.size()) + "\n"), std::string::npos);
  EXPECT_NE(text.find("element face " + std::to_string(mesh.triangles.size()) + "\n"), std::string::npos);
  EXPECT_EQ(bytes.size(), end + 11 + mesh.positions.size() * 27 + mesh.triangles.size() * 13);
  float x;
  std::memcpy(&x, bytes.data() + end + 11, 4);
  EXPECT_EQ(x, mesh.positions[0].x);
}

TEST(Mesh, ExtractionHonoursCancel) {
  const KinectFusion fusion = sphereFusion(false);
  Progress progress;
  progress.cancel();
  EXPECT_THROW(fusion.extractMesh(&progress), Cancelled);
}

}  // namespace
}  // namespace hf::fusion
