#include "hf/core/Device.h"

#include <omp.h>

#include <charconv>

#include "hf/core/Error.h"

namespace hf {

std::string describeCudaDevice(int index);  // CudaRuntime.cpp

Device Device::cuda(int index) {
  if (!cudaBuilt())
    throw DeviceError("device cuda:" + std::to_string(index) +
                " requested, but this build of HoughFusion has no CUDA backend "
                "(configure with the 'cuda' or 'default' preset on a machine with nvcc)");
  const int count = cudaDeviceCount();
  if (count == 0)
    throw DeviceError("device cuda:" + std::to_string(index) +
                " requested, but no CUDA GPU is present (or the driver is missing); use the CPU device");
  if (index < 0 || index >= count)
    throw DeviceError("device cuda:" + std::to_string(index) + " requested, but only " + std::to_string(count) +
                " CUDA GPU(s) are present (cuda:0 .. cuda:" + std::to_string(count - 1) + ")");
  return Device(Type::Cuda, index);
}

Device Device::autoSelect() {
  if (cudaBuilt() && cudaDeviceCount() > 0) return Device(Type::Cuda, 0);
  return cpu();
}

Device Device::parse(const std::string& text) {
  if (text == "cpu") return cpu();
  if (text == "auto") return autoSelect();
  if (text == "cuda" || text == "gpu") return cuda(0);
  if (text.rfind("cuda:", 0) == 0) {
    const char* begin = text.data() + 5;
    const char* end = text.data() + text.size();
    int index = -1;
    auto [ptr, ec] = std::from_chars(begin, end, index);
    if (ec == std::errc() && ptr == end && begin != end && index >= 0) return cuda(index);
  }
  throw Error("unknown device '" + text + "': expected cpu, cuda, cuda:N or auto");
}

std::string Device::toString() const {
  return isCpu() ? std::string("cpu") : "cuda:" + std::to_string(index_);
}

std::string Device::describe() const {
  if (isCpu()) return "cpu (" + std::to_string(omp_get_max_threads()) + " threads)";
  return toString() + " (" + describeCudaDevice(index_) + ")";
}

}  // namespace hf
