#include <gtest/gtest.h>

#include "hf/core/Image.h"
#include "hf/core/PixelTypes.h"

namespace hf {
namespace {

TEST(Image, HasSizeFillAndRowMajorLayout) {
  Image<int> image(4, 3, 7);
  EXPECT_EQ(image.width(), 4);
  EXPECT_EQ(image.height(), 3);
  EXPECT_EQ(image.pixelCount(), 12);
  EXPECT_EQ(image(3, 2), 7);
  image(1, 2) = 5;
  EXPECT_EQ(image.data()[2 * 4 + 1], 5);
  EXPECT_EQ(image.row(2)[1], 5);
}

TEST(Image, CopyIsDeep) {
  Image<Rgb8> a(2, 2, Rgb8{1, 2, 3});
  Image<Rgb8> b = a;
  b(0, 0) = Rgb8{9, 9, 9};
  EXPECT_EQ(a(0, 0), (Rgb8{1, 2, 3}));
  EXPECT_FALSE(a == b);
}

TEST(Image, NegativeSizeIsAnError) { EXPECT_THROW(Image<float>(-1, 3), Error); }

TEST(ImageView, CropIsAStridedWindowOntoTheSamePixels) {
  Image<int> image(6, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 6; ++x) image(x, y) = 10 * y + x;
  ImageView<int> window = image.view().crop(2, 1, 3, 2);
  EXPECT_EQ(window.width, 3);
  EXPECT_EQ(window.height, 2);
  EXPECT_EQ(window.stride, 6);
  EXPECT_FALSE(window.contiguous());
  EXPECT_EQ(window(0, 0), 12);
  EXPECT_EQ(window(2, 1), 24);
  window(1, 1) = -1;
  EXPECT_EQ(image(3, 2), -1);
  EXPECT_TRUE(window.contains(2, 1));
  EXPECT_FALSE(window.contains(3, 0));

  const Image<int> copy = Image<int>::fromView(window);
  EXPECT_EQ(copy.width(), 3);
  EXPECT_EQ(copy(1, 1), -1);
}

TEST(ImageView, CropOutsideIsAnError) {
  Image<int> image(6, 5);
  EXPECT_THROW(image.view().crop(4, 0, 3, 1), Error);
  EXPECT_THROW(image.view().crop(-1, 0, 1, 1), Error);
}

}  // namespace
}  // namespace hf
