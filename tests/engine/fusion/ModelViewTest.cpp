// KinectFusion::modelView(): the raycast made at the end of each integrated frame (the
// next frame's ICP target) is the model seen from pose(), like raycast(pose(), K), and
// only the parts asked for are brought to the host.

#include <gtest/gtest.h>

#include <cmath>

#include "FusionTestScene.h"
#include "TestSupport.h"
#include "hf/fusion/KinectFusion.h"

namespace hf::fusion {
namespace {

const Intrinsics kCamera = Intrinsics::kinectV1().resized(160, 120);

struct Orbit {
  synth::RenderScene scene = test::makeTestScene();
  std::vector<Pose> poses = test::orbitPoses(8);
  FusionOptions options = [this] {
    FusionOptions o = test::testOptions();
    o.initialPose = poses[0];
    return o;
  }();
  io::Frame frame(int i) { return test::renderFrame(scene, kCamera, poses[std::size_t(i)], i); }
};

TEST(ModelView, IsTheModelSeenFromTheCurrentPoseAtEveryPixel) {
  Orbit run;
  KinectFusion fusion(kCamera, run.options);
  for (int i = 0; i < 4; ++i) fusion.processFrame(run.frame(i));
  const RaycastImages& view = fusion.modelView();
  EXPECT_TRUE(view.pose.isApprox(fusion.pose()));
  EXPECT_EQ(view.intrinsics.width, kCamera.width);
  ASSERT_TRUE(view.vertices.sameSize(kCamera.width, kCamera.height));
  ASSERT_TRUE(view.normals.sameSize(kCamera.width, kCamera.height));
  ASSERT_TRUE(view.depth.sameSize(kCamera.width, kCamera.height));
  EXPECT_TRUE(view.shaded.empty());
  EXPECT_TRUE(view.color.empty());

  // The free-viewpoint raycast from the same pose sees the same surface (its rays start
  // at the volume's entry instead of before the frame's depth).
  const RaycastImages reference = fusion.raycast(fusion.pose(), kCamera);
  std::int64_t both = 0, either = 0, agree = 0;
  const Pose cameraFromWorld = fusion.pose().inverse();
  for (std::int64_t i = 0; i < view.depth.pixelCount(); ++i) {
    const bool a = view.depth.data()[i] > 0.0f, b = reference.depth.data()[i] > 0.0f;
    EXPECT_EQ(a, view.vertices.data()[i].valid()) << "pixel " << i;
    either += a || b;
    if (!(a && b)) continue;
    ++both;
    const Float3 v = view.vertices.data()[i], r = reference.vertices.data()[i];
    // Box edges and corners may differ by a sample; everything else agrees.
    agree += norm(v - r) < 2e-3f && dot(view.normals.data()[i], reference.normals.data()[i]) > 0.99f;
    const Eigen::Vector3f c = cameraFromWorld * Eigen::Vector3f(v.x, v.y, v.z);
    EXPECT_NEAR(c.z(), view.depth.data()[i], 1e-4f) << "pixel " << i;
  }
  EXPECT_GT(both, kCamera.width * kCamera.height / 2);
  EXPECT_GE(double(both), 0.98 * double(either));
  EXPECT_GE(double(agree), 0.98 * double(both));
}

TEST(ModelView, CoversPixelsWhereTheFrameHadNoDepth) {
  Orbit run;
  KinectFusion fusion(kCamera, run.options);
  fusion.processFrame(run.frame(0));
  io::Frame holed = run.frame(1);
  for (int y = 0; y < kCamera.height; ++y)
    for (int x = 0; x < kCamera.width / 2; ++x) holed.depth(x, y) = 0.0f;
  ASSERT_EQ(fusion.processFrame(holed).state, TrackingState::Tracked);
  const RaycastImages& view = fusion.modelView(ModelViewPart::Depth);
  const RaycastImages reference = fusion.raycast(fusion.pose(), kCamera);
  int hits = 0, same = 0;
  for (int y = 0; y < kCamera.height; ++y)
    for (int x = 0; x < kCamera.width / 2; ++x) {
      hits += reference.depth(x, y) > 0.0f;
      same += (reference.depth(x, y) > 0.0f) == (view.depth(x, y) > 0.0f);
    }
  EXPECT_GT(hits, kCamera.width * kCamera.height / 8);
  EXPECT_GE(same, kCamera.width * kCamera.height / 2 * 99 / 100);
}

TEST(ModelView, FollowsEachIntegratedFrameAndIgnoresLostOnes) {
  Orbit run;
  KinectFusion fusion(kCamera, run.options);
  fusion.processFrame(run.frame(0));
  const Image<float> first = fusion.modelView(ModelViewPart::Depth).depth;
  ASSERT_EQ(fusion.processFrame(run.frame(1)).state, TrackingState::Tracked);
  const RaycastImages& view = fusion.modelView(ModelViewPart::Depth);
  EXPECT_TRUE(view.pose.isApprox(fusion.pose()));
  EXPECT_NE(view.depth, first);
  const Image<float> tracked = view.depth;
  io::Frame lost = run.frame(2);
  lost.depth.fill(0.0f);
  ASSERT_EQ(fusion.processFrame(lost).state, TrackingState::Lost);
  EXPECT_EQ(fusion.modelView(ModelViewPart::Depth).depth, tracked);
  // integrateAtPose renders from the pose it was given.
  fusion.integrateAtPose(run.frame(3), run.poses[3]);
  EXPECT_TRUE(fusion.modelView().pose.isApprox(run.poses[3]));
  EXPECT_NE(fusion.modelView().depth, tracked);
}

TEST(ModelView, BringsOnlyThePartsAskedFor) {
  Orbit run;
  KinectFusion fusion(kCamera, run.options);
  fusion.processFrame(run.frame(0));
  const RaycastImages& vertices = fusion.modelView(ModelViewPart::Vertices);
  EXPECT_FALSE(vertices.vertices.empty());
  EXPECT_TRUE(vertices.normals.empty());
  EXPECT_TRUE(vertices.depth.empty());
  // Asking again in the same frame adds parts without dropping the ones already there.
  const RaycastImages& more = fusion.modelView(ModelViewPart::Normals | ModelViewPart::Depth);
  EXPECT_EQ(&more, &vertices);
  EXPECT_FALSE(more.vertices.empty());
  EXPECT_FALSE(more.normals.empty());
  EXPECT_FALSE(more.depth.empty());
  // After the next frame, parts not asked for again are dropped (never a stale image).
  fusion.processFrame(run.frame(1));
  const RaycastImages& next = fusion.modelView(ModelViewPart::Depth);
  EXPECT_TRUE(next.vertices.empty());
  EXPECT_TRUE(next.normals.empty());
  EXPECT_FALSE(next.depth.empty());
}

TEST(ModelView, IsEmptyBeforeTheFirstFrameAndAfterReset) {
  Orbit run;
  KinectFusion fusion(kCamera, run.options);
  EXPECT_TRUE(fusion.modelView().vertices.empty());
  EXPECT_TRUE(fusion.modelView().depth.empty());
  EXPECT_TRUE(fusion.modelView().pose.isApprox(run.poses[0]));
  fusion.processFrame(run.frame(0));
  EXPECT_GT(fusion.modelView().hitCount(), 0);
  fusion.reset();
  EXPECT_TRUE(fusion.modelView().vertices.empty());
  EXPECT_TRUE(fusion.modelView().normals.empty());
  EXPECT_EQ(fusion.modelView().hitCount(), 0);
}

}  // namespace
}  // namespace hf::fusion
