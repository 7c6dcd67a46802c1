// The Hough grid reduced where it lies (Detector::houghProjection, houghCellsAbove)
// gives what the whole downloaded grid (houghSpace) gives on the host.

#include <gtest/gtest.h>

#include <cmath>

#include "DetectTestSupport.h"
#include "TestSupport.h"
#include "hf/core/Error.h"
#include "hf/detect/Detector.h"
#include "hf/detect/Overlay.h"

namespace hf::detect {
namespace {

class HoughProjectionTest : public ::testing::TestWithParam<Device> {
 protected:
  void SetUp() override {
    test::patchFrame({{100, 100, 160, 150, 1.5f}, {300, 250, 420, 400, 2.5f}}, color, depth);
    DetectorOptions options;
    options.meanShift.threshold = 0.0f;
    detector.emplace(std::vector<forest::Tree>{test::randomTree(0, 5), test::randomTree(1, 5)}, options, GetParam());
    detector->detect(color, depth, Intrinsics::kinectV1());
  }
  Image<Rgb8> color;
  Image<float> depth;
  std::optional<Detector> detector;
};

TEST_P(HoughProjectionTest, ProjectionsEqualTheHostProjectionOfTheWholeSpace) {
  const HoughSpace space = detector->houghSpace();
  for (HoughView view : {HoughView::AlongZ, HoughView::AlongY}) {
    const HoughProjection device = detector->houghProjection(view);
    const HoughProjection host = projectHoughSpace(space, view);
    ASSERT_EQ(device.width, host.width);
    ASSERT_EQ(device.height, host.height);
    EXPECT_EQ(device.height, view == HoughView::AlongZ ? space.geometry.ny : space.geometry.nz);
    EXPECT_EQ(device.totalVotes, space.totalVotes);
    ASSERT_EQ(device.mass.size(), host.mass.size());
    double sum = 0.0;
    int nonZero = 0;
    for (std::size_t i = 0; i < host.mass.size(); ++i) {
      // Exact integer sums, rounded once, against sums of rounded cells: a few ulps.
      EXPECT_NEAR(device.mass[i], host.mass[i], 1e-6f * (1.0f + host.mass[i])) << "pixel " << i;
      EXPECT_EQ(device.mass[i] == 0.0f, host.mass[i] == 0.0f) << "pixel " << i;
      sum += device.mass[i];
      nonZero += device.mass[i] > 0.0f;
    }
    EXPECT_NEAR(sum, 1.0, 1e-4);
    EXPECT_GT(nonZero, 100);
    // The picture from the projection is the picture from the space.
    const Image<Rgb8> a = renderHoughProjection(device, 2), b = renderHoughProjection(space, 2, view);
    ASSERT_TRUE(a.sameSize(b));
    int differing = 0;
    for (int y = 0; y < a.height(); ++y)
      for (int x = 0; x < a.width(); ++x) {
        EXPECT_LE(std::abs(int(a(x, y).r) - int(b(x, y).r)), 1);
        differing += !(a(x, y) == b(x, y));
      }
    EXPECT_LT(differing, a.width() * a.height() / 100);
  }
}

TEST_P(HoughProjectionTest, CellsAboveAThresholdAreThoseOfTheWholeSpaceInIndexOrder) {
  const HoughSpace space = detector->houghSpace();
  const HoughGeometry& g = space.geometry;
  float peak = 0.0f;
  for (float m : space.mass) peak = std::max(peak, m);
  const float threshold = 0.25f * peak;
  std::vector<std::int64_t> expected;
  for (std::size_t i = 0; i < space.mass.size(); ++i)
    if (space.mass[i] > 0.0f && space.mass[i] >= threshold) expected.push_back(std::int64_t(i));
  ASSERT_GT(expected.size(), 3u);

  std::int64_t above = 0;
  const std::vector<HoughCell> cells = detector->houghCellsAbove(threshold, expected.size() + 10, &above);
  EXPECT_EQ(above, std::int64_t(expected.size()));
  ASSERT_EQ(cells.size(), expected.size());
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const HoughCell& c = cells[k];
    EXPECT_EQ(cellIndex(g, c.ix, c.iy, c.iz), expected[k]);
    EXPECT_EQ(c.mass, space.mass[std::size_t(expected[k])]);  // the same expression, so the same float
    int ix, iy, iz;
    ASSERT_TRUE(cellOf(g, c.centre.x(), c.centre.y(), c.centre.z(), ix, iy, iz));
    EXPECT_EQ(cellIndex(g, ix, iy, iz), expected[k]);
  }
  // Capped: the first cells in index order, and the count of all.
  const std::vector<HoughCell> first = detector->houghCellsAbove(threshold, 3, &above);
  EXPECT_EQ(above, std::int64_t(expected.size()));
  ASSERT_EQ(first.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(cellIndex(g, first[k].ix, first[k].iy, first[k].iz), expected[k]);
  EXPECT_TRUE(detector->houghCellsAbove(2.0f, 100).empty());
  EXPECT_THROW(detector->houghCellsAbove(-1.0f, 100), Error);
}

INSTANTIATE_TEST_SUITE_P(Devices, HoughProjectionTest, ::testing::ValuesIn(hf::test::devicesPresent()),
                         hf::test::deviceTestName);

TEST(HoughProjection, NeedsAFrame) {
  test::LeafSpec leaf;
  leaf.classCounts = {10, 90};
  const Detector detector({test::leafTree(leaf, 2)}, {}, Device::cpu());
  EXPECT_THROW(detector.houghProjection(), Error);
  EXPECT_THROW(detector.houghCellsAbove(0.1f, 10), Error);
}

}  // namespace
}  // namespace hf::detect
