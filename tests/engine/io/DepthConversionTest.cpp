#include "hf/io/DepthConversion.h"

#include <gtest/gtest.h>

#include <limits>

namespace hf::io {
namespace {

TEST(DepthConversion, MetresRoundToTheNearestMillimetre) {
  EXPECT_EQ(metresToMillimetres(1.0f), 1000);
  EXPECT_EQ(metresToMillimetres(1.2344f), 1234);
  EXPECT_EQ(metresToMillimetres(1.2346f), 1235);
  EXPECT_EQ(metresToMillimetres(0.0004f), 0);
  EXPECT_EQ(metresToMillimetres(65.535f), 65535);
}

TEST(DepthConversion, NoDepthAndOutOfRangeBecomeZero) {
  EXPECT_EQ(metresToMillimetres(0.0f), 0);
  EXPECT_EQ(metresToMillimetres(-1.0f), 0);
  EXPECT_EQ(metresToMillimetres(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(metresToMillimetres(std::numeric_limits<float>::infinity()), 0);
  EXPECT_EQ(metresToMillimetres(65.536f), 0);
  EXPECT_EQ(metresToMillimetres(1e9f), 0);
}

TEST(DepthConversion, MillimetresToMetresAndBackIsExactForEveryValue) {
  for (int mm = 0; mm <= 65535; ++mm)
    ASSERT_EQ(metresToMillimetres(millimetresToMetres(std::uint16_t(mm))), mm) << mm;
  EXPECT_EQ(millimetresToMetres(0), 0.0f);
}

TEST(DepthConversion, TumUnitsAreFifthsOfAMillimetre) {
  EXPECT_FLOAT_EQ(depthFromUnits(5000, kTumMetresPerUnit), 1.0f);
  EXPECT_FLOAT_EQ(depthFromUnits(7400, kTumMetresPerUnit), 1.48f);
  for (int units = 0; units <= 65535; ++units)
    ASSERT_EQ(depthToUnits(depthFromUnits(std::uint16_t(units), kTumMetresPerUnit), kTumMetresPerUnit), units);
}

TEST(DepthConversion, ImagesConvertPerPixelWithAnExtraInvalidValue) {
  Image<std::uint16_t> raw(3, 1);
  raw(0, 0) = 0;
  raw(1, 0) = 1500;
  raw(2, 0) = 65535;
  const Image<float> plain = depthImageFromMillimetres(raw);
  EXPECT_FLOAT_EQ(plain(2, 0), 65.535f);
  const Image<float> sevenScenes = depthImageFromUnits(raw, kMillimetre, 65535);
  EXPECT_EQ(sevenScenes(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(sevenScenes(1, 0), 1.5f);
  EXPECT_EQ(sevenScenes(2, 0), 0.0f);
  EXPECT_EQ(depthImageToMillimetres(depthImageFromMillimetres(raw)), raw);
}

}  // namespace
}  // namespace hf::io
