#pragma once
// One training pixel as the level kernels read it (28 bytes, trivially copyable).

#include <cstdint>

namespace hf::forest::detail {

struct TrainingSample {
  std::int32_t image = 0;   ///< index into the tree's image list
  std::int16_t x = 0, y = 0;
  float depth = 0.0f;       ///< metres, > 0
  std::int32_t label = 0;   ///< class, 0 = background
  std::int32_t offset[3] = {0, 0, 0};  ///< object centre − pixel point, camera frame, 2^-16 m; 0 for background
};
static_assert(sizeof(TrainingSample) == 28, "TrainingSample layout");

}  // namespace hf::forest::detail
