#include "core/RandomFillBackends.h"
#include "core/RandomFillImpl.h"

namespace hf::detail {

void randomWordsCuda(std::uint32_t* out, std::uint64_t seed, std::uint32_t stream, std::int64_t count, int draws) {
  randomWordsImpl<Backend::Cuda>(out, seed, stream, count, draws);
}
void uniformFloatsCuda(float* out, std::uint64_t seed, std::uint32_t stream, std::int64_t count) {
  uniformFloatsImpl<Backend::Cuda>(out, seed, stream, count);
}

}  // namespace hf::detail
