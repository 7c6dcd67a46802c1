#pragma once
// Scalar helpers of the fusion kernels. minf/maxf replace fminf/fmaxf: on the host
// those are library calls (their NaN rules keep GCC from inlining them), which the
// per-voxel and per-ray loops paid millions of times a frame; the kernels' values are
// never NaN where these are used, so a comparison gives the same result on both
// backends (nvcc turns it into one min/max instruction).

#include "hf/core/HostDevice.h"

namespace hf::fusion::detail {

HF_HD_INLINE float minf(float a, float b) { return a < b ? a : b; }
HF_HD_INLINE float maxf(float a, float b) { return a > b ? a : b; }

}  // namespace hf::fusion::detail
