// Raycasting against a brute-force reference march and against the known geometry of
// an integrated plane: depth, world vertices, gradient normals, misses, shading.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fusion/FusionBackends.h"

namespace hf::fusion::detail {
namespace {

constexpr int kW = 64, kH = 48, kN = 64;

struct World {
  VolumeParams volume;
  Pose worldFromVolume = Pose::Identity();
  Intrinsics camera{60.0f, 60.0f, 31.5f, 23.5f, kW, kH};
  std::vector<TsdfVoxel> tsdf = std::vector<TsdfVoxel>(std::size_t(kN) * kN * kN);
};

// A 1.6 m volume with the plane z = 1.2 (world = first camera) integrated from three views.
World planeWorld() {
  World w;
  w.volume.n = kN;
  w.volume.voxelSize = 1.6f / kN;
  w.volume.truncation = 4.0f * w.volume.voxelSize;
  w.volume.maxWeight = 64.0f;
  w.worldFromVolume.translation() = Eigen::Vector3f(-0.8f, -0.8f, 0.2f);
  w.volume.worldFromVolume = Rigid3f::fromPose(w.worldFromVolume);
  w.volume.volumeFromWorld = Rigid3f::fromPose(w.worldFromVolume.inverse());
  for (float angle : {0.0f, 0.15f, -0.15f}) {
    Pose worldFromCamera = Pose::Identity();
    worldFromCamera.linear() = Eigen::AngleAxisf(angle, Eigen::Vector3f::UnitY()).toRotationMatrix();
    std::vector<float> depth(kW * kH);
    const Pose cameraFromWorld = worldFromCamera.inverse();
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const Eigen::Vector3f ray = worldFromCamera.linear() *
                                    Eigen::Vector3f((x - w.camera.cx) / w.camera.fx, (y - w.camera.cy) / w.camera.fy, 1.0f);
        const float t = 1.2f / ray.z();  // world z of the camera centre is 0
        depth[y * kW + x] = (cameraFromWorld * Eigen::Vector3f(t * ray)).z();
      }
    IntegrateParams p;
    p.volume = w.volume;
    p.cameraFromVolume = Rigid3f::fromPose(cameraFromWorld * w.worldFromVolume);
    p.fx = w.camera.fx;
    p.fy = w.camera.fy;
    p.cx = w.camera.cx;
    p.cy = w.camera.cy;
    p.width = kW;
    p.height = kH;
    p.minDepth = 0.3f;
    p.maxDepth = 5.0f;
    integrate(Device::cpu(), p, depth.data(), nullptr, w.tsdf.data(), nullptr);
  }
  return w;
}

RaycastParams paramsFor(const World& w, const Pose& worldFromCamera) {
  RaycastParams p;
  p.volume = w.volume;
  p.volumeFromCamera = Rigid3f::fromPose(w.worldFromVolume.inverse() * worldFromCamera);
  p.cameraFromWorld = Rigid3f::fromPose(worldFromCamera.inverse());
  p.fx = w.camera.fx;
  p.fy = w.camera.fy;
  p.cx = w.camera.cx;
  p.cy = w.camera.cy;
  p.width = kW;
  p.height = kH;
  p.minDepth = 0.3f;
  p.stepFactor = 0.8f;
  return p;
}

// Camera depth of the first + to - crossing along pixel (x, y), marching by 1/20 voxel.
float referenceDepth(const World& w, const Pose& worldFromCamera, int x, int y) {
  const Eigen::Vector3f rayCamera =
      Eigen::Vector3f((x - w.camera.cx) / w.camera.fx, (y - w.camera.cy) / w.camera.fy, 1.0f).normalized();
  const Pose volumeFromCamera = w.worldFromVolume.inverse() * worldFromCamera;
  const Eigen::Vector3f o = volumeFromCamera.translation(), d = volumeFromCamera.linear() * rayCamera;
  const float s = w.volume.voxelSize, step = s / 20.0f;
  float previous = 0.0f, tPrevious = 0.0f;
  bool havePrevious = false;
  for (float t = 0.3f; t < 4.0f; t += step) {
    const Eigen::Vector3f g = (o + t * d) / s - Eigen::Vector3f::Constant(0.5f);
    float f;
    if (!trilinearTsdf(w.tsdf.data(), kN, g.x(), g.y(), g.z(), f)) {
      havePrevious = false;
      continue;
    }
    if (havePrevious && previous > 0.0f && f <= 0.0f) {
      const float tHit = tPrevious + step * previous / (previous - f);
      return tHit * rayCamera.z();
    }
    previous = f;
    tPrevious = t;
    havePrevious = true;
  }
  return 0.0f;
}

struct Outputs {
  std::vector<Float3> vertices = std::vector<Float3>(kW * kH), normals = std::vector<Float3>(kW * kH);
  std::vector<float> depth = std::vector<float>(kW * kH);
  std::vector<Rgb8> shaded = std::vector<Rgb8>(kW * kH);
};

Outputs cast(const World& w, const Pose& worldFromCamera, const float* hint = nullptr, const float* prior = nullptr) {
  Outputs out;
  raycast(Device::cpu(), paramsFor(w, worldFromCamera), w.tsdf.data(), nullptr, hint, prior, out.vertices.data(),
          out.normals.data(), out.depth.data(), out.shaded.data(), nullptr);
  return out;
}

TEST(Raycast, HitsThePlaneWhereTheBruteForceMarchDoes) {
  const World w = planeWorld();
  Pose view = Pose::Identity();
  view.linear() = Eigen::AngleAxisf(0.1f, Eigen::Vector3f::UnitX()).toRotationMatrix();
  view.translation() = Eigen::Vector3f(0.05f, -0.1f, 0.1f);
  const Outputs out = cast(w, view);
  int compared = 0, agree = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float expected = referenceDepth(w, view, x, y);
      const float got = out.depth[y * kW + x];
      if (expected == 0.0f && got == 0.0f) continue;
      ++compared;
      agree += std::abs(got - expected) < 1e-3f;
    }
  EXPECT_GT(compared, kW * kH / 2);
  EXPECT_GE(agree, compared * 99 / 100);
}

TEST(Raycast, VerticesLieOnThePlaneWithGradientNormalsFacingTheCamera) {
  const World w = planeWorld();
  const Outputs out = cast(w, Pose::Identity());
  int hits = 0;
  for (int i = 0; i < kW * kH; ++i) {
    if (out.depth[i] == 0.0f) {
      EXPECT_FALSE(out.vertices[i].valid());
      EXPECT_EQ(out.shaded[i], Rgb8{});
      continue;
    }
    ++hits;
    ASSERT_TRUE(out.vertices[i].valid());
    EXPECT_NEAR(out.vertices[i].z, 1.2f, 2e-3f);
    EXPECT_NEAR(out.depth[i], 1.2f, 2e-3f);
    // The TSDF grows towards the camera. Rows next to the edge of what the three views
    // saw take some of their normal's samples from the observed part of a cell only.
    const int row = i / kW;
    const bool edge = row < 3 || row >= kH - 3;
    EXPECT_NEAR(out.normals[i].z, -1.0f, edge ? 5e-3f : 1e-3f) << "pixel " << i % kW << "," << row;
    EXPECT_GT(out.shaded[i].r, 100);
  }
  EXPECT_GT(hits, kW * kH * 9 / 10);
}

TEST(Raycast, ADepthHintGivesTheSameSurfaceFaster) {
  const World w = planeWorld();
  const Outputs free = cast(w, Pose::Identity());
  std::vector<float> hint(kW * kH, 1.2f);
  hint[5] = 0.0f;     // no hint: full march
  hint[300] = 3.0f;   // behind the surface: searches again from the volume's entry
  hint[77] = 0.5f;    // in free space far in front of it: the frame's depth says nothing is there
  const Outputs hinted = cast(w, Pose::Identity(), hint.data());
  for (int i = 0; i < kW * kH; ++i) {
    if (i == 77) continue;
    ASSERT_NEAR(hinted.depth[i], free.depth[i], 1e-3f) << i;
  }
  EXPECT_GT(free.depth[77], 0.0f);
  EXPECT_EQ(hinted.depth[77], 0.0f);
}

TEST(Raycast, APriorDepthIsOnlyWhereToStartLooking) {
  // Pixels without the frame's depth start near a recent view's depth, which may be
  // wrong by any amount without changing the hit.
  const World w = planeWorld();
  const Outputs free = cast(w, Pose::Identity());
  std::vector<float> noDepth(kW * kH, 0.0f), prior(kW * kH, 1.2f);
  prior[5] = 0.0f;
  prior[77] = 0.5f;
  prior[300] = 3.0f;
  const Outputs primed = cast(w, Pose::Identity(), noDepth.data(), prior.data());
  for (int i = 0; i < kW * kH; ++i) ASSERT_NEAR(primed.depth[i], free.depth[i], 1e-3f) << i;
}

TEST(Raycast, RaysThatMissTheVolumeOrLookAwayHitNothing) {
  const World w = planeWorld();
  Pose away = Pose::Identity();
  away.linear() = Eigen::AngleAxisf(float(M_PI), Eigen::Vector3f::UnitY()).toRotationMatrix();
  const Outputs out = cast(w, away);
  for (int i = 0; i < kW * kH; ++i) {
    ASSERT_EQ(out.depth[i], 0.0f);
    ASSERT_FALSE(out.vertices[i].valid());
    ASSERT_FALSE(out.normals[i].valid());
  }
}

TEST(Raycast, TrilinearGradientIsExactForALinearField) {
  std::vector<TsdfVoxel> tsdf(4 * 4 * 4);
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x)
        tsdf[std::size_t((z * 4 + y) * 4 + x)] = TsdfVoxel{std::int16_t(3000 * x - 2000 * y + 1000 * z - 3000), 1};
  float f;
  Float3 g;
  ASSERT_TRUE(trilinearTsdfGradient(tsdf.data(), 4, 1.3f, 0.7f, 1.9f, f, g));
  EXPECT_NEAR(f, (3000 * 1.3f - 2000 * 0.7f + 1000 * 1.9f - 3000) / 32767.0f, 1e-5f);
  EXPECT_NEAR(g.x, 3000 / 32767.0f, 1e-5f);
  EXPECT_NEAR(g.y, -2000 / 32767.0f, 1e-5f);
  EXPECT_NEAR(g.z, 1000 / 32767.0f, 1e-5f);
  EXPECT_FALSE(trilinearTsdfGradient(tsdf.data(), 4, 3.0f, 0.5f, 0.5f, f, g));  // outside [0, n-1)
  tsdf[0].weight = 0;
  EXPECT_FALSE(trilinearTsdf(tsdf.data(), 4, 0.5f, 0.5f, 0.5f, f));  // an unobserved corner
}

}  // namespace
}  // namespace hf::fusion::detail
