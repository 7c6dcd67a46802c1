// The AVX2 responses of the CPU histogram pass (forest/ResponsesSimd.h) against the
// shared scalar kernel featureResponseInverseDepth, bit for bit (NaNs included), on random
// features: depth and colour (RGB and CIELab), mixed and homogeneous groups of 8, feature
// counts that are not multiples of 8, regions clipped by or fully outside the image,
// depth regions without valid pixels, and query depths from near to far.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "forest/ResponsesSimd.h"
#include "hf/forest/FeatureImages.h"

namespace hf::forest::detail {
namespace {

FeatureImages randomImages(int w, int h, bool lab, std::mt19937& rng) {
  Image<Rgb8> color(w, h);
  Image<float> depth(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      color(x, y) = Rgb8{std::uint8_t(rng() % 256), std::uint8_t(rng() % 256), std::uint8_t(rng() % 256)};
      // A block of holes (depth regions without a valid pixel) and 20 % scattered ones.
      const bool hole = (x < w / 4 && y < h / 3) || rng() % 5 == 0;
      depth(x, y) = hole ? 0.0f : 0.3f + float(rng() % 9000) * 0.001f;
    }
  return computeFeatureImages(color.view(), depth.view(), FeatureImageOptions{lab, false});
}

std::vector<Feature> randomFeatures(int count, int boxRadius, int regionSize, bool sortedByType, std::mt19937& rng) {
  std::vector<Feature> features;
  for (int f = 0; f < count; ++f) {
    Feature ft;
    ft.type = rng() % 2 == 0 ? FeatureType::Depth : FeatureType::Colour;
    if (ft.type == FeatureType::Colour) {
      ft.channel1 = std::uint8_t(rng() % 3);
      ft.channel2 = std::uint8_t(rng() % 3);
    }
    auto offset = [&] { return std::int16_t(int(rng() % std::uint32_t(2 * boxRadius + 1)) - boxRadius); };
    auto extent = [&] { return std::int16_t(rng() % std::uint32_t(regionSize + 1)); };
    ft.offset1x = offset(), ft.offset1y = offset(), ft.region1x = extent(), ft.region1y = extent();
    ft.offset2x = offset(), ft.offset2y = offset(), ft.region2x = extent(), ft.region2y = extent();
    features.push_back(ft);
  }
  if (sortedByType)  // as the trainer orders them: homogeneous groups but one
    std::stable_sort(features.begin(), features.end(),
                     [](const Feature& a, const Feature& b) { return a.type < b.type; });
  return features;
}

struct Tally {
  long compared = 0, nan = 0, depthValid = 0, colourValid = 0;
};

void expectSimdEqualsScalar(const FeatureImages& images, const std::vector<Feature>& features, int samples,
                            std::mt19937& rng, Tally& tally) {
  FeatureLanes lanes = makeFeatureLanes(features);
  lanes.scalarLoads = rng() % 2 == 0;  // corners by vpgather or by scalar loads: the same bits
  lanes.wide = cpuHasWideResponses() && rng() % 3 != 0;  // 16 lanes in AVX-512 or 8 in AVX2
  const FeatureImagesView view = images.view();
  const int F = int(features.size());
  // Blocks of 8, 16 or 64 features (one row when 64 ≥ F) three block widths apart, the
  // rest guard values: the SIMD path must write exactly the F responses' places.
  const int blockWidth = 8 << (rng() % 4);  // 8, 16, 32 or 64
  const int blocks = (F + blockWidth - 1) / blockWidth;
  const std::int64_t blockStride = 3 * blockWidth;
  std::vector<float> simd(std::size_t(blocks * blockStride));
  std::vector<float> scalar(static_cast<std::size_t>(F));
  const float guard = 12345.0f;
  for (int k = 0; k < samples; ++k) {
    const int x = int(rng() % std::uint32_t(images.width())), y = int(rng() % std::uint32_t(images.height()));
    float depth = images.depth()(x, y);
    if (!(depth > 0.0f)) depth = 0.2f + float(rng() % 100) * 0.1f;  // any query depth, the kernels don't care
    const float inv = exact::div(1.0f, depth);
    std::fill(simd.begin(), simd.end(), guard);
    sampleResponsesSimd(lanes, view, x, y, inv, simd.data(), blockWidth, blockStride);
    auto at = [&](int f) { return simd[std::size_t(std::int64_t(f / blockWidth) * blockStride + f % blockWidth)]; };
    long written = 0;
    for (const float v : simd) written += v != guard ? 1 : 0;
    ASSERT_EQ(written, F) << "wrote outside the responses' places, F = " << F << ", block " << blockWidth;
    for (int f = 0; f < F; ++f)
      scalar[std::size_t(f)] = featureResponseInverseDepth(view, features[std::size_t(f)], x, y, inv);
    for (int f = 0; f < F; ++f) {
      const float a = scalar[std::size_t(f)], b = at(f);
      ASSERT_EQ(std::memcmp(&a, &b, sizeof(float)), 0)
          << "feature " << f << " of " << F << " ("
          << (features[std::size_t(f)].type == FeatureType::Depth ? "depth" : "colour") << ") at (" << x << ", " << y
          << "), depth " << depth << ": scalar " << a << ", SIMD " << b;
      ++tally.compared;
      if (std::isnan(a))
        ++tally.nan;
      else if (features[std::size_t(f)].type == FeatureType::Depth)
        ++tally.depthValid;
      else
        ++tally.colourValid;
    }
  }
}

TEST(ResponsesSimd, EqualsTheScalarKernelBitForBit) {
  if (!cpuHasSimdResponses()) GTEST_SKIP() << "this CPU or build has no AVX2";
  std::mt19937 rng(20261218);
  Tally tally;
  for (const bool lab : {false, true}) {
    const FeatureImages images = randomImages(97, 61, lab, rng);
    for (const int count : {1, 7, 8, 13, 64, 250})
      for (const bool sorted : {false, true}) {
        // Thesis sizes (60, 3) and wide regions with offsets far outside the image.
        expectSimdEqualsScalar(images, randomFeatures(count, 60, 3, sorted, rng), 60, rng, tally);
        expectSimdEqualsScalar(images, randomFeatures(count, 3000, 400, sorted, rng), 20, rng, tally);
      }
  }
  // The comparison covers every kind of response.
  EXPECT_GT(tally.nan, tally.compared / 50);
  EXPECT_GT(tally.depthValid, tally.compared / 10);
  EXPECT_GT(tally.colourValid, tally.compared / 10);
}

TEST(ResponsesSimd, LargeDepthSumsRoundAsTheScalarConversion) {
  // Region sums above 2^24 mm (big regions of far depth) are not exact in float: the
  // SIMD unsigned conversion must round them as the scalar one does.
  if (!cpuHasSimdResponses()) GTEST_SKIP() << "this CPU or build has no AVX2";
  std::mt19937 rng(7);
  const int w = 640, h = 480;
  Image<Rgb8> color(w, h);
  Image<float> depth(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      color(x, y) = Rgb8{std::uint8_t(rng() % 256), std::uint8_t(rng() % 256), std::uint8_t(rng() % 256)};
      depth(x, y) = 26.0f + float(rng() % 500) * 0.001f;  // 26 m: a 401×401 region sums to ~4.2·10⁹ mm
    }
  const FeatureImages images = computeFeatureImages(color.view(), depth.view(), {});
  std::vector<Feature> features = randomFeatures(40, 200, 200, true, rng);
  for (Feature& f : features) {  // regions of 301² to 401² pixels: sums above 2^31 (signed conversion fails)
    f.type = FeatureType::Depth;
    f.region1x = std::int16_t(150 + rng() % 51), f.region1y = std::int16_t(150 + rng() % 51);
    f.region2x = std::int16_t(150 + rng() % 51), f.region2y = std::int16_t(150 + rng() % 51);
  }
  Tally tally;
  for (int k = 0; k < 50; ++k) {
    std::mt19937 local(static_cast<unsigned>(k));
    const int x = int(local() % std::uint32_t(w)), y = int(local() % std::uint32_t(h));
    FeatureLanes lanes = makeFeatureLanes(features);
    lanes.scalarLoads = k % 2 == 0;
    lanes.wide = cpuHasWideResponses() && k % 4 < 2;
    std::vector<float> simd(std::size_t(lanes.padded));
    const float inv = exact::div(1.0f, 1.0f);  // depth 1 m: regions up to 401 pixels wide
    sampleResponsesSimd(lanes, images.view(), x, y, inv, simd.data(), lanes.padded, lanes.padded);
    for (std::size_t f = 0; f < features.size(); ++f) {
      const float a = featureResponseInverseDepth(images.view(), features[f], x, y, inv), b = simd[f];
      ASSERT_EQ(std::memcmp(&a, &b, sizeof(float)), 0) << "feature " << f << ": scalar " << a << ", SIMD " << b;
      tally.depthValid += std::isnan(a) ? 0 : 1;
    }
  }
  EXPECT_GT(tally.depthValid, 1000);
}

TEST(ResponsesSimd, LanesGroupFeaturesByKind) {
  std::vector<Feature> features(19);
  for (int f = 8; f < 19; ++f) {
    features[std::size_t(f)].type = FeatureType::Colour;
    features[std::size_t(f)].channel2 = 2;
  }
  features[10].type = FeatureType::Depth;
  features[10].channel2 = 0;
  const FeatureLanes lanes = makeFeatureLanes(features);
  EXPECT_EQ(lanes.count, 19);
  EXPECT_EQ(lanes.padded, 24);
  ASSERT_EQ(lanes.groupKind.size(), 3u);
  EXPECT_EQ(lanes.groupKind[0], 0);  // all depth
  EXPECT_EQ(lanes.groupKind[1], 2);  // mixed
  EXPECT_EQ(lanes.groupKind[2], 1);  // colour, padded with copies of the last feature
  EXPECT_EQ(lanes.plane2[18], kColourPlane0 + 2);
  EXPECT_EQ(lanes.plane2[23], kColourPlane0 + 2);
}

}  // namespace
}  // namespace hf::forest::detail
