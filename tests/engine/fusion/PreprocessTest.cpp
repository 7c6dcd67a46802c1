// Depth preprocessing kernels against direct references: clean-up, bilateral filter,
// pyramid downsampling, vertex and normal maps.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "fusion/FusionBackends.h"
#include "fusion/PreprocessKernels.h"

namespace hf::fusion::detail {
namespace {

constexpr int kW = 40, kH = 30;

std::vector<float> stepDepth() {  // a tilted plane with a 1 m step and a few holes
  std::vector<float> d(kW * kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) d[y * kW + x] = (x < 20 ? 1.0f : 2.0f) + 0.002f * float(y) + 0.001f * float((x * 7 + y * 3) % 5);
  d[5 * kW + 5] = 0.0f;
  d[12 * kW + 30] = 0.0f;
  return d;
}

TEST(Preprocess, CleanDepthDropsNaNInfinityNegativeAndOutOfRange) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::vector<float> raw{1.0f, nan, inf, -1.0f, 0.1f, 9.0f, 0.3f, 5.0f}, clean(raw.size());
  cleanDepth(Device::cpu(), raw.data(), clean.data(), std::int64_t(raw.size()), 0.3f, 5.0f);
  EXPECT_EQ(clean, (std::vector<float>{1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.3f, 5.0f}));
}

TEST(Preprocess, BilateralFilterMatchesADirectDoublePrecisionReference) {
  const std::vector<float> depth = stepDepth();
  std::vector<float> out(depth.size());
  const float sigmaSpace = 2.0f, sigmaDepth = 0.03f;
  bilateralFilter(Device::cpu(), depth.data(), out.data(), kW, kH, sigmaSpace, sigmaDepth);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double c = depth[y * kW + x];
      double sum = 0, wsum = 0;
      if (c > 0)
        for (int dy = -2; dy <= 2; ++dy)
          for (int dx = -2; dx <= 2; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= kW || yy >= kH || depth[yy * kW + xx] <= 0) continue;
            const double dd = depth[yy * kW + xx] - c;
            const double arg = (dx * dx + dy * dy) / (2.0 * sigmaSpace * sigmaSpace) + dd * dd / (2.0 * sigmaDepth * sigmaDepth);
            const double w = std::pow(1.0 + arg / 8.0, -8.0);
            sum += w * depth[yy * kW + xx];
            wsum += w;
          }
      const double expected = c > 0 ? sum / wsum : 0.0;
      ASSERT_NEAR(out[y * kW + x], expected, 1e-5) << x << "," << y;
    }
  // Edge preserving: the 1 m step is not blurred.
  EXPECT_NEAR(out[10 * kW + 19], depth[10 * kW + 19], 0.005f);
  EXPECT_NEAR(out[10 * kW + 20], depth[10 * kW + 20], 0.005f);
}

TEST(Preprocess, GaussianFalloffStaysCloseToTheExponential) {
  for (float x = 0.0f; x < 20.0f; x += 0.01f) ASSERT_NEAR(gaussianFalloff(x), std::exp(-x), 0.035f) << x;
  EXPECT_FLOAT_EQ(gaussianFalloff(0.0f), 1.0f);
}

TEST(Preprocess, DownsampleAveragesSimilarDepthsOfEachBlock) {
  const std::vector<float> depth = stepDepth();
  std::vector<float> out((kW / 2) * (kH / 2));
  downsample(Device::cpu(), depth.data(), out.data(), kW, kH, 0.03f);
  for (int y = 0; y < kH / 2; ++y)
    for (int x = 0; x < kW / 2; ++x) {
      const float c = depth[(2 * y) * kW + 2 * x];
      double sum = 0;
      int count = 0;
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const float d = depth[(2 * y + dy) * kW + 2 * x + dx];
          if (d > 0 && std::abs(d - c) < 0.09f) sum += d, ++count;
        }
      ASSERT_NEAR(out[y * (kW / 2) + x], c > 0 ? sum / count : 0.0, 1e-6) << x << "," << y;
    }
}

TEST(Preprocess, VertexAndNormalMapsOfATiltedPlaneAreExact) {
  // Plane n . p = d with n = normalise(0.3, -0.2, -1) facing the camera, through (0, 0, 1.5).
  const Eigen::Vector3f n = Eigen::Vector3f(0.3f, -0.2f, -1.0f).normalized();
  const float fx = 50, fy = 50, cx = 19.5f, cy = 14.5f;
  std::vector<float> depth(kW * kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const Eigen::Vector3f ray((float(x) - cx) / fx, (float(y) - cy) / fy, 1.0f);
      depth[y * kW + x] = n.dot(Eigen::Vector3f(0, 0, 1.5f)) / n.dot(ray);
    }
  depth[10 * kW + 10] = 0.0f;
  std::vector<Float3> vertices(depth.size()), normals(depth.size());
  vertexNormalMap(Device::cpu(), depth.data(), vertices.data(), normals.data(), kW, kH, fx, fy, cx, cy, 0.05f);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const Float3 v = vertices[y * kW + x], nn = normals[y * kW + x];
      if (x == 10 && y == 10) {
        EXPECT_FALSE(v.valid());
        continue;
      }
      ASSERT_TRUE(v.valid());
      EXPECT_NEAR(v.x, (float(x) - cx) * depth[y * kW + x] / fx, 1e-6f);
      EXPECT_NEAR(v.z, depth[y * kW + x], 1e-6f);
      const bool border = x == 0 || y == 0 || x == kW - 1 || y == kH - 1;
      if (border) {
        EXPECT_FALSE(nn.valid()) << x << "," << y;
      } else {
        ASSERT_TRUE(nn.valid()) << x << "," << y;
        EXPECT_NEAR(nn.x, n.x(), 1e-4f);
        EXPECT_NEAR(nn.y, n.y(), 1e-4f);
        EXPECT_NEAR(nn.z, n.z(), 1e-4f);
      }
    }
}

TEST(Preprocess, NormalsNeedDepthOnOneSideAtLeast) {
  std::vector<float> depth(kW * kH, 1.0f);
  depth[10 * kW + 9] = depth[10 * kW + 11] = 0.0f;  // (10, 10) has no horizontal neighbour
  depth[20 * kW + 11] = 0.0f;                       // (10, 20) has one
  std::vector<Float3> vertices(depth.size()), normals(depth.size());
  vertexNormalMap(Device::cpu(), depth.data(), vertices.data(), normals.data(), kW, kH, 50, 50, 19.5f, 14.5f, 0.05f);
  EXPECT_FALSE(normals[10 * kW + 10].valid());
  ASSERT_TRUE(normals[20 * kW + 10].valid());
  EXPECT_NEAR(normals[20 * kW + 10].z, -1.0f, 1e-5f);
}

TEST(Preprocess, NormalsAreInvalidAcrossADepthJump) {
  const std::vector<float> depth = stepDepth();
  std::vector<Float3> vertices(depth.size()), normals(depth.size());
  vertexNormalMap(Device::cpu(), depth.data(), vertices.data(), normals.data(), kW, kH, 50, 50, 19.5f, 14.5f, 0.05f);
  EXPECT_FALSE(normals[10 * kW + 19].valid());
  EXPECT_FALSE(normals[10 * kW + 20].valid());
  EXPECT_TRUE(normals[10 * kW + 10].valid());
}

}  // namespace
}  // namespace hf::fusion::detail
