// One-click placement on a perfect model of the tiny scene: the box stands on the
// floor (found by RANSAC), upright, centred under the clicked chair point.

#include "hf/annotate/Placement.h"

#include <gtest/gtest.h>

#include "AnnotateTestScene.h"
#include "BoxFitTestSupport.h"
#include "hf/core/Error.h"

namespace hf::annotate {
namespace {

TEST(Placement, BoxStandsOnTheFloorUnderTheClickedChair) {
  const test::TinyScene scene(160, 120);
  const Pose pose = test::TinyScene::viewFrom(40.0f);
  const synth::RenderResult truth = scene.render(pose);
  const auto vertices = backProjectToWorld(truth.depth, scene.camera(), pose);
  for (const WorldBox& target : scene.boxes) {
    // Click the pixel of the chair closest to its box's projected centre.
    const Eigen::Vector3f c = pose.inverse() * boxCentreWorld(target);
    float cu = 0, cv = 0;
    scene.camera().project(c.x(), c.y(), c.z(), cu, cv);
    int bu = -1, bv = -1;
    float best = 1e30f;
    for (int v = 0; v < truth.instanceId.height(); ++v)
      for (int u = 0; u < truth.instanceId.width(); ++u)
        if (truth.instanceId(u, v) == target.id) {
          const float d = (float(u) - cu) * (float(u) - cu) + (float(v) - cv) * (float(v) - cv);
          if (d < best) best = d, bu = u, bv = v;
        }
    ASSERT_GE(bu, 0) << "chair " << target.id << " not in view";
    const PlacementResult r = placeBoxAtClick(vertices, pose, bu, bv, 9, 3, target.size);
    EXPECT_EQ(r.box.id, 9);
    EXPECT_EQ(r.box.classId, 3);
    EXPECT_GT(r.planeNormal.z(), 0.999f) << "the floor is z = 0, normal +z";
    EXPECT_LT(std::abs(r.planeOffset), 0.005f);
    EXPECT_LT(std::abs(r.box.worldFromObject.translation().z()), 0.005f) << "the base is on the floor";
    EXPECT_GT((r.box.worldFromObject.linear() * Eigen::Vector3f::UnitZ()).z(), 0.999f) << "upright";
    const Eigen::Vector3f under = r.surfacePoint - Eigen::Vector3f(0, 0, r.surfacePoint.z());
    EXPECT_LT((r.box.worldFromObject.translation() - under).norm(), 0.005f) << "centred under the click";
    EXPECT_LT((boxCentreWorld(r.box) - boxCentreWorld(target)).head<2>().norm(), 0.35f) << "on the chair";
  }
}

// Sizes compared axis by axis, or x and y swapped when the yaws differ by a quarter turn
// (a square footprint).
float sizeError(const WorldBox& fitted, const WorldBox& truth) {
  Eigen::Vector3f t = truth.size;
  if (test::yawDifference(fitted, truth, 180.0f) > 45.0f) std::swap(t.x(), t.y());
  return (fitted.size - t).cwiseAbs().maxCoeff();
}

TEST(Placement, WithoutASizeTheBoxIsFittedToTheClickedChairAndFacesTheCamera) {
  const test::TinyScene scene(160, 120);
  const std::vector<Eigen::Vector3f> around = test::scenePoints(scene, 0.0f, 4, 90.0f);
  for (const float azimuth : {40.0f, 130.0f, -100.0f}) {
    const Pose pose = test::TinyScene::viewFrom(azimuth);
    const synth::RenderResult truth = scene.render(pose);
    const auto vertices = backProjectToWorld(truth.depth, scene.camera(), pose);
    for (const WorldBox& target : scene.boxes) {
      const std::string where = "chair " + std::to_string(target.id) + " from " + std::to_string(azimuth) + " deg";
      const Eigen::Vector2i pixel = test::pixelOnObject(truth.instanceId, target, pose, scene.camera());
      if (pixel.x() < 0) continue;  // hidden from there
      const PlacementResult r = placeBoxAtClick(vertices, pose, pixel.x(), pixel.y(), 9, 3, std::nullopt, {}, around);
      EXPECT_TRUE(r.fitted);
      EXPECT_EQ(r.box.id, 9);
      EXPECT_GT(r.objectPoints, 100) << where;
      EXPECT_LT(test::yawDifference(r.box, target, test::kBoxYawSymmetry), 10.0f)
          << where << ": yaw " << test::yawDegrees(r.box) << " vs " << test::yawDegrees(target);
      EXPECT_LT(sizeError(r.box, target), 0.10f) << where << ": size " << r.box.size.transpose() << " vs "
                                                 << target.size.transpose();
      EXPECT_LT((boxCentreWorld(r.box) - boxCentreWorld(target)).norm(), 0.05f) << where;
      EXPECT_LT(std::abs(r.box.worldFromObject.translation().z()), 0.005f) << where << ": on the floor";
      // The front (+x) faces the camera: of the four yaws, the one most toward it.
      const Eigen::Vector3f toCamera = pose.translation() - boxCentreWorld(r.box);
      const Eigen::Vector3f x = r.box.worldFromObject.linear().col(0), y = r.box.worldFromObject.linear().col(1);
      EXPECT_GE(x.dot(toCamera), std::abs(y.dot(toCamera))) << where;
    }
  }
}

TEST(Placement, AFitFromOneViewCoversTheVisibleChair) {
  const test::TinyScene scene(160, 120);
  const Pose pose = test::TinyScene::viewFrom(40.0f);
  const synth::RenderResult truth = scene.render(pose);
  const auto vertices = backProjectToWorld(truth.depth, scene.camera(), pose);
  const WorldBox& target = scene.boxes[0];
  const Eigen::Vector2i pixel = test::pixelOnObject(truth.instanceId, target, pose, scene.camera());
  const PlacementResult r = placeBoxAtClick(vertices, pose, pixel.x(), pixel.y(), 1, 1, std::nullopt);
  // Every visible chair point above the floor margin is inside the fitted box.
  const Pose objectFromWorld = r.box.worldFromObject.inverse();
  std::int64_t chair = 0, inside = 0;
  for (int v = 0; v < truth.instanceId.height(); ++v)
    for (int u = 0; u < truth.instanceId.width(); ++u) {
      if (truth.instanceId(u, v) != target.id || !vertices(u, v).valid() || vertices(u, v).z < 0.015f) continue;
      const Eigen::Vector3f q = objectFromWorld * vertices(u, v).toEigen();
      ++chair;
      inside += std::abs(q.x()) <= 0.5f * r.box.size.x() + 1e-3f && std::abs(q.y()) <= 0.5f * r.box.size.y() + 1e-3f &&
                q.z() <= r.box.size.z() + 1e-3f;
    }
  ASSERT_GT(chair, 100);
  EXPECT_GT(double(inside) / double(chair), 0.98);
  EXPECT_LT(sizeError(r.box, target), 0.15f) << r.box.size.transpose() << " vs " << target.size.transpose();
}

TEST(Placement, AFitNeedsAnObjectAtTheClick) {
  // The floor alone: a click on it has nothing above the plane to fit.
  const test::TinyScene scene(160, 120);
  const Pose pose = test::TinyScene::viewFrom(40.0f);
  const synth::RenderResult truth = scene.render(pose);
  const auto vertices = backProjectToWorld(truth.depth, scene.camera(), pose);
  for (int v = truth.instanceId.height() - 1; v >= 0; --v)
    for (int u = 0; u < truth.instanceId.width(); ++u)
      if (truth.instanceId(u, v) == 0 && vertices(u, v).valid() && std::abs(vertices(u, v).z) < 1e-3f) {
        EXPECT_THROW(placeBoxAtClick(vertices, pose, u, v, 1, 1, std::nullopt), Error) << u << "," << v;
        // With a size the thesis's placement still stands a box there.
        EXPECT_NO_THROW(placeBoxAtClick(vertices, pose, u, v, 1, 1, defaultBoxSize(1)));
        return;
      }
  FAIL() << "no floor pixel in view";
}

TEST(Placement, ClickWithoutModelOrOutsideTheImageIsAnError) {
  Image<fusion::Float3> empty(40, 30, fusion::Float3::invalid());
  EXPECT_THROW(placeBoxAtClick(empty, Pose::Identity(), 20, 15, 1, 1, defaultBoxSize(1)), Error);
  EXPECT_THROW(placeBoxAtClick(empty, Pose::Identity(), 40, 15, 1, 1, defaultBoxSize(1)), Error);
}

TEST(Placement, AWallAloneIsNoSupportingPlane) {
  // Camera looking along +z at a wall z = 2 (world = camera, y down): the wall faces the
  // camera, not up, so there is nothing to stand on.
  Intrinsics k;
  k.width = 64;
  k.height = 48;
  k.fx = k.fy = 50.0f;
  k.cx = 31.5f;
  k.cy = 23.5f;
  const auto wall = backProjectToWorld(Image<float>(64, 48, 2.0f), k, Pose::Identity());
  EXPECT_THROW(placeBoxAtClick(wall, Pose::Identity(), 32, 24, 1, 1, defaultBoxSize(1)), Error);
}

}  // namespace
}  // namespace hf::annotate
