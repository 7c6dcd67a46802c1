// ICP reduction on the CPU: each image row is summed in order into its own partial,
// rows in parallel; the partials are then added in row order, so the result does not
// depend on the thread count.

#include <vector>

#include "fusion/FusionBackends.h"

namespace hf::fusion::detail {

void icpReduceCpu(const IcpParams& params, const Float3* liveVertices, const Float3* liveNormals,
                  const Float3* modelVertices, const Float3* modelNormals, double* /*scratch*/,
                  double sums[kIcpTerms]) {
  const int w = params.liveWidth, h = params.liveHeight;
  std::vector<double> rows(std::size_t(h) * kIcpTerms, 0.0);
#pragma omp parallel for schedule(dynamic, 8)
  for (int y = 0; y < h; ++y) {
    double* row = rows.data() + std::size_t(y) * kIcpTerms;
    for (int x = 0; x < w; ++x)
      icpAccumulate(params, std::int64_t(y) * w + x, liveVertices, liveNormals, modelVertices, modelNormals, row);
  }
  for (int k = 0; k < kIcpTerms; ++k) sums[k] = 0.0;
  for (int y = 0; y < h; ++y)
    for (int k = 0; k < kIcpTerms; ++k) sums[k] += rows[std::size_t(y) * kIcpTerms + k];
}

}  // namespace hf::fusion::detail
