#pragma once
// One RGB-D frame as a plain value: colour, depth in metres, time, and the camera pose
// when the source knows it.

#include <cstdint>
#include <optional>

#include "hf/core/Image.h"
#include "hf/core/PixelTypes.h"
#include "hf/core/Pose.h"

namespace hf::io {

struct Frame {
  std::int64_t index = 0;  ///< position in its source, from 0
  double timestamp = 0.0;  ///< seconds (source clock; frame index / 30 when the source has none)
  Image<Rgb8> color;       ///< 8-bit RGB; same size as depth
  Image<float> depth;      ///< metres; 0 = no depth
  std::optional<Pose> groundTruthPose;  ///< T_world_camera (camera-to-world) when known
};

}  // namespace hf::io
