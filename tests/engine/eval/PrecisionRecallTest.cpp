#include <gtest/gtest.h>

#include <cmath>

#include "hf/eval/PrecisionRecall.h"

namespace hf::eval {
namespace {

GroundTruthObject object(float x, float z) {
  GroundTruthObject o;
  o.classId = 1;
  o.centre = {x, 0, z};
  return o;
}

ScoredPrediction guess(float x, float z, float score) { return ScoredPrediction{1, {x, 0, z}, score}; }

TEST(PrecisionRecall, OneCorrectAndOneMistakeAboveHandComputedArea) {
  // Thresholds below 0.31 accept both (recall 1, precision 1/2); up to 0.51 only the
  // correct one (recall 1, precision 1); then recall is 0. AP = 1 * 1.
  FrameCandidates frame{{object(0, 2)}, {guess(0.1f, 2, 0.51f), guess(2, 2, 0.31f)}};
  const PrecisionRecallCurve curve = precisionRecall({frame});
  ASSERT_FALSE(curve.points.empty());
  EXPECT_EQ(curve.objects, 1);
  EXPECT_DOUBLE_EQ(curve.points.front().recall, 1.0);
  EXPECT_DOUBLE_EQ(curve.points.front().precision, 0.5);
  EXPECT_DOUBLE_EQ(curve.points.back().precision, 1.0);
  EXPECT_EQ(curve.points.size(), 255u);  // thresholds 0, 0.002, ..., 0.508
  EXPECT_NEAR(curve.points.back().threshold, 0.508, 1e-9);
  EXPECT_DOUBLE_EQ(curve.averagePrecision, 1.0);
}

TEST(PrecisionRecall, TwoObjectsAcrossFramesGiveTheTrapezoidArea) {
  // Frame A: correct 0.5, mistake 0.4; frame B: correct 0.3 of the second object.
  // t < 0.3: recall 1, precision 2/3; 0.3 <= t < 0.4: recall 1/2, precision 1/2;
  // 0.4 <= t < 0.5: recall 1/2, precision 1. The curve runs from (1, 2/3) to (1/2, 1/2), up
  // to (1/2, 1) and down to recall 0: AP = 1/2 * (2/3 + 1/2) / 2 + 1/2 * 1 = 19/24.
  FrameCandidates a{{object(0, 2)}, {guess(0, 2, 0.501f), guess(1, 3, 0.401f)}};
  FrameCandidates b{{object(0, 3)}, {guess(0.05f, 3, 0.301f)}};
  const PrecisionRecallCurve curve = precisionRecall({a, b});
  EXPECT_EQ(curve.objects, 2);
  EXPECT_NEAR(curve.averagePrecision, 19.0 / 24.0, 1e-12);
  EXPECT_DOUBLE_EQ(curve.points.front().precision, 2.0 / 3.0);
}

TEST(PrecisionRecall, NoObjectsGivesAnEmptyCurveAndZeroNotNaN) {
  FrameCandidates frame{{}, {guess(0, 2, 0.5f)}};
  const PrecisionRecallCurve curve = precisionRecall({frame});
  EXPECT_TRUE(curve.points.empty());
  EXPECT_EQ(curve.averagePrecision, 0.0);
  EXPECT_EQ(precisionRecall({}).averagePrecision, 0.0);
}

TEST(PrecisionRecall, NoPredictionsGivesZero) {
  FrameCandidates frame{{object(0, 2)}, {}};
  const PrecisionRecallCurve curve = precisionRecall({frame});
  EXPECT_TRUE(curve.points.empty());
  EXPECT_EQ(curve.averagePrecision, 0.0);
}

TEST(PrecisionRecall, IgnoredDuplicatesDoNotLowerPrecision) {
  FrameCandidates frame{{object(0, 2)}, {guess(0, 2, 0.5f), guess(0.1f, 2, 0.4f), guess(0.2f, 2, 0.3f)}};
  const PrecisionRecallCurve curve = precisionRecall({frame});
  for (const PrecisionRecallPoint& p : curve.points) EXPECT_DOUBLE_EQ(p.precision, 1.0);
  EXPECT_DOUBLE_EQ(curve.averagePrecision, 1.0);
}

TEST(PrecisionRecall, AreaOfHandMadePoints) {
  std::vector<PrecisionRecallPoint> points(3);
  points[0] = {0.0, 1.0, 0.2};
  points[1] = {0.1, 0.6, 0.5};
  points[2] = {0.2, 0.2, 1.0};
  // 0.4 * 0.35 + 0.4 * 0.75 + 0.2 * 1 = 0.14 + 0.3 + 0.2
  EXPECT_NEAR(areaUnderCurve(points), 0.64, 1e-12);
  EXPECT_EQ(areaUnderCurve({}), 0.0);
}

}  // namespace
}  // namespace hf::eval
