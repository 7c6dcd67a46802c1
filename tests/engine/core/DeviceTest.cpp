#include <gtest/gtest.h>

#include "TestSupport.h"
#include "hf/Config.h"
#include "hf/core/Device.h"
#include "hf/core/DeviceBuffer.h"
#include "hf/core/Error.h"

namespace hf {
namespace {

TEST(Device, ParsesCpu) {
  const Device d = Device::parse("cpu");
  EXPECT_TRUE(d.isCpu());
  EXPECT_EQ(d.toString(), "cpu");
  EXPECT_NE(d.describe().find("threads"), std::string::npos);
}

TEST(Device, AutoIsCudaExactlyWhenAGpuIsUsable) {
  const Device d = Device::parse("auto");
  EXPECT_EQ(d.isCuda(), cudaBuilt() && cudaDeviceCount() > 0);
}

TEST(Device, RejectsUnknownNames) {
  for (const char* text : {"", "gpu0", "cuda:", "cuda:-1", "cuda:x", "cuda:0x", "CPU", "metal"}) {
    try {
      Device::parse(text);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const Error& e) {
      // A usage error names the text and the valid forms; a valid form on a machine
      // without the GPU names the reason.
      const std::string message = e.what();
      EXPECT_TRUE(message.find("cuda") != std::string::npos) << message;
    }
  }
}

TEST(Device, CudaWithoutGpuIsAClearErrorNotAFallback) {
  if (cudaDeviceCount() > 0) GTEST_SKIP() << "a GPU is present";
  try {
    Device::parse("cuda");
    FAIL() << "cuda accepted without a GPU";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_TRUE(message.find("no CUDA backend") != std::string::npos ||
                message.find("no CUDA GPU") != std::string::npos)
        << message;
  }
}

TEST(Device, CudaIndexBeyondTheGpusPresentIsAnError) {
  EXPECT_THROW(Device::parse("cuda:" + std::to_string(cudaDeviceCount() + 3)), Error);
}

TEST(Device, CudaDescribesTheCard) {
  HF_REQUIRE_CUDA();
  const Device d = Device::parse("cuda:0");
  EXPECT_EQ(d.toString(), "cuda:0");
  EXPECT_NE(d.describe().find("sm_"), std::string::npos) << d.describe();
  std::printf("GPU: %s\n", d.describe().c_str());
}

TEST(DeviceBuffer, NeedsCudaInABuildWithoutIt) {
  if (cudaBuilt()) GTEST_SKIP() << "built with CUDA";
  EXPECT_THROW(detail::cudaAllocate(16, 0), Error);
}

TEST(DeviceBuffer, RoundTripsAndChecksSizes) {
  HF_REQUIRE_CUDA();
  std::vector<int> host(1000);
  for (int i = 0; i < 1000; ++i) host[i] = i * 3 - 7;
  DeviceBuffer<int> buffer = DeviceBuffer<int>::fromHost(host);
  EXPECT_EQ(buffer.size(), 1000u);
  EXPECT_EQ(buffer.toHost(), host);
  std::vector<int> shorter(999);
  EXPECT_THROW(buffer.upload(shorter), Error);
  EXPECT_THROW(buffer.download(shorter.data(), shorter.size()), Error);

  DeviceBuffer<int> copy(1000);
  copy.copyFrom(buffer);
  EXPECT_EQ(copy.toHost(), host);
  copy.zero();
  EXPECT_EQ(copy.toHost(), std::vector<int>(1000, 0));

  DeviceBuffer<int> moved = std::move(copy);
  EXPECT_EQ(moved.size(), 1000u);
  EXPECT_EQ(copy.size(), 0u);  // NOLINT(bugprone-use-after-move): moved-from is empty by contract
}

TEST(DeviceBuffer, ImpossibleAllocationSaysHowMuchWasAskedAndFree) {
  HF_REQUIRE_CUDA();
  try {
    DeviceBuffer<char> huge(std::size_t(1) << 50);
    FAIL() << "a 1 PiB allocation succeeded";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("out of GPU memory"), std::string::npos) << message;
    EXPECT_NE(message.find("MiB free"), std::string::npos) << message;
  }
  DeviceBuffer<float> afterwards(1024);  // the failure left the device usable
  afterwards.zero();
}

TEST(DeviceImage, RoundTripsAndRejectsOtherSizes) {
  HF_REQUIRE_CUDA();
  Image<float> image(31, 17);
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 31; ++x) image(x, y) = float(x) + 100.0f * float(y);
  DeviceImage<float> gpu = DeviceImage<float>::fromHost(image);
  EXPECT_EQ(gpu.toHost(), image);
  EXPECT_THROW(gpu.upload(Image<float>(30, 17)), Error);
}

}  // namespace
}  // namespace hf
