#pragma once
// Bulk random numbers on a device, from the counter-based generator of Random.h.
// Element i holds the values of CounterRng(seed, stream, i); the result is the same on
// every backend and thread count.

#include <cstdint>
#include <vector>

#include "hf/core/Device.h"

namespace hf {

/// `count * drawsPerIndex` words: for each index i in [0, count), the first
/// drawsPerIndex draws of CounterRng(seed, stream, i), computed on `device`.
std::vector<std::uint32_t> randomWords(const Device& device, std::uint64_t seed, std::uint32_t stream,
                                       std::int64_t count, int drawsPerIndex = 1);
/// `count` uniform floats in [0, 1), element i the first draw of CounterRng(seed, stream, i).
std::vector<float> uniformFloats(const Device& device, std::uint64_t seed, std::uint32_t stream, std::int64_t count);

}  // namespace hf
