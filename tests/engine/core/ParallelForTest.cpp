#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "ParallelForAgreementImpl.h"
#include "TestSupport.h"
#include "hf/Config.h"
#include "hf/core/DeviceBuffer.h"

namespace hf {
namespace {

TEST(ParallelForCpu, VisitsEveryIndexExactlyOnce) {
  const std::int64_t n = 100003;
  std::vector<std::uint32_t> visits(n, 0);
  std::vector<float> values(n, 0);
  test::agreementWorkload<Backend::Cpu>(n, visits.data(), values.data());
  for (std::int64_t i = 0; i < n; ++i) ASSERT_EQ(visits[i], 1u + std::uint32_t(i % 7)) << i;
}

TEST(ParallelForCpu, EmptyRangeDoesNothing) {
  std::atomic<int> calls{0};
  parallelFor<Backend::Cpu>(0, [&](std::int64_t) { ++calls; });
  parallelFor<Backend::Cpu>(-5, [&](std::int64_t) { ++calls; });
  EXPECT_EQ(calls.load(), 0);
}

TEST(ParallelForCuda, AgreesWithCpu) {
  HF_REQUIRE_CUDA();
#if HF_HAVE_CUDA
  for (std::int64_t n : {std::int64_t(1), std::int64_t(255), std::int64_t(257), std::int64_t(5'000'011)}) {
    std::vector<std::uint32_t> visits(n, 0);
    std::vector<float> values(n, 0);
    test::agreementWorkload<Backend::Cpu>(n, visits.data(), values.data());

    DeviceBuffer<std::uint32_t> deviceVisits{std::size_t(n)};
    DeviceBuffer<float> deviceValues{std::size_t(n)};
    deviceVisits.zero();
    deviceValues.zero();
    test::agreementWorkloadCuda(n, deviceVisits.data(), deviceValues.data());
    EXPECT_EQ(deviceVisits.toHost(), visits) << "n = " << n;
    const std::vector<float> gpu = deviceValues.toHost();
    for (std::int64_t i = 0; i < n; ++i)
      ASSERT_NEAR(gpu[i], values[i], 1e-6f) << "index " << i << " of " << n;  // FMA contraction may differ
  }
#endif
}

}  // namespace
}  // namespace hf
