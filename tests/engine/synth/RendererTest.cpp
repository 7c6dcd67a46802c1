// The renderer against exact geometry: plane depths, watertight meshes, BVH hits equal
// to brute force, masks equal to the ids of the rendered triangles.

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

#include "TestSupport.h"
#include "hf/synth/ProceduralMeshes.h"
#include "hf/synth/Renderer.h"
#include "hf/synth/Trajectory.h"

namespace hf::synth {
namespace {

Intrinsics smallCamera() { return Intrinsics::kinectV1().resized(80, 60); }

Room plainRoom(Eigen::Vector3f size) {
  Room room;
  room.size = size;
  return room;
}

// A quad of `cells` x `cells` cells (2 triangles each) in the plane x = `x`, facing -x.
Mesh tessellatedWall(float x, float half, int cells) {
  Mesh mesh;
  mesh.materials.emplace_back();
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i)
      mesh.positions.emplace_back(x, -half + 2 * half * float(i) / float(cells), -half + 2 * half * float(j) / float(cells) + 1.5f);
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      const int a = j * (cells + 1) + i, b = a + 1, c = a + cells + 1, d = c + 1;
      mesh.triangles.emplace_back(a, b, d);
      mesh.triangles.emplace_back(a, d, c);
      mesh.triangleMaterials.push_back(0);
      mesh.triangleMaterials.push_back(0);
    }
  return mesh;
}

TEST(Renderer, DepthOfAFrontoParallelRoomWallIsExact) {
  RenderScene scene;
  scene.setRoom(plainRoom({6.0f, 6.0f, 3.0f}));
  scene.build();
  // Camera at x = 1 looking along +x: the wall at x = 3 is 2 m away at every pixel.
  const Pose pose = lookAt({1.0f, 0.0f, 1.5f}, {2.0f, 0.0f, 1.5f});
  const RenderResult result = render(scene, smallCamera(), pose);
  for (int y = 10; y < 50; ++y)
    for (int x = 10; x < 70; ++x) {
      ASSERT_NEAR(result.depth(x, y), 2.0f, 2e-6f) << x << "," << y;
      ASSERT_EQ(result.triangleId(x, y), kRoomSurfaceBase + std::uint32_t(RoomFace::WallPlusX));
    }
  EXPECT_NEAR(result.incidenceCos(40, 30), 1.0f, 1e-3f);
}

TEST(Renderer, DepthOfATessellatedPlaneIsExactAndHasNoHoles) {
  RenderScene scene;
  scene.addMesh(tessellatedWall(2.5f, 3.0f, 37), Eigen::Affine3f::Identity(), 5, 2);
  scene.build();
  const Pose pose = lookAt({0.0f, 0.0f, 1.5f}, {1.0f, 0.0f, 1.5f});
  const Intrinsics camera = Intrinsics::kinectV1().resized(160, 120);
  const RenderResult result = render(scene, camera, pose);
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      ASSERT_NE(result.triangleId(x, y), kNoSurface) << "hole at " << x << "," << y;
      ASSERT_NEAR(result.depth(x, y), 2.5f, 2e-6f) << x << "," << y;
      ASSERT_EQ(result.instanceId(x, y), 5);
      ASSERT_EQ(result.classId(x, y), 2);
    }
}

TEST(Renderer, BvhHitsEqualBruteForceHitsForEveryPixel) {
  RenderScene scene;
  Eigen::Affine3f place = Eigen::Affine3f::Identity();
  place.translation() = Eigen::Vector3f(0.3f, 0.2f, 0.0f);
  scene.addMesh(makeProceduralModel("office-chair", 12), place, 1, 2);
  place.translation() = Eigen::Vector3f(-0.5f, -0.6f, 0.0f);
  scene.addMesh(makeProceduralModel("dining-chair", 12), place, 2, 1);
  scene.build();
  const Pose pose = lookAt({2.0f, -1.0f, 1.3f}, {0.0f, 0.0f, 0.5f});
  const Intrinsics camera = smallCamera();
  const RenderResult result = render(scene, camera, pose);
  int hits = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const Eigen::Vector3f d = pose.linear() * Eigen::Vector3f((float(x) - camera.cx) / camera.fx,
                                                                (float(y) - camera.cy) / camera.fy, 1.0f);
      const Hit reference = castRayBruteForce(scene, pose.translation(), d, 1e-4f);
      if (!reference.hit()) {
        ASSERT_EQ(result.triangleId(x, y), kNoSurface) << x << "," << y;
        continue;
      }
      ++hits;
      ASSERT_NEAR(result.depth(x, y), reference.t, 1e-5f) << x << "," << y;
      const std::uint32_t id = scene.packedTriangles()[reference.slot].id;
      // The same triangle, or one at the same distance (a shared edge).
      if (result.triangleId(x, y) != id) {
        ASSERT_NEAR(result.depth(x, y), reference.t, 1e-6f);
      }
      ASSERT_EQ(result.instanceId(x, y), scene.instanceOf(result.triangleId(x, y)));
      ASSERT_EQ(result.classId(x, y), scene.classOf(result.triangleId(x, y)));
    }
  EXPECT_GT(hits, 300);
}

TEST(Renderer, MasksEqualTheInstanceOfTheRenderedTriangle) {
  RenderScene scene;
  scene.setRoom(plainRoom({5.0f, 5.0f, 2.6f}));
  scene.addMesh(makeProceduralModel("armchair", 8), Eigen::Affine3f::Identity(), 7, 3);
  scene.build();
  const RenderResult result = render(scene, smallCamera(), lookAt({1.8f, 0.6f, 1.2f}, {0.0f, 0.0f, 0.4f}));
  int objectPixels = 0;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x) {
      const std::uint32_t id = result.triangleId(x, y);
      if (id >= kRoomSurfaceBase) {
        EXPECT_EQ(result.instanceId(x, y), 0);
        continue;
      }
      ++objectPixels;
      EXPECT_EQ(result.instanceId(x, y), 7);
      EXPECT_EQ(result.classId(x, y), 3);
    }
  EXPECT_GT(objectPixels, 100);
}

TEST(Renderer, RefusesACameraOutsideTheRoom) {
  RenderScene scene;
  scene.setRoom(plainRoom({4.0f, 4.0f, 2.5f}));
  scene.build();
  EXPECT_THROW(render(scene, smallCamera(), lookAt({3.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f})), Error);
}

TEST(Renderer, LambertShadingFollowsTheLightDirection) {
  RenderScene scene;
  Room room = plainRoom({6.0f, 6.0f, 3.0f});
  for (RoomSurface& face : room.faces) face.material.albedo = Eigen::Vector3f::Constant(0.5f);
  scene.setRoom(room);
  Lighting lighting;
  lighting.ambient = Eigen::Vector3f::Constant(0.1f);
  lighting.directionals.push_back(DirectionalLight{Eigen::Vector3f(1, 0, 0), Eigen::Vector3f::Ones()});
  scene.setLighting(lighting);
  scene.build();
  // Light travelling along +x hits the +x wall head on: 0.5 * (0.1 + 1).
  const RenderResult result = render(scene, smallCamera(), lookAt({0.0f, 0.0f, 1.5f}, {1.0f, 0.0f, 1.5f}));
  EXPECT_NEAR(result.radiance(40, 30).x(), 0.55f, 1e-3f);
  // The -x wall faces away from that light: ambient only.
  const RenderResult back = render(scene, smallCamera(), lookAt({0.0f, 0.0f, 1.5f}, {-1.0f, 0.0f, 1.5f}));
  EXPECT_NEAR(back.radiance(40, 30).x(), 0.05f, 1e-3f);
}

TEST(Renderer, ResultIsIdenticalForAnyThreadCount) {
  RenderScene scene;
  scene.setRoom(plainRoom({5.0f, 5.0f, 2.6f}));
  scene.addMesh(makeProceduralModel("office-chair", 10), Eigen::Affine3f::Identity(), 1, 2);
  scene.build();
  const Pose pose = lookAt({1.5f, 1.0f, 1.2f}, {0.0f, 0.0f, 0.5f});
  omp_set_num_threads(1);
  const RenderResult one = render(scene, smallCamera(), pose);
  omp_set_num_threads(2);
  const RenderResult two = render(scene, smallCamera(), pose);
  EXPECT_TRUE(one.depth == two.depth);
  EXPECT_TRUE(one.triangleId == two.triangleId);
  EXPECT_TRUE(one.radiance == two.radiance);
}

}  // namespace
}  // namespace hf::synth
