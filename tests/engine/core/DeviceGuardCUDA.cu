// DeviceGuard on GPUs: it makes the device current for its scope and restores the
// previous one; a guard of the current device switches nothing. Built only in CUDA builds.

#include <cuda_runtime_api.h>
#include <gtest/gtest.h>

#include "TestSupport.h"
#include "hf/core/CudaCheck.h"
#include "hf/core/DeviceGuard.h"

namespace hf {
namespace {

TEST(DeviceGuardCuda, AGuardOfTheCurrentDeviceSwitchesNothing) {
  HF_REQUIRE_CUDA();
  HF_CUDA_CHECK(cudaSetDevice(0));
  const DeviceGuard guard(Device::cuda(0));
  EXPECT_FALSE(guard.switched());
  EXPECT_EQ(currentCudaDevice(), 0);
}

TEST(DeviceGuardCuda, SwitchesForItsScopeAndRestores) {
  HF_REQUIRE_CUDA();
  if (cudaDeviceCount() < 2) GTEST_SKIP() << "needs 2 GPUs; " << cudaDeviceCount() << " present";
  HF_CUDA_CHECK(cudaSetDevice(0));
  {
    const DeviceGuard guard(Device::cuda(1));
    EXPECT_TRUE(guard.switched());
    EXPECT_EQ(guard.previous(), 0);
    EXPECT_EQ(currentCudaDevice(), 1);
    {
      const DeviceGuard inner(Device::cuda(0), std::nothrow);
      EXPECT_EQ(currentCudaDevice(), 0);
    }
    EXPECT_EQ(currentCudaDevice(), 1);
  }
  EXPECT_EQ(currentCudaDevice(), 0);
}

}  // namespace
}  // namespace hf
