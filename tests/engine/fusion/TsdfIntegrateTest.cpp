// TSDF integration against a direct per-voxel reference (every voxel projected on its
// own, no column clipping), running average and weight cap, colour.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fusion/FusionBackends.h"

namespace hf::fusion::detail {
namespace {

constexpr int kW = 64, kH = 48, kN = 40;

struct Scene {
  IntegrateParams params;
  std::vector<float> depth;
  std::vector<Rgb8> color;
};

// A 1.2 m volume seen from a camera 0.3 m in front of it, turned by a few degrees; the
// depth is a tilted plane with a box in front and some holes.
Scene makeSetup() {
  Scene s;
  VolumeParams& v = s.params.volume;
  v.n = kN;
  v.voxelSize = 1.2f / kN;
  v.truncation = 4.0f * v.voxelSize;
  v.maxWeight = 64.0f;
  Pose worldFromVolume = Pose::Identity();
  worldFromVolume.translation() = Eigen::Vector3f(-0.6f, -0.6f, 0.3f);
  Pose worldFromCamera = Pose::Identity();
  worldFromCamera.linear() = (Eigen::AngleAxisf(0.08f, Eigen::Vector3f::UnitY()) *
                              Eigen::AngleAxisf(-0.05f, Eigen::Vector3f::UnitX())).toRotationMatrix();
  v.worldFromVolume = Rigid3f::fromPose(worldFromVolume);
  v.volumeFromWorld = Rigid3f::fromPose(worldFromVolume.inverse());
  s.params.cameraFromVolume = Rigid3f::fromPose(worldFromCamera.inverse() * worldFromVolume);
  s.params.fx = s.params.fy = 60.0f;
  s.params.cx = 31.5f;
  s.params.cy = 23.5f;
  s.params.width = kW;
  s.params.height = kH;
  s.params.minDepth = 0.3f;
  s.params.maxDepth = 5.0f;
  s.depth.resize(kW * kH);
  s.color.resize(kW * kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      float d = 1.1f + 0.004f * float(x) - 0.002f * float(y);
      if (x > 20 && x < 36 && y > 14 && y < 30) d = 0.8f;
      if ((x * 13 + y * 7) % 23 == 0) d = 0.0f;
      s.depth[y * kW + x] = d;
      s.color[y * kW + x] = Rgb8{std::uint8_t(4 * x), std::uint8_t(5 * y), 77};
    }
  return s;
}

// The update of one voxel, written directly from the definition.
void referenceIntegrate(const Scene& s, std::vector<TsdfVoxel>& tsdf) {
  const VolumeParams& v = s.params.volume;
  for (int z = 0; z < kN; ++z)
    for (int y = 0; y < kN; ++y)
      for (int x = 0; x < kN; ++x) {
        float px, py, pz;
        s.params.cameraFromVolume.apply((x + 0.5f) * v.voxelSize, (y + 0.5f) * v.voxelSize, (z + 0.5f) * v.voxelSize,
                                        px, py, pz);
        if (pz < s.params.minDepth - v.truncation || pz > s.params.maxDepth + v.truncation) continue;
        const int u = int(std::floor(s.params.fx * px / pz + s.params.cx + 0.5f));
        const int vv = int(std::floor(s.params.fy * py / pz + s.params.cy + 0.5f));
        if (u < 0 || vv < 0 || u >= kW || vv >= kH) continue;
        const float d = s.depth[vv * kW + u];
        if (d <= 0) continue;
        const float sdf = d - pz;
        if (sdf < -v.truncation) continue;
        TsdfVoxel& voxel = tsdf[std::size_t(v.index(x, y, z))];
        const float f = std::min(1.0f, sdf / v.truncation);
        const float w = voxel.weight;
        const float t = (voxel.tsdf / 32767.0f * w + f) / (w + 1.0f);
        voxel.tsdf = std::int16_t(std::lround(t * 32767.0f));
        voxel.weight = std::uint16_t(std::min(w + 1.0f, v.maxWeight));
      }
}

TEST(TsdfIntegrate, EveryVoxelMatchesADirectPerVoxelReference) {
  const Scene s = makeSetup();
  std::vector<TsdfVoxel> tsdf(kN * kN * kN), reference(kN * kN * kN);
  for (int pass = 0; pass < 2; ++pass) {
    integrate(Device::cpu(), s.params, s.depth.data(), nullptr, tsdf.data(), nullptr);
    referenceIntegrate(s, reference);
  }
  int updated = 0, weightMismatches = 0, valueMismatches = 0;
  for (std::size_t i = 0; i < tsdf.size(); ++i) {
    updated += reference[i].weight > 0;
    if (tsdf[i].weight != reference[i].weight) {
      ++weightMismatches;
    } else if (std::abs(int(tsdf[i].tsdf) - int(reference[i].tsdf)) > 2) {
      ++valueMismatches;
    }
  }
  EXPECT_GT(updated, kN * kN * kN / 4);  // the frustum covers much of the volume
  // Voxel centres computed incrementally round differently from the direct transform:
  // a voxel whose projection lies on a pixel boundary may pick the neighbouring pixel.
  EXPECT_LE(weightMismatches, updated / 1000 + 2);
  EXPECT_LE(valueMismatches, updated / 200 + 2);
}

TEST(TsdfIntegrate, WeightsAreCappedAndTheAverageOfEqualObservationsIsStable) {
  Scene s = makeSetup();
  s.params.volume.maxWeight = 3.0f;
  std::vector<TsdfVoxel> once(kN * kN * kN), many(kN * kN * kN);
  integrate(Device::cpu(), s.params, s.depth.data(), nullptr, once.data(), nullptr);
  for (int i = 0; i < 6; ++i) integrate(Device::cpu(), s.params, s.depth.data(), nullptr, many.data(), nullptr);
  for (std::size_t i = 0; i < once.size(); ++i) {
    ASSERT_EQ(many[i].weight, once[i].weight ? 3 : 0);
    ASSERT_NEAR(many[i].tsdf, once[i].tsdf, 2);
  }
}

TEST(TsdfIntegrate, NearPixelsAddMoreWeightThanFarOnes) {
  EXPECT_EQ(observationWeight(0.0f, 0.7f), 1.0f);  // off
  EXPECT_EQ(observationWeight(2.0f, 1.0f), 4.0f);
  EXPECT_EQ(observationWeight(2.0f, 0.8f), 6.0f);  // 6.25 rounds to 6
  EXPECT_EQ(observationWeight(2.0f, 1.5f), 2.0f);  // 1.78
  EXPECT_EQ(observationWeight(2.0f, 3.0f), 1.0f);  // far: at least 1
  // The box (0.8 m) and the plane (1.1-1.3 m) of one frame, nearWeightDepth 1.2 m:
  // voxels next to the box get round(2.25) = 2, those next to the plane 1.
  Scene s = makeSetup();
  s.params.nearWeightDepth = 1.2f;
  std::vector<TsdfVoxel> tsdf(kN * kN * kN);
  integrate(Device::cpu(), s.params, s.depth.data(), nullptr, tsdf.data(), nullptr);
  int two = 0, one = 0, other = 0;
  for (const TsdfVoxel& v : tsdf) {
    two += v.weight == 2;
    one += v.weight == 1;
    other += v.weight > 2;
  }
  EXPECT_GT(two, 100);
  EXPECT_GT(one, 100);
  EXPECT_EQ(other, 0);
}

TEST(TsdfIntegrate, VoxelsBehindTheSurfaceBeyondTheTruncationAreUntouched) {
  const Scene s = makeSetup();
  std::vector<TsdfVoxel> tsdf(kN * kN * kN);
  integrate(Device::cpu(), s.params, s.depth.data(), nullptr, tsdf.data(), nullptr);
  // Along the optical axis of the centre pixel (depth 0.8 m, the box), voxels at camera
  // z > 0.8 + truncation stay unobserved, those just in front read about (d - z) / trunc.
  const VolumeParams& v = s.params.volume;
  int checked = 0;
  for (int z = 0; z < kN; ++z)
    for (int y = 0; y < kN; ++y)
      for (int x = 0; x < kN; ++x) {
        float px, py, pz;
        s.params.cameraFromVolume.apply((x + 0.5f) * v.voxelSize, (y + 0.5f) * v.voxelSize, (z + 0.5f) * v.voxelSize,
                                        px, py, pz);
        const float u = s.params.fx * px / pz + s.params.cx, vv = s.params.fy * py / pz + s.params.cy;
        if (std::abs(u - 28.0f) > 0.3f || std::abs(vv - 22.0f) > 0.3f) continue;
        const TsdfVoxel voxel = tsdf[std::size_t(v.index(x, y, z))];
        if (pz > 0.8f + v.truncation + 1e-4f) {
          EXPECT_EQ(voxel.weight, 0);
        }
        if (pz < 0.8f + v.truncation - 1e-4f && pz > 0.8f - v.truncation) {
          EXPECT_EQ(voxel.weight, 1);
          EXPECT_NEAR(voxel.tsdf / 32767.0f, (0.8f - pz) / v.truncation, 1e-3f);
          ++checked;
        }
      }
  EXPECT_GT(checked, 0);
}

TEST(TsdfIntegrate, ColourIsAveragedNearTheSurfaceOnly) {
  const Scene s = makeSetup();
  std::vector<TsdfVoxel> tsdf(kN * kN * kN);
  std::vector<ColorVoxel> colors(kN * kN * kN);
  integrate(Device::cpu(), s.params, s.depth.data(), s.color.data(), tsdf.data(), colors.data());
  int coloured = 0, freeSpaceColoured = 0;
  for (std::size_t i = 0; i < tsdf.size(); ++i) {
    if (colors[i].weight) {
      ++coloured;
      ASSERT_GT(tsdf[i].weight, 0);
      ASSERT_EQ(colors[i].b, 77);
      freeSpaceColoured += tsdf[i].tsdf == 32767;  // only where sdf rounds up to the truncation
    } else if (tsdf[i].weight) {
      ASSERT_GT(tsdf[i].tsdf, 32000) << "a voxel in the band without colour";
    }
  }
  EXPECT_GT(coloured, 100);
  EXPECT_LE(freeSpaceColoured, coloured / 50);
}

}  // namespace
}  // namespace hf::fusion::detail
