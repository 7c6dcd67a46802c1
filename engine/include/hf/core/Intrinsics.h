#pragma once
// Pinhole camera intrinsics in pixels; the camera frame is OpenCV's (x right, y down,
// z forward) and pixel centres are at integer coordinates.

#include <string>

#include "hf/core/HostDevice.h"

namespace hf {

struct Intrinsics {
  float fx = 525.0f, fy = 525.0f;
  float cx = 319.5f, cy = 239.5f;
  int width = 640, height = 480;

  /// Kinect v1 defaults (640x480, f = 525, principal point at the image centre).
  static Intrinsics kinectV1() { return Intrinsics{}; }

  /// Projects a camera-frame point (metres) to pixel coordinates; z must be > 0.
  HF_HD void project(float x, float y, float z, float& u, float& v) const {
    u = fx * x / z + cx;
    v = fy * y / z + cy;
  }
  /// The camera-frame point (metres) seen at pixel (u, v) at depth z (metres).
  HF_HD void backProject(float u, float v, float z, float& x, float& y) const {
    x = (u - cx) * z / fx;
    y = (v - cy) * z / fy;
  }
  HF_HD bool inImage(float u, float v) const {
    return u >= -0.5f && v >= -0.5f && u < float(width) - 0.5f && v < float(height) - 0.5f;
  }
  /// The intrinsics of the image downsampled `level` times by 2 (pyramid level).
  Intrinsics pyramidLevel(int level) const;
  /// The intrinsics of the image scaled to width x height.
  Intrinsics resized(int newWidth, int newHeight) const;

  /// Throws hf::Error unless all values are finite and positive where they must be.
  void validate(const std::string& context) const;
  std::string toString() const;

  friend bool operator==(const Intrinsics&, const Intrinsics&) = default;
};

}  // namespace hf
