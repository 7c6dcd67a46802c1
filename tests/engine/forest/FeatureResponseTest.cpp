// Feature responses from the integral planes equal a direct computation over the
// region's pixels (no integral images), for depth and colour features, RGB and CIELab.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "forest/FeatureImagesBackends.h"
#include "forest/FeatureImagesImpl.h"
#include "forest/FeatureImagesKernels.h"
#include "hf/forest/FeatureImages.h"

namespace hf::forest {
namespace {

struct Frame {
  Image<Rgb8> color;
  Image<float> depth;
};

Frame randomFrame(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  Frame f{Image<Rgb8>(w, h), Image<float>(w, h)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      f.color(x, y) = Rgb8{std::uint8_t(rng() % 256), std::uint8_t(rng() % 256), std::uint8_t(rng() % 256)};
      f.depth(x, y) = rng() % 5 == 0 ? 0.0f : 0.5f + float(rng() % 4000) * 0.001f;  // 20% holes
    }
  return f;
}

/// A random feature: offsets in [-maxOffset, maxOffset], half-extents in [minExtent, maxExtent].
Feature randomTestFeature(std::mt19937& rng, int maxOffset, int minExtent, int maxExtent) {
  Feature f;
  f.type = rng() % 2 ? FeatureType::Depth : FeatureType::Colour;
  if (f.type == FeatureType::Colour) {
    f.channel1 = std::uint8_t(rng() % 3);
    f.channel2 = std::uint8_t(rng() % 3);
  }
  auto offset = [&] { return std::int16_t(int(rng() % unsigned(2 * maxOffset + 1)) - maxOffset); };
  auto extent = [&] { return std::int16_t(minExtent + int(rng() % unsigned(maxExtent - minExtent + 1))); };
  f.offset1x = offset(), f.offset1y = offset(), f.offset2x = offset(), f.offset2y = offset();
  f.region1x = extent(), f.region1y = extent(), f.region2x = extent(), f.region2y = extent();
  return f;
}

/// θ computed pixel by pixel from the frame itself.
float directResponse(const Frame& f, const Feature& feature, int x, int y, float d, bool lab) {
  auto region = [&](int ox, int oy, int rx, int ry, int channel, bool depthFeature, bool& ok) {
    const float inv = 1.0f / d;
    const int cx = x + int(float(ox) * inv), cy = y + int(float(oy) * inv);
    const int hx = int(float(rx) * inv), hy = int(float(ry) * inv);
    double sum = 0;
    long count = 0;
    for (int yy = cy - hy; yy <= cy + hy; ++yy)
      for (int xx = cx - hx; xx <= cx + hx; ++xx) {
        if (xx < 0 || yy < 0 || xx >= f.color.width() || yy >= f.color.height()) continue;
        if (depthFeature) {
          const float z = f.depth(xx, yy);
          if (z > 0) {
            sum += std::lround(double(z) * 1000.0);
            ++count;
          }
        } else {
          const Rgb8 c = f.color(xx, yy);
          double v;
          if (lab) {
            std::int32_t l[3];
            detail::labFixedPoint(c, detail::srgbLinearTable(), l);
            v = l[channel];
          } else {
            v = channel == 0 ? c.r : channel == 1 ? c.g : c.b;
          }
          sum += v;
          ++count;
        }
      }
    ok = count > 0;
    return count ? sum / double(count) : 0.0;
  };
  bool okA, okB;
  const bool depthFeature = feature.type == FeatureType::Depth;
  const double a = region(feature.offset1x, feature.offset1y, feature.region1x, feature.region1y, feature.channel1,
                          depthFeature, okA);
  const double b = region(feature.offset2x, feature.offset2y, feature.region2x, feature.region2y, feature.channel2,
                          depthFeature, okB);
  if (!okA || !okB) return std::nanf("");
  const double scale = depthFeature ? 0.001 : (lab ? 1.0 / 16.0 : 1.0);
  return float((a - b) * scale);
}

void expectResponsesMatch(bool lab) {
  const Frame frame = randomFrame(80, 60, lab ? 3u : 4u);
  const FeatureImages images = computeFeatureImages(frame.color.view(), frame.depth.view(), {lab, false});
  std::mt19937 rng(11);
  int checked = 0, invalid = 0;
  for (int k = 0; k < 4000; ++k) {
    const Feature f = randomTestFeature(rng, 60, 1, 12);
    const int x = int(rng() % 80), y = int(rng() % 60);
    const float d = frame.depth(x, y);
    if (!(d > 0)) continue;
    const float expected = directResponse(frame, f, x, y, d, lab);
    const float actual = featureResponse(images.view(), f, x, y, d);
    if (std::isnan(expected)) {
      EXPECT_TRUE(std::isnan(actual));
      ++invalid;
      continue;
    }
    EXPECT_NEAR(actual, expected, 1e-5f * std::max(1.0f, std::abs(expected))) << "feature " << k;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(invalid, 10);  // regions fully outside the image are exercised
}

TEST(FeatureResponse, RgbAndDepthEqualDirectComputation) { expectResponsesMatch(false); }
TEST(FeatureResponse, CieLabEqualsDirectComputation) { expectResponsesMatch(true); }

TEST(FeatureResponse, CieLabOfKnownColours) {
  std::int32_t white[3], red[3];
  detail::labFixedPoint(Rgb8{255, 255, 255}, detail::srgbLinearTable(), white);
  detail::labFixedPoint(Rgb8{255, 0, 0}, detail::srgbLinearTable(), red);
  EXPECT_NEAR(white[0] / 16.0, 100.0, 0.1);
  EXPECT_NEAR(white[1] / 16.0, 0.0, 0.1);
  EXPECT_NEAR(white[2] / 16.0, 0.0, 0.1);
  EXPECT_NEAR(red[0] / 16.0, 53.24, 0.1);  // sRGB red in CIELab (D65)
  EXPECT_NEAR(red[1] / 16.0, 80.09, 0.2);
  EXPECT_NEAR(red[2] / 16.0, 67.20, 0.2);
}

TEST(FeatureResponse, DepthFillingFillsHolesFromTheRow) {
  Image<Rgb8> color(8, 1);
  Image<float> depth(8, 1, 0.0f);
  depth(1, 0) = 1.0f;
  depth(5, 0) = 2.0f;
  const FeatureImages images = computeFeatureImages(color.view(), depth.view(), {false, true});
  EXPECT_EQ(images.depth()(0, 0), 1.0f);
  EXPECT_EQ(images.depth()(3, 0), 2.0f);  // tie between 1 m and 2 m: the farther
  EXPECT_EQ(images.depth()(7, 0), 2.0f);
}

TEST(FeatureResponse, FeatureImagesCopyTheirBlock) {
  // Planes and depth share one block: a copy owns its own, with the same contents.
  const Frame f = randomFrame(23, 17, 9);
  FeatureImages images = computeFeatureImages(f.color.view(), f.depth.view(), {true, false});
  const FeatureImages copy = images;
  ASSERT_EQ(copy.planes().size(), std::size_t(24 * 18 * kFeaturePlaneCount));
  EXPECT_NE(copy.planes().data(), images.planes().data());
  EXPECT_TRUE(std::equal(copy.planes().begin(), copy.planes().end(), images.planes().begin()));
  EXPECT_NE(copy.depth().data, images.depth().data);
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 23; ++x) ASSERT_EQ(copy.depth()(x, y), f.depth(x, y));
  EXPECT_TRUE(copy.useCIELab());
  EXPECT_EQ(copy.sizeBytes(), images.sizeBytes());
  const FeatureImages moved = std::move(images);
  EXPECT_TRUE(std::equal(copy.planes().begin(), copy.planes().end(), moved.planes().begin()));
  images = FeatureImages();
  EXPECT_TRUE(images.planes().empty());
  EXPECT_EQ(images.view().planes, nullptr);
}

TEST(FeatureResponse, CpuRowWalkGivesThePlanesOfTheCudaPasses) {
  // The CPU builds the planes in one row-by-row walk, CUDA in element-parallel passes;
  // run the CUDA algorithm on the host and require the very same planes and depth.
  for (const bool lab : {false, true})
    for (const bool fill : {false, true}) {
      const Frame f = randomFrame(37, 23, 11);
      const int w = f.color.width(), h = f.color.height();
      std::vector<std::uint32_t> rows(std::size_t((w + 1) * (h + 1) * kFeaturePlaneCount), 7u);
      std::vector<std::uint32_t> passes(rows.size(), 9u);
      std::vector<float> rowsDepth(std::size_t(w * h)), passesDepth(std::size_t(w * h));
      detail::featurePlanesRows(f.color.data(), f.depth.data(), rowsDepth.data(), rows.data(),
                                detail::srgbLinearTable(), w, h, lab, fill);
      detail::featurePlanesPasses<Backend::Cpu>(f.color.data(), f.depth.data(), passesDepth.data(), passes.data(),
                                                detail::srgbLinearTable(), w, h, lab, fill,
                                                PlaneLayout::interleaved());
      EXPECT_EQ(rows, passes) << "lab " << lab << " fill " << fill;
      EXPECT_EQ(rowsDepth, passesDepth) << "lab " << lab << " fill " << fill;
      EXPECT_NE(rows.back(), 0u);
      // The GPU's planar layout: the same values, each where PlaneLayout puts it.
      const PlaneLayout planar = PlaneLayout::planar(w, h);
      std::vector<std::uint32_t> planarPasses(rows.size(), 5u);
      detail::featurePlanesPasses<Backend::Cpu>(f.color.data(), f.depth.data(), passesDepth.data(),
                                                planarPasses.data(), detail::srgbLinearTable(), w, h, lab, fill,
                                                planar);
      int mismatches = 0;
      for (std::int64_t i = 0; i < std::int64_t(w + 1) * (h + 1); ++i)
        for (int p = 0; p < kFeaturePlaneCount; ++p)
          mismatches += rows[std::size_t(i * kFeaturePlaneCount + p)] != planarPasses[std::size_t(planar.index(p, i))];
      EXPECT_EQ(mismatches, 0) << "lab " << lab << " fill " << fill;
    }
}

TEST(FeatureResponse, PlanarLayoutGivesTheSameResponses) {
  // The same planes in both layouts: every feature's response, bit for bit.
  const Frame f = randomFrame(53, 41, 5);
  const int w = f.color.width(), h = f.color.height();
  const PlaneLayout planar = PlaneLayout::planar(w, h);
  for (const bool lab : {false, true}) {
    const FeatureImages images = computeFeatureImages(f.color.view(), f.depth.view(), {lab, false});
    std::vector<std::uint32_t> planes(images.planes().size());
    for (std::int64_t i = 0; i < std::int64_t(w + 1) * (h + 1); ++i)
      for (int p = 0; p < kFeaturePlaneCount; ++p)
        planes[std::size_t(planar.index(p, i))] = images.planes()[std::size_t(i * kFeaturePlaneCount + p)];
    FeatureImagesView view = images.view();
    view.planes = planes.data();
    view.layout = planar;
    // And the GPU's per-pixel colour values, for 1×1 regions.
    std::vector<std::uint32_t> scratch(planes.size());
    std::vector<float> depthOut(std::size_t(w) * std::size_t(h));
    std::vector<std::int16_t> pixelColour(3 * std::size_t(w) * std::size_t(h), std::int16_t(-999));
    detail::featurePlaneValues<Backend::Cpu>(f.color.data(), f.depth.data(), depthOut.data(), scratch.data(),
                                             detail::srgbLinearTable(), w, h, lab, false, planar, pixelColour.data());
    view.pixelColour = pixelColour.data();
    int singlePixelRegions = 0;
    std::mt19937 rng(17);
    int compared = 0;
    for (int k = 0; k < 2000; ++k) {
      const Feature feature = randomTestFeature(rng, 20, 0, 3);
      const int x = int(rng() % unsigned(w)), y = int(rng() % unsigned(h));
      const float d = images.view().depthAt(x, y);
      if (d <= 0.0f) continue;
      const float a = featureResponse(images.view(), feature, x, y, d);
      const float b = featureResponse(view, feature, x, y, d);
      singlePixelRegions += scaleByDepth(feature.region1x, exact::div(1.0f, d)) == 0 &&
                            scaleByDepth(feature.region1y, exact::div(1.0f, d)) == 0;
      EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "feature " << k << " at " << x << "," << y;
      ++compared;
    }
    EXPECT_GT(compared, 1000);
    EXPECT_GT(singlePixelRegions, 200);
  }
}

TEST(FeatureResponse, MismatchedSizesAreRejected) {
  Image<Rgb8> color(8, 4);
  Image<float> depth(8, 5);
  EXPECT_THROW(computeFeatureImages(color.view(), depth.view(), {}), Error);
}

}  // namespace
}  // namespace hf::forest
