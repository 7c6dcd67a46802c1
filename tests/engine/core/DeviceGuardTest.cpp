// DeviceGuard on the CPU: it switches nothing and needs no CUDA; without CUDA in the
// build, asking for the current CUDA device is a device error. (DeviceGuardCUDA.cu
// checks switching and restoring on GPUs.)

#include <gtest/gtest.h>

#include "hf/core/DeviceGuard.h"
#include "hf/core/Error.h"

namespace hf {
namespace {

TEST(DeviceGuard, ACpuGuardSwitchesNothing) {
  const DeviceGuard guard(Device::cpu());
  EXPECT_FALSE(guard.switched());
  EXPECT_EQ(guard.previous(), -1);
  const DeviceGuard quiet(Device::cpu(), std::nothrow);
  EXPECT_FALSE(quiet.switched());
}

TEST(DeviceGuard, WithoutCudaThereIsNoCurrentCudaDevice) {
  if (cudaBuilt()) GTEST_SKIP() << "this build has CUDA";
  EXPECT_THROW(currentCudaDevice(), DeviceError);
}

}  // namespace
}  // namespace hf
