#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numeric>
#include <omp.h>

#include "TestSupport.h"
#include "hf/core/Error.h"
#include "hf/core/Random.h"
#include "hf/core/RandomFill.h"

namespace hf {
namespace {

// Known-answer vectors of Philox4x32-10 from Random123 (kat_vectors).
TEST(Philox4x32, MatchesRandom123KnownAnswers) {
  const Philox4x32 zero = philox4x32(Philox4x32{{0, 0, 0, 0}}, 0, 0);
  EXPECT_EQ(zero.v[0], 0x6627e8d5u);
  EXPECT_EQ(zero.v[1], 0xe169c58du);
  EXPECT_EQ(zero.v[2], 0xbc57ac4cu);
  EXPECT_EQ(zero.v[3], 0x9b00dbd8u);

  const Philox4x32 ones = philox4x32(Philox4x32{{~0u, ~0u, ~0u, ~0u}}, ~0u, ~0u);
  EXPECT_EQ(ones.v[0], 0x408f276du);
  EXPECT_EQ(ones.v[1], 0x41c83b0eu);
  EXPECT_EQ(ones.v[2], 0xa20bc7c6u);
  EXPECT_EQ(ones.v[3], 0x6d5451fdu);

  const Philox4x32 pi =
      philox4x32(Philox4x32{{0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u}}, 0xa4093822u, 0x299f31d0u);
  EXPECT_EQ(pi.v[0], 0xd16cfe09u);
  EXPECT_EQ(pi.v[1], 0x94fdccebu);
  EXPECT_EQ(pi.v[2], 0x5001e420u);
  EXPECT_EQ(pi.v[3], 0x24126ea1u);
}

TEST(CounterRng, SameCoordinatesGiveSameSequence) {
  CounterRng a(42, 7, 123456789012ull), b(42, 7, 123456789012ull);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.nextU32(), b.nextU32());
}

TEST(CounterRng, DifferentSeedStreamOrIndexDiffer) {
  const std::uint32_t base = CounterRng(1, 2, 3).nextU32();
  EXPECT_NE(base, CounterRng(2, 2, 3).nextU32());
  EXPECT_NE(base, CounterRng(1, 3, 3).nextU32());
  EXPECT_NE(base, CounterRng(1, 2, 4).nextU32());
  EXPECT_NE(base, CounterRng(1ull << 40, 2, 3).nextU32());
  EXPECT_NE(base, CounterRng(1, 2, 3ull << 33).nextU32());
}

TEST(CounterRng, UniformIsInUnitIntervalWithMeanAndVarianceOfUniform) {
  CounterRng rng(9, 0, 0);
  const int n = 200000;
  double sum = 0, sumSq = 0;
  for (int i = 0; i < n; ++i) {
    const float u = rng.uniform();
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    sum += u;
    sumSq += double(u) * u;
  }
  const double mean = sum / n, variance = sumSq / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_NEAR(variance, 1.0 / 12.0, 0.002);
}

TEST(CounterRng, BelowCoversRangeEvenly) {
  CounterRng rng(5, 1, 0);
  std::vector<int> histogram(10, 0);
  for (int i = 0; i < 100000; ++i) {
    const std::uint32_t k = rng.below(10);
    ASSERT_LT(k, 10u);
    ++histogram[k];
  }
  for (int count : histogram) EXPECT_NEAR(count, 10000, 500);
  for (int i = 0; i < 1000; ++i) {
    const int v = rng.between(-3, 3);
    EXPECT_GE(v, -3);
    EXPECT_LE(v, 3);
  }
}

TEST(RandomWords, ElementIEqualsTheScalarGeneratorAtIndexI) {
  const auto words = randomWords(Device::cpu(), 77, 5, 1000, 6);
  ASSERT_EQ(words.size(), 6000u);
  for (int i = 0; i < 1000; i += 37) {
    CounterRng rng(77, 5, std::uint64_t(i));
    for (int d = 0; d < 6; ++d) EXPECT_EQ(words[std::size_t(i) * 6 + d], rng.nextU32()) << "index " << i;
  }
}

TEST(RandomWords, IndependentOfThreadCount) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = randomWords(Device::cpu(), 3, 1, 100000, 3);
  omp_set_num_threads(std::max(2, saved));
  const auto many = randomWords(Device::cpu(), 3, 1, 100000, 3);
  omp_set_num_threads(saved);
  EXPECT_EQ(one, many);
}

TEST(RandomWords, RejectsBadArguments) {
  EXPECT_THROW(randomWords(Device::cpu(), 0, 0, -1), Error);
  EXPECT_THROW(randomWords(Device::cpu(), 0, 0, 10, 0), Error);
}

// On the GPU machine: the CUDA backend draws bit-identical numbers.
TEST(RandomWords, CudaMatchesCpuBitForBit) {
  HF_REQUIRE_CUDA();
  const std::int64_t n = (1 << 20) + 13;  // not a multiple of the block size
  EXPECT_EQ(randomWords(Device::cpu(), 1234, 9, n, 5), randomWords(Device::cuda(), 1234, 9, n, 5));
  const auto cpu = uniformFloats(Device::cpu(), 99, 2, n);
  const auto gpu = uniformFloats(Device::cuda(), 99, 2, n);
  ASSERT_EQ(cpu.size(), gpu.size());
  EXPECT_EQ(0, std::memcmp(cpu.data(), gpu.data(), cpu.size() * sizeof(float)));
}

}  // namespace
}  // namespace hf
