// Mask overlays and contact sheets for checking annotations by eye.

#include "hf/annotate/MaskSheet.h"

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "hf/core/Error.h"
#include "hf/io/DatasetWriter.h"

namespace hf::annotate {
namespace {

TEST(MaskSheet, OverlayTintsObjectPixelsAndOutlinesThem) {
  Image<Rgb8> color(8, 8, Rgb8{100, 100, 100});
  Image<std::uint16_t> mask(8, 8, 0);
  for (int y = 2; y < 6; ++y)
    for (int x = 2; x < 6; ++x) mask(x, y) = 1;
  const Image<Rgb8> out = overlayMask(color, mask, 0.5f);
  EXPECT_EQ(out(0, 0), (Rgb8{100, 100, 100}));
  EXPECT_EQ(out(2, 2), maskIdColour(1));  // outline: solid
  EXPECT_NE(out(3, 3), maskIdColour(1));  // inside: blended
  EXPECT_NE(out(3, 3), (Rgb8{100, 100, 100}));
  EXPECT_NE(maskIdColour(1), maskIdColour(2));
  EXPECT_THROW(overlayMask(color, Image<std::uint16_t>(4, 4)), Error);
}

TEST(MaskSheet, SheetShowsFramesWithObjectsOnly) {
  const auto folder = hf::test::freshTempDir("dataset");
  Intrinsics k;
  k.width = 40;
  k.height = 30;
  {
    io::DatasetWriter writer(folder, io::DatasetInfo{k, 0.001}, io::DatasetWriter::Options{});
    for (int i = 0; i < 4; ++i) {
      io::DatasetFrame frame;
      frame.color = Image<Rgb8>(40, 30, Rgb8{50, 50, 50});
      frame.depthMm = Image<std::uint16_t>(40, 30, 1000);
      frame.mask = Image<std::uint16_t>(40, 30, std::uint16_t(i % 2));
      if (i % 2) {
        io::ObjectAnnotation object;
        object.id = 1;
        object.classId = 1;
        object.size = Eigen::Vector3f::Ones();
        frame.objects.push_back(object);
      }
      writer.write(std::move(frame));
    }
  }
  MaskSheetOptions options;
  options.columns = 4;
  options.rows = 1;
  options.thumbnailWidth = 20;
  const Image<Rgb8> sheet = makeMaskSheet(folder, options);
  EXPECT_EQ(sheet.width(), 2 * 20 + 3 * 4) << "two frames have objects";
  EXPECT_EQ(sheet.height(), 15 + 2 * 4);
  options.skipFramesWithoutObjects = false;
  EXPECT_EQ(makeMaskSheet(folder, options).width(), 4 * 20 + 5 * 4);
}

}  // namespace
}  // namespace hf::annotate
