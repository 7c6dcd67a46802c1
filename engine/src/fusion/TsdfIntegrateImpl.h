#pragma once
// TSDF integration written once: integrateColumn (TsdfIntegrateKernels.h) walks the z
// column of one (x, y). CUDA runs one thread per column through parallelFor
// (TsdfIntegrateCUDA.cu); the CPU hands out rows of columns dynamically
// (TsdfIntegrateCPU.cpp), because only the columns inside the camera's frustum work.

#include "fusion/TsdfIntegrateKernels.h"
#include "hf/core/ParallelFor.h"

namespace hf::fusion::detail {

template <Backend B>
void integrateImpl(const IntegrateParams& params,
                   const float* depth,  // [height, width] metres
                   const Rgb8* color,   // [height, width] or null
                   TsdfVoxel* tsdf,     // [n, n, n]
                   ColorVoxel* colors) {  // [n, n, n] or null
  const int n = params.volume.n;
  parallelFor<B>(std::int64_t(n) * n, [=] HF_HD(std::int64_t i) {
    integrateColumn(int(i % n), int(i / n), params, depth, color, tsdf, colors);
  });
}

}  // namespace hf::fusion::detail
