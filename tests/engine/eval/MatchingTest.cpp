#include <gtest/gtest.h>

#include "hf/eval/Matching.h"

namespace hf::eval {
namespace {

GroundTruthObject object(float x, float y, float z, int classId = 1) {
  GroundTruthObject o;
  o.classId = classId;
  o.centre = {x, y, z};
  return o;
}

ScoredPrediction guess(float x, float y, float z, float score, int classId = 1) {
  return ScoredPrediction{classId, {x, y, z}, score};
}

TEST(Matching, PredictionWithinThirtyCentimetresIsCorrect) {
  const FrameMatch m = matchPredictions({guess(0.29f, 0, 2, 0.5f)}, {object(0, 0, 2)});
  EXPECT_EQ(m.correct, 1);
  EXPECT_EQ(m.mistakes, 0);
  EXPECT_EQ(m.truthIndex[0], 0);
}

TEST(Matching, PredictionBeyondThirtyCentimetresIsAMistake) {
  const FrameMatch m = matchPredictions({guess(0.31f, 0, 2, 0.5f)}, {object(0, 0, 2)});
  EXPECT_EQ(m.correct, 0);
  EXPECT_EQ(m.mistakes, 1);
  EXPECT_EQ(m.outcomes[0], MatchOutcome::Mistake);
}

TEST(Matching, ObjectCountsOnceAndLaterPredictionsInItsSphereAreIgnored) {
  // Given weakest first: the strongest (index 1) takes the object, the other is ignored.
  const FrameMatch m = matchPredictions({guess(0.1f, 0, 2, 0.2f), guess(0.05f, 0, 2, 0.9f)}, {object(0, 0, 2)});
  EXPECT_EQ(m.correct, 1);
  EXPECT_EQ(m.ignored, 1);
  EXPECT_EQ(m.mistakes, 0);
  EXPECT_EQ(m.outcomes[1], MatchOutcome::Correct);
  EXPECT_EQ(m.outcomes[0], MatchOutcome::Ignored);
}

TEST(Matching, PredictionTakesTheUnmatchedObjectWhenTwoAreNear) {
  const FrameMatch m = matchPredictions({guess(0.0f, 0, 2, 0.9f), guess(0.1f, 0, 2, 0.5f)},
                                        {object(0, 0, 2), object(0.2f, 0, 2)});
  EXPECT_EQ(m.correct, 2);
  EXPECT_EQ(m.truthIndex[0], 0);
  EXPECT_EQ(m.truthIndex[1], 1);
}

TEST(Matching, ClassAwareNeedsTheObjectsClass) {
  MatchOptions options;
  options.classAware = true;
  const FrameMatch wrong = matchPredictions({guess(0, 0, 2, 0.5f, 2)}, {object(0, 0, 2, 1)}, options);
  EXPECT_EQ(wrong.correct, 0);
  EXPECT_EQ(wrong.mistakes, 1);
  const FrameMatch agnostic = matchPredictions({guess(0, 0, 2, 0.5f, 2)}, {object(0, 0, 2, 1)});
  EXPECT_EQ(agnostic.correct, 1);
}

TEST(Matching, EmptyInputsGiveZeroCounts) {
  const FrameMatch none = matchPredictions({}, {object(0, 0, 2)});
  EXPECT_EQ(none.correct + none.mistakes + none.ignored, 0);
  const FrameMatch noTruth = matchPredictions({guess(0, 0, 2, 0.5f)}, {});
  EXPECT_EQ(noTruth.mistakes, 1);
}

}  // namespace
}  // namespace hf::eval
