// The AVX2 and AVX-512 threshold bins of the CPU histogram pass (forest/BinsSimd.h) against the shared
// scalar responseBin: random sorted thresholds (with NaN thresholds, sorted last, and
// repeated values), responses equal to thresholds, NaN and infinite responses, blocks
// of features that are not multiples of 8.

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include "forest/BinsSimd.h"
#include "forest/SplitKernels.h"

namespace hf::forest::detail {
namespace {

TEST(BinsSimd, EqualTheScalarBins) {
  if (!cpuHasSimdBins()) GTEST_SKIP() << "this CPU or build has no AVX2";
  std::mt19937 rng(99);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  auto value = [&] { return float(int(rng() % 41) - 20) * 0.25f; };  // coarse: many ties
  long compared = 0, nanBins = 0, inner = 0;
  for (const int n : {1, 5, 8, 9, 31, 64})
    for (const int T : {1, 7, 20}) {
      std::vector<float> sorted(std::size_t(n) * std::size_t(T));
      for (int j = 0; j < n; ++j) {
        for (int t = 0; t < T; ++t) sorted[std::size_t(j * T + t)] = rng() % 8 == 0 ? nan : value();
        sortThresholds(sorted.data() + j * T, T);
      }
      TransposedThresholds transposed;
      transposed.assign(sorted.data(), n, T);
      for (int row = 0; row < 200; ++row) {
        transposed.wide = cpuHasWideBins() && row % 2 == 0;  // AVX-512 and AVX2 paths alike
        // Exactly n responses, so a read past the row would fault under ASan.
        std::vector<float> theta(static_cast<std::size_t>(n));
        for (float& v : theta) {
          const unsigned k = rng() % 16;
          v = k == 0 ? nan : k == 1 ? inf : k == 2 ? -inf : value();
        }
        std::vector<int> bins(std::size_t(transposed.padded), -1);
        responseBinsSimd(transposed, theta.data(), bins.data());
        for (int j = 0; j < n; ++j) {
          const int expected = responseBin(theta[std::size_t(j)], sorted.data() + j * T, T);
          ASSERT_EQ(bins[std::size_t(j)], expected)
              << "n " << n << ", T " << T << ", feature " << j << ", θ " << theta[std::size_t(j)];
          ++compared;
          nanBins += theta[std::size_t(j)] != theta[std::size_t(j)];
          inner += expected > 0 && expected < T;
        }
      }
    }
  EXPECT_GT(nanBins, compared / 30);
  EXPECT_GT(inner, compared / 3);
}

}  // namespace
}  // namespace hf::forest::detail
