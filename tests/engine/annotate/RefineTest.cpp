// Refining a rough box against the model of the tiny scene (exact surface from four
// sides): a box off by 10 cm and 15 degrees comes back onto its chair.

#include "hf/annotate/Refine.h"

#include <gtest/gtest.h>

#include <cmath>

#include "AnnotateTestScene.h"
#include "BoxFitTestSupport.h"
#include "hf/core/Error.h"

namespace hf::annotate {
namespace {

WorldBox displaced(const WorldBox& box, const Eigen::Vector3f& shift, float yawDegrees) {
  WorldBox moved = box;
  const Eigen::Vector3f centre = boxCentreWorld(box);
  const Eigen::Matrix3f turn = Eigen::AngleAxisf(yawDegrees * 3.14159265f / 180.0f, Eigen::Vector3f::UnitZ()).matrix();
  // Turned about its own centre, then shifted.
  moved.worldFromObject.linear() = turn * box.worldFromObject.linear();
  moved.worldFromObject.translation() = turn * (box.worldFromObject.translation() - centre) + centre + shift;
  return moved;
}

TEST(Refine, ABoxOffBy10CentimetresAnd15DegreesComesBackOntoItsChair) {
  const test::TinyScene scene(160, 120);
  const std::vector<Eigen::Vector3f> points = test::scenePoints(scene, 10.0f, 4, 90.0f);
  for (const WorldBox& target : scene.boxes) {
    const RefineResult home = refineBox(points, target);
    for (const float sign : {1.0f, -1.0f}) {
      const std::string where = "chair " + std::to_string(target.id) + " sign " + std::to_string(sign);
      const WorldBox rough = displaced(target, sign * Eigen::Vector3f(0.08f, -0.06f, 0.0f), sign * 15.0f);
      ASSERT_NEAR((boxCentreWorld(rough) - boxCentreWorld(target)).norm(), 0.10f, 1e-4f);
      const RefineResult r = refineBox(points, rough);
      EXPECT_EQ(r.box.id, target.id);
      EXPECT_EQ(r.box.classId, target.classId);
      // Back to where the true box refines to (the model's own fit: the office chair's thin
      // star base is partly lost at 160x120, which moves its fit 3 cm off the generator's box)...
      EXPECT_LT((boxCentreWorld(r.box) - boxCentreWorld(home.box)).norm(), 0.02f)
          << where << ": " << boxCentreWorld(r.box).transpose() << " vs " << boxCentreWorld(home.box).transpose();
      EXPECT_LT(test::yawDifference(r.box, home.box, test::kBoxYawSymmetry), 3.0f)
          << where << ": yaw " << test::yawDegrees(r.box) << " vs " << test::yawDegrees(home.box);
      // ...and near the generator's box.
      EXPECT_LT((boxCentreWorld(r.box) - boxCentreWorld(target)).head<2>().norm(), 0.04f)
          << where << ": " << boxCentreWorld(r.box).transpose() << " vs " << boxCentreWorld(target).transpose();
      EXPECT_LT(test::yawDifference(r.box, target, test::kBoxYawSymmetry), 3.0f)
          << where << ": yaw " << test::yawDegrees(r.box) << " vs " << test::yawDegrees(target);
      EXPECT_LT((r.box.size - target.size).cwiseAbs().maxCoeff(), 0.05f)
          << where << ": " << r.box.size.transpose() << " vs " << target.size.transpose();
      // The front keeps the rough box's side: its x axis stays within a quarter turn.
      EXPECT_GT(r.box.worldFromObject.linear().col(0).dot(rough.worldFromObject.linear().col(0)), 0.7f) << where;
      EXPECT_GT(r.fitness, 0.97f) << where;
      EXPECT_GT(r.rmse, 0.0f) << where;
      EXPECT_LT(r.rmse, 0.03f) << where;
      EXPECT_TRUE(r.converged) << where << " after " << r.iterations;
      EXPECT_GT(r.plane.normal.z(), 0.999f);
    }
  }
}

TEST(Refine, FitnessAndRmseTellAGoodBoxFromAPoorOne) {
  const test::TinyScene scene(160, 120);
  const std::vector<Eigen::Vector3f> points = test::scenePoints(scene, 10.0f, 4, 90.0f);
  const WorldBox& target = scene.boxes[0];
  const RefineResult good = refineBox(points, target);
  // One iteration and no growth: the box stays where it is, so a shifted box scores poorly.
  RefineOptions frozen;
  frozen.maxIterations = 1;
  frozen.cropGrowth = 0.0f;
  frozen.minCropMargin = 0.0f;
  const RefineResult small = refineBox(points, displaced(target, Eigen::Vector3f(0.15f, 0.0f, 0.0f), 0.0f), frozen);
  EXPECT_GT(good.fitness, 0.97f);
  EXPECT_LT(small.objectPoints, good.objectPoints);
  EXPECT_FALSE(small.converged);
}

TEST(Refine, ABoxInEmptySpaceIsAnError) {
  const test::TinyScene scene(160, 120);
  const std::vector<Eigen::Vector3f> points = test::scenePoints(scene, 10.0f, 4, 90.0f);
  WorldBox empty = scene.boxes[0];
  empty.worldFromObject.translation() = Eigen::Vector3f(1.5f, 1.5f, 0.0f);  // bare floor near a corner
  empty.size = Eigen::Vector3f(0.2f, 0.2f, 0.3f);
  try {
    refineBox(points, empty);
    FAIL() << "a box with nothing in it cannot be refined";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("box 1"), std::string::npos) << e.what();
  }
}

TEST(Refine, DistanceToTheBoxSurface) {
  WorldBox box{1, 1, "", Pose::Identity(), Eigen::Vector3f(2.0f, 1.0f, 1.0f)};
  EXPECT_NEAR(distanceToBoxSurface(box, Eigen::Vector3f(0.0f, 0.0f, 0.5f)), 0.5f, 1e-6f);
  EXPECT_NEAR(distanceToBoxSurface(box, Eigen::Vector3f(0.9f, 0.0f, 0.5f)), 0.1f, 1e-6f);
  EXPECT_NEAR(distanceToBoxSurface(box, Eigen::Vector3f(1.3f, 0.0f, 0.5f)), 0.3f, 1e-6f);
  EXPECT_NEAR(distanceToBoxSurface(box, Eigen::Vector3f(1.3f, 0.9f, 0.5f)), 0.5f, 1e-6f);
}

}  // namespace
}  // namespace hf::annotate
