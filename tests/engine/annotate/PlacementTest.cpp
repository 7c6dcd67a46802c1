// One-click placement on a perfect model of the tiny scene: the box stands on the
// floor (found by RANSAC), upright, centred under the clicked chair point.

#include "hf/annotate/Placement.h"

#include <gtest/gtest.h>

#include "AnnotateTestScene.h"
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
