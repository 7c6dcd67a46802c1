// The split objectives against brute-force references: information gain (Eq. 1–2, and
// the background-weighted Eq. 5–7), total offset uncertainty by the two-pass
// Algorithm 3, Chan et al.'s combination against one batch.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "forest/LevelKernelsImpl.h"
#include "forest/SplitKernels.h"

namespace hf::forest::detail {
namespace {

struct RandomSet {
  std::vector<TrainingSample> samples;
  std::vector<float> responses;
  std::vector<float> thresholds;  // sorted
};

RandomSet randomSet(int n, int classes, int T, unsigned seed) {
  std::mt19937 rng(seed);
  RandomSet set;
  std::uniform_int_distribution<int> label(0, classes - 1);
  std::normal_distribution<double> offset(0.3, 0.4);
  std::uniform_real_distribution<float> response(-1.0f, 1.0f);
  for (int i = 0; i < n; ++i) {
    TrainingSample s;
    s.label = label(rng);
    if (s.label > 0)
      for (int k = 0; k < 3; ++k) s.offset[k] = std::int32_t(std::lround(offset(rng) * 65536.0));
    set.samples.push_back(s);
    // Responses correlate with the label so that the best split is meaningful.
    set.responses.push_back(response(rng) + 0.5f * float(s.label));
  }
  for (int t = 0; t < T; ++t) set.thresholds.push_back(set.responses[std::size_t(rng() % unsigned(n))]);
  sortThresholds(set.thresholds.data(), T);
  return set;
}

std::vector<double> xlnxTable(std::size_t n) {
  std::vector<double> table(n + 1, 0.0);
  for (std::size_t k = 1; k <= n; ++k) table[k] = double(k) * exactLog(double(k));
  return table;
}

std::vector<std::int64_t> histogram(const RandomSet& set, int classes, int stride, bool relaxed) {
  const int T = int(set.thresholds.size());
  std::vector<std::int64_t> hist(std::size_t((T + 1) * stride), 0);
  for (std::size_t i = 0; i < set.samples.size(); ++i)
    addToHistogram(set.samples[i], responseBin(set.responses[i], set.thresholds.data(), T), hist.data(), classes,
                   stride, relaxed);
  return hist;
}

double entropy(const std::vector<double>& counts, double lambda) {
  double n = 0;
  for (double c : counts) n += c;
  if (n == 0) return 0;
  auto term = [&](double c) { return c > 0 ? -(c / n) * std::log(c / n) : 0.0; };
  if (lambda == 0) {
    double h = 0;
    for (double c : counts) h += term(c);
    return h;
  }
  double ho = 0;
  for (std::size_t c = 1; c < counts.size(); ++c) ho += term(counts[c]);
  return ho + lambda * (term(n - counts[0]) + term(counts[0]));
}

/// Algorithm 3: mean first, then squared distances (doubles, metres).
double twoPassUncertainty(const std::vector<const TrainingSample*>& set, int classes, bool relaxed) {
  double total = 0;
  for (int g = 0; g < (relaxed ? classes - 1 : 1); ++g) {
    double mean[3] = {0, 0, 0};
    int n = 0;
    for (const TrainingSample* s : set) {
      if (s->label == 0 || (relaxed && s->label != g + 1)) continue;
      for (int k = 0; k < 3; ++k) mean[k] += s->offset[k] / 65536.0;
      ++n;
    }
    if (n == 0) continue;
    for (double& m : mean) m /= n;
    for (const TrainingSample* s : set) {
      if (s->label == 0 || (relaxed && s->label != g + 1)) continue;
      for (int k = 0; k < 3; ++k) total += std::pow(s->offset[k] / 65536.0 - mean[k], 2);
    }
  }
  return total;
}

struct Reference {
  int best = -1;
  double score = 0;
};

Reference bruteForce(const RandomSet& set, int classes, bool offsetObjective, bool relaxed, double lambda) {
  Reference r;
  const int T = int(set.thresholds.size());
  for (int t = 0; t < T; ++t) {
    std::vector<double> all(std::size_t(classes), 0), left(std::size_t(classes), 0), right(std::size_t(classes), 0);
    std::vector<const TrainingSample*> l, rr;
    for (std::size_t i = 0; i < set.samples.size(); ++i) {
      const bool goLeft = goesLeft(set.responses[i], set.thresholds[std::size_t(t)]);
      all[std::size_t(set.samples[i].label)] += 1;
      (goLeft ? left : right)[std::size_t(set.samples[i].label)] += 1;
      (goLeft ? l : rr).push_back(&set.samples[i]);
    }
    if (l.empty() || rr.empty()) continue;
    const double n = double(set.samples.size());
    const double score = offsetObjective
                             ? -(twoPassUncertainty(l, classes, relaxed) + twoPassUncertainty(rr, classes, relaxed))
                             : entropy(all, lambda) - double(l.size()) / n * entropy(left, lambda) -
                                   double(rr.size()) / n * entropy(right, lambda);
    if (r.best < 0 || score > r.score + 1e-12 * std::abs(score)) {
      r.best = t;
      r.score = score;
    }
  }
  return r;
}

void expectMatchesBruteForce(int n, int classes, bool offsetObjective, bool relaxed, double lambda, unsigned seed) {
  const int T = 20;
  const RandomSet set = randomSet(n, classes, T, seed);
  const int groups = relaxed ? classes - 1 : 1;
  const int stride = histogramStride(classes, groups);
  const std::vector<std::int64_t> hist = histogram(set, classes, stride, relaxed);
  const std::vector<double> table = xlnxTable(std::size_t(n) / 2);  // half from the table, half computed
  ScoreSettings s;
  s.classCount = classes;
  s.thresholds = T;
  s.stride = stride;
  s.offsetGroups = groups;
  s.relaxed = relaxed;
  s.backgroundWeight = lambda;
  s.xlnxTable = table.data();
  s.xlnxTableSize = std::int64_t(table.size());
  std::vector<double> scratch(T);
  double score = 0;
  const int t = bestThreshold(hist.data(), set.thresholds.data(), offsetObjective, s, scratch.data(), score);
  const Reference ref = bruteForce(set, classes, offsetObjective, relaxed, lambda);
  ASSERT_GE(ref.best, 0);
  EXPECT_NEAR(score, ref.score, 1e-6 * std::abs(ref.score)) << "n=" << n << " classes=" << classes;
  EXPECT_EQ(set.thresholds[std::size_t(t)], set.thresholds[std::size_t(ref.best)]);
}

TEST(SplitObjectives, InformationGainEqualsBruteForce) {
  for (unsigned seed = 1; seed <= 6; ++seed) expectMatchesBruteForce(3000, 4, false, false, 0.0, seed);
}

TEST(SplitObjectives, BackgroundWeightedGainEqualsBruteForce) {
  for (unsigned seed = 1; seed <= 6; ++seed) expectMatchesBruteForce(2000, 4, false, false, 3.0, seed);
}

TEST(SplitObjectives, OffsetUncertaintyEqualsTwoPassReference) {
  for (unsigned seed = 1; seed <= 6; ++seed) expectMatchesBruteForce(3000, 3, true, false, 0.0, seed);
}

TEST(SplitObjectives, RelaxedPerClassUncertaintyEqualsTwoPassReference) {
  for (unsigned seed = 1; seed <= 6; ++seed) expectMatchesBruteForce(3000, 4, true, true, 0.0, seed);
}

TEST(SplitObjectives, ManyClassesEqualBruteForce) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    expectMatchesBruteForce(3000, 12, false, false, 0.0, seed);
    expectMatchesBruteForce(3000, 12, false, false, 2.0, seed);
    expectMatchesBruteForce(3000, 12, true, false, 0.0, seed);
    expectMatchesBruteForce(3000, 12, true, true, 0.0, seed);
  }
}

TEST(SplitObjectives, ChanCombinationOfBatchesEqualsOneBatch) {
  std::mt19937 rng(5);
  std::normal_distribution<double> offset(1.0, 0.2);  // far mean, small spread: the hard case
  std::vector<std::array<std::int64_t, 3>> v(5000);
  for (auto& o : v)
    for (auto& c : o) c = std::llround(offset(rng) * 65536.0);
  auto moments = [&](std::size_t b, std::size_t e) {
    std::int64_t sums[4] = {0, 0, 0, 0};
    for (std::size_t i = b; i < e; ++i) {
      for (int k = 0; k < 3; ++k) sums[k] += v[i][k];
      sums[3] += v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
    }
    return binMoments(std::int64_t(e - b), sums);
  };
  const OffsetMoments whole = moments(0, v.size());
  OffsetMoments combined;
  std::size_t b = 0;
  for (std::size_t size : {1u, 7u, 100u, 892u, 1000u, 3000u}) {
    combined = chanCombine(combined, moments(b, b + size));
    b += size;
  }
  ASSERT_EQ(b, v.size());
  EXPECT_EQ(combined.n, whole.n);
  EXPECT_NEAR(combined.s, whole.s, 1e-9 * whole.s);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(combined.t[k], whole.t[k], 1e-9 * std::abs(whole.t[k]));
  // And both equal the two-pass definition (Eq. 3).
  std::vector<TrainingSample> samples(v.size());
  std::vector<const TrainingSample*> pointers;
  for (std::size_t i = 0; i < v.size(); ++i) {
    samples[i].label = 1;
    for (int k = 0; k < 3; ++k) samples[i].offset[k] = std::int32_t(v[i][k]);
    pointers.push_back(&samples[i]);
  }
  const double reference = twoPassUncertainty(pointers, 2, false);
  EXPECT_NEAR(whole.s, reference, 1e-9 * reference);
}

TEST(SplitObjectives, ExactLogMatchesTheLibrary) {
  for (double x : {1.0, 2.0, 3.0, 10.0, 12345.0, 0.001, 1e12, 0.70710678, 1.41421356})
    EXPECT_NEAR(exactLog(x), std::log(x), 4e-16 * std::max(1.0, std::abs(std::log(x)))) << x;
}

TEST(SplitObjectives, ResponseBinsSendNaNRight) {
  float thresholds[4] = {0.5f, -1.0f, std::nanf(""), 2.0f};
  sortThresholds(thresholds, 4);
  EXPECT_EQ(thresholds[0], -1.0f);
  EXPECT_EQ(thresholds[2], 2.0f);
  EXPECT_TRUE(std::isnan(thresholds[3]));
  EXPECT_EQ(responseBin(-2.0f, thresholds, 4), 0);
  EXPECT_EQ(responseBin(0.5f, thresholds, 4), 1);  // 0.5 <= 0.5: left of threshold 1
  EXPECT_EQ(responseBin(3.0f, thresholds, 4), 3);
  EXPECT_EQ(responseBin(std::nanf(""), thresholds, 4), 4);
}

}  // namespace
}  // namespace hf::forest::detail

namespace hf::forest::detail {
namespace {
TEST(SplitObjectives, ResponseBinCountsThresholdsBelow) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  for (int T = 1; T <= 33; ++T)
    for (int trial = 0; trial < 50; ++trial) {
      std::vector<float> t(static_cast<std::size_t>(T));
      for (float& v : t) v = rng() % 7 == 0 ? std::nanf("") : float(int(u(rng) * 4.0f)) * 0.25f;  // ties and NaNs
      sortThresholds(t.data(), T);
      for (int k = 0; k < 10; ++k) {
        const float theta = k == 0 ? t[0] : float(int(u(rng) * 4.0f)) * 0.25f;
        int below = 0;
        for (float v : t) below += v < theta;
        ASSERT_EQ(responseBin(theta, t.data(), T), std::isnan(theta) ? T : below) << "T=" << T;
      }
    }
}
}  // namespace
}  // namespace hf::forest::detail
