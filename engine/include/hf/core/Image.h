#pragma once
// Host images: ImageView<T> is a non-owning strided window (usable in kernels),
// Image<T> owns its pixels with value semantics (copy = deep copy), so frames and
// results can be handed between threads and to a GUI as plain values.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hf/core/Error.h"
#include "hf/core/HostDevice.h"

namespace hf {

/// A non-owning view of a 2D image; stride is in elements, not bytes.
template <class T>
struct ImageView {
  T* data = nullptr;
  int width = 0;
  int height = 0;
  std::ptrdiff_t stride = 0;

  HF_HD T& operator()(int x, int y) const { return data[y * stride + x]; }
  HF_HD T* row(int y) const { return data + y * stride; }
  HF_HD bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  HF_HD bool empty() const { return width == 0 || height == 0; }
  HF_HD std::int64_t pixelCount() const { return std::int64_t(width) * height; }
  HF_HD bool contiguous() const { return stride == width; }

  /// A window of this view; throws when it does not fit.
  ImageView crop(int x, int y, int w, int h) const {
    HF_REQUIRE(x >= 0 && y >= 0 && w >= 0 && h >= 0 && x + w <= width && y + h <= height,
               "ImageView::crop: window " + std::to_string(w) + "x" + std::to_string(h) + "+" +
                   std::to_string(x) + "+" + std::to_string(y) + " outside " +
                   std::to_string(width) + "x" + std::to_string(height));
    return ImageView{data + y * stride + x, w, h, stride};
  }

  operator ImageView<const T>() const { return ImageView<const T>{data, width, height, stride}; }
};

/// An owning host image with contiguous rows.
template <class T>
class Image {
 public:
  using value_type = T;

  Image() = default;
  Image(int width, int height, const T& fill = T{}) { resize(width, height, fill); }

  /// Copies the pixels of a (possibly strided) view.
  static Image fromView(ImageView<const T> view) {
    Image image(view.width, view.height);
    for (int y = 0; y < view.height; ++y)
      for (int x = 0; x < view.width; ++x) image(x, y) = view(x, y);
    return image;
  }

  void resize(int width, int height, const T& fill = T{}) {
    HF_REQUIRE(width >= 0 && height >= 0, "Image: negative size " + std::to_string(width) + "x" +
                                               std::to_string(height));
    width_ = width;
    height_ = height;
    pixels_.assign(std::size_t(width) * std::size_t(height), fill);
  }
  void fill(const T& value) { std::fill(pixels_.begin(), pixels_.end(), value); }

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return pixels_.empty(); }
  std::int64_t pixelCount() const { return std::int64_t(width_) * height_; }
  std::size_t sizeBytes() const { return pixels_.size() * sizeof(T); }
  bool sameSize(int width, int height) const { return width_ == width && height_ == height; }
  template <class U>
  bool sameSize(const Image<U>& other) const { return sameSize(other.width(), other.height()); }

  T* data() { return pixels_.data(); }
  const T* data() const { return pixels_.data(); }
  T& operator()(int x, int y) { return pixels_[std::size_t(y) * width_ + x]; }
  const T& operator()(int x, int y) const { return pixels_[std::size_t(y) * width_ + x]; }
  T* row(int y) { return pixels_.data() + std::size_t(y) * width_; }
  const T* row(int y) const { return pixels_.data() + std::size_t(y) * width_; }

  ImageView<T> view() { return ImageView<T>{pixels_.data(), width_, height_, width_}; }
  ImageView<const T> view() const { return ImageView<const T>{pixels_.data(), width_, height_, width_}; }

  friend bool operator==(const Image& a, const Image& b) {
    return a.width_ == b.width_ && a.height_ == b.height_ && a.pixels_ == b.pixels_;
  }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<T> pixels_;
};

}  // namespace hf
