#include "hf/io/DepthSummary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hf::io {
namespace {

TEST(DepthSummary, IgnoresZeroNegativeAndNonFiniteDepth) {
  Image<float> depth(3, 2, 0.0f);
  depth(0, 0) = 1.0f;
  depth(1, 0) = 3.0f;
  depth(2, 0) = 2.0f;
  depth(0, 1) = -1.0f;
  depth(1, 1) = std::numeric_limits<float>::quiet_NaN();
  const DepthSummary summary = summarizeDepth(depth);
  EXPECT_EQ(summary.validPixels, 3);
  EXPECT_DOUBLE_EQ(summary.validFraction, 0.5);
  EXPECT_DOUBLE_EQ(summary.minMetres, 1.0);
  EXPECT_DOUBLE_EQ(summary.medianMetres, 2.0);
  EXPECT_DOUBLE_EQ(summary.maxMetres, 3.0);
}

TEST(DepthSummary, AnImageWithoutDepthIsAllZero) {
  const DepthSummary summary = summarizeDepth(Image<float>(4, 4, 0.0f));
  EXPECT_EQ(summary.validPixels, 0);
  EXPECT_EQ(summary.validFraction, 0.0);
  EXPECT_EQ(summary.medianMetres, 0.0);
}

}  // namespace
}  // namespace hf::io
