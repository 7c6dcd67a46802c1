#pragma once
// Backend entry points of RandomFill; pointers are in the backend's memory.

#include <cstdint>

namespace hf::detail {

void randomWordsCpu(std::uint32_t* out, std::uint64_t seed, std::uint32_t stream, std::int64_t count, int draws);
void uniformFloatsCpu(float* out, std::uint64_t seed, std::uint32_t stream, std::int64_t count);
void randomWordsCuda(std::uint32_t* out, std::uint64_t seed, std::uint32_t stream, std::int64_t count, int draws);
void uniformFloatsCuda(float* out, std::uint64_t seed, std::uint32_t stream, std::int64_t count);

}  // namespace hf::detail
