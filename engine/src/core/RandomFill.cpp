#include "hf/core/RandomFill.h"

#include "core/RandomFillBackends.h"
#include "hf/Config.h"
#include "hf/core/DeviceBuffer.h"
#include "hf/core/Error.h"

namespace hf {

std::vector<std::uint32_t> randomWords(const Device& device, std::uint64_t seed, std::uint32_t stream,
                                       std::int64_t count, int drawsPerIndex) {
  HF_REQUIRE(count >= 0 && drawsPerIndex >= 1, "randomWords: count must be >= 0 and draws >= 1");
  const std::size_t total = std::size_t(count) * std::size_t(drawsPerIndex);
  if (device.isCpu()) {
    std::vector<std::uint32_t> out(total);
    detail::randomWordsCpu(out.data(), seed, stream, count, drawsPerIndex);
    return out;
  }
#if HF_HAVE_CUDA
  DeviceBuffer<std::uint32_t> buffer(total, device);
  detail::randomWordsCuda(buffer.data(), seed, stream, count, drawsPerIndex);
  return buffer.toHost();
#else
  throw DeviceError("randomWords: device " + device.toString() + " needs CUDA, which this build lacks");
#endif
}

std::vector<float> uniformFloats(const Device& device, std::uint64_t seed, std::uint32_t stream, std::int64_t count) {
  HF_REQUIRE(count >= 0, "uniformFloats: count must be >= 0");
  if (device.isCpu()) {
    std::vector<float> out(static_cast<std::size_t>(count));
    detail::uniformFloatsCpu(out.data(), seed, stream, count);
    return out;
  }
#if HF_HAVE_CUDA
  DeviceBuffer<float> buffer(std::size_t(count), device);
  detail::uniformFloatsCuda(buffer.data(), seed, stream, count);
  return buffer.toHost();
#else
  throw DeviceError("uniformFloats: device " + device.toString() + " needs CUDA, which this build lacks");
#endif
}

}  // namespace hf
