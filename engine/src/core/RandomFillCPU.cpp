#include "core/RandomFillBackends.h"
#include "core/RandomFillImpl.h"

namespace hf::detail {

void randomWordsCpu(std::uint32_t* out, std::uint64_t seed, std::uint32_t stream, std::int64_t count, int draws) {
  randomWordsImpl<Backend::Cpu>(out, seed, stream, count, draws);
}
void uniformFloatsCpu(float* out, std::uint64_t seed, std::uint32_t stream, std::int64_t count) {
  uniformFloatsImpl<Backend::Cpu>(out, seed, stream, count);
}

}  // namespace hf::detail
