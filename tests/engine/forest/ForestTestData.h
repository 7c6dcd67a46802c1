#pragma once
// Tiny hand-made training sets for the forest tests: a grey, slightly textured
// background plane at 2 m and square objects of one colour and depth per class, placed
// at random. Easily separable by colour and depth, written as a dataset folder.

#include <cmath>
#include <cstdint>
#include <filesystem>

#include "hf/core/Random.h"
#include "hf/io/DatasetWriter.h"

namespace hf::test {

struct ToySetOptions {
  int frames = 6;
  int width = 64, height = 48;
  int objectClasses = 2;       ///< objects per frame, classes 1..objectClasses
  int objectSize = 16;         ///< square edge, pixels
  std::uint64_t seed = 1;
  bool zeroDepth = false;      ///< every depth pixel 0
  int undeclaredMaskId = 0;    ///< when > 0, the mask uses this id without listing it in the JSON
};

inline void writeToySet(const std::filesystem::path& folder, const ToySetOptions& o) {
  io::DatasetInfo info;
  info.intrinsics.width = o.width;
  info.intrinsics.height = o.height;
  info.intrinsics.fx = info.intrinsics.fy = 60.0f;
  info.intrinsics.cx = (o.width - 1) * 0.5f;
  info.intrinsics.cy = (o.height - 1) * 0.5f;
  io::DatasetWriter::Options options;
  options.threads = 1;
  io::DatasetWriter writer(folder, info, options);
  for (int f = 0; f < o.frames; ++f) {
    io::DatasetFrame frame;
    frame.color = Image<Rgb8>(o.width, o.height);
    frame.depthMm = Image<std::uint16_t>(o.width, o.height, o.zeroDepth ? 0 : 2000);
    frame.mask = Image<std::uint16_t>(o.width, o.height, 0);
    CounterRng rng(o.seed, 7, std::uint64_t(f));
    for (int y = 0; y < o.height; ++y)
      for (int x = 0; x < o.width; ++x) {
        const auto g = std::uint8_t(90 + rng.below(20));
        frame.color(x, y) = Rgb8{g, g, g};
      }
    for (int c = 1; c <= o.objectClasses; ++c) {
      const int x0 = rng.between(0, o.width - o.objectSize), y0 = rng.between(0, o.height - o.objectSize);
      const float depth = c == 1 ? 1.4f : 1.1f;
      const Rgb8 colour = c == 1 ? Rgb8{210, 40, 40} : Rgb8{40, 40, 210};
      const int id = o.undeclaredMaskId > 0 && c == 1 ? o.undeclaredMaskId : c;
      for (int y = y0; y < y0 + o.objectSize; ++y)
        for (int x = x0; x < x0 + o.objectSize; ++x) {
          frame.color(x, y) = colour;
          if (!o.zeroDepth) frame.depthMm(x, y) = std::uint16_t(std::lround(depth * 1000.0f));
          frame.mask(x, y) = std::uint16_t(id);
        }
      io::ObjectAnnotation object;
      object.id = c;
      object.classId = c;
      const float u = x0 + 0.5f * (o.objectSize - 1), v = y0 + 0.5f * (o.objectSize - 1);
      float px, py;
      info.intrinsics.backProject(u, v, depth + 0.1f, px, py);
      const float angle = rng.uniform(-1.0f, 1.0f);
      object.cameraFromObject = Pose::Identity();
      object.cameraFromObject.linear() = Eigen::AngleAxisf(angle, Eigen::Vector3f::UnitY()).toRotationMatrix();
      object.size = Eigen::Vector3f(0.2f, 0.2f, 0.2f);
      // The box centre, (0, 0, sz/2) in the object frame, at (px, py, depth + 0.1).
      object.cameraFromObject.translation() =
          Eigen::Vector3f(px, py, depth + 0.1f) - object.cameraFromObject.linear() * Eigen::Vector3f(0, 0, 0.1f);
      frame.objects.push_back(object);
    }
    writer.write(std::move(frame));
  }
  writer.close();
}

}  // namespace hf::test
