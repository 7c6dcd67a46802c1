// Object masks from a world-frame vertex map and boxes: the half-space test, the floor
// margin, live-depth agreement, the live-depth checks (support, live surface behind, gap
// fill), first box wins, the visible fraction, and agreement with the synthetic
// generator's exact instance masks (on a perfect model, and on the sensor's depth).

#include "hf/annotate/Mask.h"

#include <gtest/gtest.h>

#include "AnnotateTestScene.h"
#include "TestSupport.h"
#include "hf/annotate/ObjectPose.h"
#include "hf/core/Error.h"
#include "hf/synth/KinectNoiseModel.h"

namespace hf::annotate {
namespace {

// 64x48 camera at the world origin looking along +z (world = camera frame).
Intrinsics smallCamera() {
  Intrinsics k;
  k.width = 64;
  k.height = 48;
  k.fx = k.fy = 50.0f;
  k.cx = 31.5f;
  k.cy = 23.5f;
  return k;
}

Image<float> constantDepth(const Intrinsics& k, float z) { return Image<float>(k.width, k.height, z); }

// A box whose object z axis points towards the camera (-z world), base at world z = zBase.
WorldBox facingBox(int id, float cx, float cy, float zBase, float sx, float sy, float depth) {
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisf(3.14159265f, Eigen::Vector3f::UnitX()).toRotationMatrix();  // object z = -world z
  pose.translation() = Eigen::Vector3f(cx, cy, zBase);
  return WorldBox{id, 1, "", pose, {sx, sy, depth}};
}

TEST(Mask, LabelsExactlyTheHitsInsideTheBox) {
  const Intrinsics k = smallCamera();
  const auto vertices = backProjectToWorld(constantDepth(k, 2.0f), k, Pose::Identity());
  // Box spanning world z in [1.9, 2.1] and x, y in [-0.4, 0.4]: the wall at z = 2 is inside.
  const WorldBox box = facingBox(5, 0.0f, 0.0f, 2.1f, 0.8f, 0.8f, 0.2f);
  const MaskResult r = renderMask(Device::cpu(), vertices, {}, k, Pose::Identity(), {box});
  std::int64_t labelled = 0;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const float x = (float(u) - k.cx) * 2.0f / k.fx, y = (float(v) - k.cy) * 2.0f / k.fy;
      const bool inside = std::abs(x) <= 0.4f && std::abs(y) <= 0.4f;
      EXPECT_EQ(r.mask(u, v), inside ? 5 : 0) << u << "," << v;
      labelled += inside;
    }
  ASSERT_EQ(r.objects.size(), 1u);
  EXPECT_EQ(r.objects[0].maskPixels, labelled);
  EXPECT_EQ(r.objects[0].occludedPixels, 0);
  EXPECT_GT(r.objects[0].visibleFraction, 0.95f);
}

TEST(Mask, HitsOutsideTheBoxOrWithoutModelAreBackground) {
  const Intrinsics k = smallCamera();
  auto vertices = backProjectToWorld(constantDepth(k, 3.0f), k, Pose::Identity());  // wall behind the box
  vertices(10, 10) = fusion::Float3::invalid();
  const WorldBox box = facingBox(1, 0.0f, 0.0f, 2.1f, 0.8f, 0.8f, 0.2f);
  const MaskResult r = renderMask(Device::cpu(), vertices, {}, k, Pose::Identity(), {box});
  for (std::int64_t i = 0; i < r.mask.pixelCount(); ++i) ASSERT_EQ(r.mask.data()[i], 0);
  EXPECT_EQ(r.objects[0].maskPixels, 0);
  EXPECT_GT(r.objects[0].silhouettePixels, 0);
  EXPECT_EQ(r.objects[0].occludedPixels, 0);  // a wall behind the box hides nothing
}

TEST(Mask, SurfaceInFrontHidesTheBoxAndLowersTheVisibleFraction) {
  const Intrinsics k = smallCamera();
  Image<float> depth = constantDepth(k, 2.0f);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width / 2; ++u) depth(u, v) = 1.0f;  // left half: a screen at 1 m
  const auto vertices = backProjectToWorld(depth, k, Pose::Identity());
  const WorldBox box = facingBox(1, 0.0f, 0.0f, 2.1f, 0.8f, 0.8f, 0.2f);
  const MaskResult r = renderMask(Device::cpu(), vertices, {}, k, Pose::Identity(), {box});
  EXPECT_EQ(r.mask(20, 24), 0);
  EXPECT_EQ(r.mask(40, 24), 1);
  EXPECT_NEAR(r.objects[0].visibleFraction, 0.5f, 0.05f);
  EXPECT_NEAR(double(r.objects[0].occludedPixels), 0.5 * double(r.objects[0].silhouettePixels), 20.0);
}

TEST(Mask, BoxCutByTheImageBorderCountsOnlyItsPartInView) {
  const Intrinsics k = smallCamera();
  const auto vertices = backProjectToWorld(constantDepth(k, 2.0f), k, Pose::Identity());
  // The image spans x in [-1.26, 1.26] at 2 m; a box centred on the right border is half in view.
  const WorldBox box = facingBox(1, 1.28f, 0.0f, 2.1f, 0.6f, 0.6f, 0.2f);
  const MaskResult r = renderMask(Device::cpu(), vertices, {}, k, Pose::Identity(), {box});
  EXPECT_NEAR(r.objects[0].visibleFraction, 0.5f, 0.07f);
  EXPECT_GT(r.objects[0].projectedArea, double(r.objects[0].silhouettePixels));
}

TEST(Mask, FloorInsideTheBoxBaseIsNotTheObject) {
  const Intrinsics k = smallCamera();
  const auto vertices = backProjectToWorld(constantDepth(k, 2.0f), k, Pose::Identity());
  // The base of this box lies 5 mm behind the wall: the wall is its supporting surface.
  WorldBox box = facingBox(1, 0.0f, 0.0f, 2.005f, 0.8f, 0.8f, 0.5f);
  MaskOptions options;
  EXPECT_EQ(renderMask(Device::cpu(), vertices, {}, k, Pose::Identity(), {box}, options).objects[0].maskPixels, 0);
  options.floorMargin = 0.0f;
  EXPECT_GT(renderMask(Device::cpu(), vertices, {}, k, Pose::Identity(), {box}, options).objects[0].maskPixels, 0);
}

TEST(Mask, LiveDepthMustAgreeWhenAToleranceIsGiven) {
  const Intrinsics k = smallCamera();
  const auto vertices = backProjectToWorld(constantDepth(k, 2.0f), k, Pose::Identity());
  Image<float> live = constantDepth(k, 2.01f);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width / 2; ++u) live(u, v) = 1.2f;  // a person walked in front, left half
  live(40, 24) = 0.0f;                                          // no live depth: the model decides
  const WorldBox box = facingBox(1, 0.0f, 0.0f, 2.1f, 0.8f, 0.8f, 0.2f);
  MaskOptions options;
  EXPECT_EQ(renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options).mask(25, 24), 1);
  options.depthTolerance = 0.03f;
  const MaskResult r = renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options);
  EXPECT_EQ(r.mask(25, 24), 0);
  EXPECT_EQ(r.mask(40, 24), 1);
  EXPECT_EQ(r.mask(41, 24), 1);
  EXPECT_NEAR(r.objects[0].visibleFraction, 0.5f, 0.05f);
}

TEST(Mask, LivePointsInsideABoxLabelWhereTheModelLostAThinPart) {
  const Intrinsics k = smallCamera();
  const auto vertices = backProjectToWorld(constantDepth(k, 3.0f), k, Pose::Identity());  // model: the wall behind
  Image<float> live = constantDepth(k, 3.0f);
  live(32, 24) = 2.0f;  // a thin leg at 2 m that the model lost
  const WorldBox box = facingBox(1, 0.0f, 0.0f, 2.1f, 0.8f, 0.8f, 0.2f);
  MaskOptions options;
  options.labelLivePoints = false;
  EXPECT_EQ(renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options).mask(32, 24), 0);
  options.labelLivePoints = true;  // the default
  const MaskResult r = renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options);
  EXPECT_EQ(r.mask(32, 24), 1);
  EXPECT_EQ(r.objects[0].maskPixels, 1);
}

TEST(Mask, APixelWithoutModelOrLiveDepthTakesTheLabelOfItsNeighbours) {
  const Intrinsics k = smallCamera();
  auto vertices = backProjectToWorld(constantDepth(k, 2.0f), k, Pose::Identity());
  Image<float> live = constantDepth(k, 2.0f);
  // A gap at a silhouette: the sensor dropped the depth and the model lost the surface.
  vertices(32, 24) = fusion::Float3::invalid();
  live(32, 24) = 0.0f;
  // Model lost, live depth present (behind the box): evidence, so no fill.
  vertices(20, 24) = fusion::Float3::invalid();
  live(20, 24) = 3.0f;
  const WorldBox box = facingBox(1, 0.0f, 0.0f, 2.1f, 0.8f, 0.8f, 0.2f);
  MaskOptions options;
  const MaskResult filled = renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options);
  EXPECT_EQ(filled.mask(32, 24), 1);
  EXPECT_EQ(filled.mask(20, 24), 0);
  options.fillGaps = false;
  const MaskResult unfilled = renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options);
  EXPECT_EQ(unfilled.mask(32, 24), 0);
  EXPECT_EQ(filled.objects[0].maskPixels, unfilled.objects[0].maskPixels + 1) << "the count includes the filled pixel";
}

TEST(Mask, GapsWithFewLabelledNeighboursOrOutsideTheBoxStayBackground) {
  const Intrinsics k = smallCamera();
  // The wall at 2 m, but the model and the sensor see nothing in the columns u >= 33.
  Image<float> depth = constantDepth(k, 2.0f);
  for (int v = 0; v < k.height; ++v)
    for (int u = 33; u < k.width; ++u) depth(u, v) = 0.0f;
  const auto vertices = backProjectToWorld(depth, k, Pose::Identity());
  // The box covers x in [-0.4, 0.4] at 2 m, pixels 22..41: its right part has no evidence.
  const WorldBox box = facingBox(1, 0.0f, 0.0f, 2.1f, 0.8f, 0.8f, 0.2f);
  const MaskResult r = renderMask(Device::cpu(), vertices, depth, k, Pose::Identity(), {box});
  EXPECT_EQ(r.mask(32, 24), 1);
  EXPECT_EQ(r.mask(33, 24), 1) << "three labelled neighbours";
  EXPECT_EQ(r.mask(34, 24), 0) << "one pass only: no labelled neighbour";
  MaskOptions four;
  four.gapNeighbours = 4;
  EXPECT_EQ(renderMask(Device::cpu(), vertices, depth, k, Pose::Identity(), {box}, four).mask(33, 24), 0)
      << "three labelled neighbours: one short of four";
  // A lone labelled pixel gives its gap neighbours too few votes.
  auto lone = backProjectToWorld(Image<float>(k.width, k.height, 0.0f), k, Pose::Identity());
  lone(32, 24) = fusion::Float3{0.0f, 0.0f, 2.0f};
  const MaskResult single = renderMask(Device::cpu(), lone, {}, k, Pose::Identity(), {box});
  EXPECT_EQ(single.objects[0].maskPixels, 1);
  // Rays of column 42 pass through the box's front face, those of column 43 miss it: a gap
  // there stays background even with three labelled neighbours in column 42.
  auto edge = backProjectToWorld(constantDepth(k, 2.0f), k, Pose::Identity());
  Image<float> edgeLive = constantDepth(k, 2.0f);
  for (int v = 22; v <= 26; ++v) {
    edge(42, v) = fusion::Float3{0.39f, edge(42, v).y, 2.0f};  // hits inside the box
    edge(43, v) = fusion::Float3::invalid();
    edgeLive(43, v) = 0.0f;
  }
  const MaskResult cut = renderMask(Device::cpu(), edge, edgeLive, k, Pose::Identity(), {box});
  EXPECT_EQ(cut.mask(42, 24), 1);
  EXPECT_EQ(cut.mask(43, 24), 0);
}

// The fused model is wider than the object where no measurement carved free space: in
// the projector's shadow beside it and against background beyond the sensor's range.
TEST(Mask, AModelHitWhereTheFrameHasNoDepthNeedsALivePointOfTheBoxNextToIt) {
  const Intrinsics k = smallCamera();
  const auto vertices = backProjectToWorld(constantDepth(k, 2.0f), k, Pose::Identity());  // the model: all inside
  Image<float> live = constantDepth(k, 2.0f);
  for (int v = 0; v < k.height; ++v)
    for (int u = 31; u < k.width; ++u) live(u, v) = 0.0f;  // the sensor saw nothing right of column 30
  for (int v = 9; v <= 11; ++v)
    for (int u = 23; u <= 25; ++u) live(u, v) = 3.0f;  // background behind the box around (24, 10)...
  live(24, 10) = 0.0f;                                   // ...which has no depth
  live(26, 24) = 0.0f;                                   // a dropout amid the object
  for (int v = 20; v <= 28; ++v)
    for (int u = 21; u <= 23; ++u) live(u, v) = 0.0f;  // no depth left of the object: the projector's shadow
  const WorldBox box = facingBox(1, 0.0f, 0.0f, 2.1f, 0.8f, 0.8f, 0.2f);  // pixels 22..41
  MaskOptions options;
  options.fillGaps = false;
  const MaskResult r = renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options);
  EXPECT_EQ(r.mask(30, 24), 1) << "live point in the box";
  EXPECT_EQ(r.mask(31, 24), 1) << "no depth, a live point of the box next to it: a dropout at the edge";
  EXPECT_EQ(r.mask(32, 24), 0) << "no depth and no live point of the box within a pixel";
  EXPECT_EQ(r.mask(40, 24), 0);
  EXPECT_EQ(r.mask(26, 24), 1);
  EXPECT_EQ(r.mask(24, 10), 0) << "live points next to it, but behind the box";
  EXPECT_EQ(r.mask(23, 24), 0) << "the object's live points lie right of it only: the projector's (+x) shadow";
  options.projectorSide = -1;
  EXPECT_EQ(renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options).mask(23, 24), 1);
  EXPECT_EQ(renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options).mask(31, 24), 0);
  options.projectorSide = 1;
  options.liveSupportRadius = 0;  // the model alone, as before
  const MaskResult old = renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options);
  EXPECT_EQ(old.mask(32, 24), 1);
  EXPECT_EQ(old.mask(40, 24), 1);
  options.liveSupportRadius = 3;
  EXPECT_EQ(renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options).mask(33, 24), 1);
  // Without any live depth image there is nothing to check against: the model decides.
  EXPECT_EQ(renderMask(Device::cpu(), vertices, {}, k, Pose::Identity(), {box}).mask(40, 24), 1);
}

TEST(Mask, AModelHitWithTheLiveSurfaceWellBehindItIsNotTheObject) {
  const Intrinsics k = smallCamera();
  const auto vertices = backProjectToWorld(constantDepth(k, 2.0f), k, Pose::Identity());  // the model: all inside
  Image<float> live = constantDepth(k, 2.0f);
  live(30, 24) = 3.0f;   // the wall behind: the model is wider than the object here
  live(31, 24) = 2.02f;  // within the margin (3 cm): the object
  live(32, 24) = 2.07f;  // behind the hit by more than the margin, but inside the box: its live point labels it
  const WorldBox box = facingBox(1, 0.0f, 0.0f, 2.1f, 0.8f, 0.8f, 0.2f);
  MaskOptions options;
  const MaskResult r = renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options);
  EXPECT_EQ(r.mask(30, 24), 0);
  EXPECT_EQ(r.mask(31, 24), 1);
  EXPECT_EQ(r.mask(32, 24), 1);
  options.labelLivePoints = false;
  EXPECT_EQ(renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options).mask(32, 24), 0);
  options.liveBehindMargin = 0.0f;  // off: the model decides, as before
  EXPECT_EQ(renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options).mask(30, 24), 1);
}

TEST(Mask, APixelWithoutLiveDepthWhoseModelHitIsBehindTheBoxIsAGap) {
  const Intrinsics k = smallCamera();
  auto vertices = backProjectToWorld(constantDepth(k, 2.0f), k, Pose::Identity());
  Image<float> live = constantDepth(k, 2.0f);
  // The object's edge where the sensor dropped the depth and the TSDF eroded the surface:
  // the model shows the wall behind the box.
  vertices(32, 24) = fusion::Float3{vertices(32, 24).x * 1.5f, vertices(32, 24).y * 1.5f, 3.0f};
  live(32, 24) = 0.0f;
  // An occluder's edge in front of the box, without live depth: not a gap.
  vertices(28, 24) = fusion::Float3{vertices(28, 24).x * 0.5f, vertices(28, 24).y * 0.5f, 1.0f};
  live(28, 24) = 0.0f;
  const WorldBox box = facingBox(1, 0.0f, 0.0f, 2.1f, 0.8f, 0.8f, 0.2f);
  MaskOptions options;
  const MaskResult r = renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options);
  EXPECT_EQ(r.mask(32, 24), 1);
  EXPECT_EQ(r.mask(28, 24), 0);
  options.fillGapsOverModel = false;  // a model hit is evidence, as before
  EXPECT_EQ(renderMask(Device::cpu(), vertices, live, k, Pose::Identity(), {box}, options).mask(32, 24), 0);
}

// The failure the live-depth checks are for, end to end: the sensor's depth (hf synth's
// Kinect model: projector shadow, edge dropouts, lateral noise) and a model that, as a
// TSDF does, extends near surfaces into the pixels no measurement carved (here: where the
// sensor has no depth, the nearest surface within 3 px). The checks must bring the masks
// clearly closer to the generator's instance masks.
TEST(Mask, TheLiveDepthChecksKeepAWidenedModelOutOfTheShadowOnTheSensorsDepth) {
  const test::TinyScene scene(320, 240);
  const synth::KinectNoiseModel sensor(synth::KinectNoiseParameters{}, 7);
  MaskOptions old;
  old.liveSupportRadius = 0;
  old.liveBehindMargin = 0.0f;
  old.fillGapsOverModel = false;
  MaskRenderer checked(Device::cpu()), before(Device::cpu(), old);
  double iouChecked = 0.0, iouBefore = 0.0;
  int pairs = 0;
  for (float azimuth : {-20.0f, 40.0f, 100.0f, 200.0f}) {
    const Pose pose = test::TinyScene::viewFrom(azimuth, 1.6f);
    const synth::RenderResult truth = scene.render(pose);
    Image<float> live;
    sensor.applyDepth(truth, scene.camera(), std::int64_t(azimuth), live);
    Image<float> model = truth.depth;
    const int w = model.width(), h = model.height();
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        if (live(u, v) > 0.0f) continue;
        for (int dv = -3; dv <= 3; ++dv)
          for (int du = -3; du <= 3; ++du) {
            const int nu = u + du, nv = v + dv;
            if (nu < 0 || nv < 0 || nu >= w || nv >= h || !(truth.depth(nu, nv) > 0.0f)) continue;
            if (!(model(u, v) > 0.0f) || truth.depth(nu, nv) < model(u, v)) model(u, v) = truth.depth(nu, nv);
          }
      }
    const MaskResult a = checked.renderFromDepth(model, live, scene.camera(), pose, scene.boxes);
    const MaskResult b = before.renderFromDepth(model, live, scene.camera(), pose, scene.boxes);
    for (const WorldBox& box : scene.boxes) {
      std::int64_t truePixels = 0;
      for (std::int64_t i = 0; i < truth.instanceId.pixelCount(); ++i) truePixels += truth.instanceId.data()[i] == box.id;
      if (truePixels < 100) continue;
      iouChecked += test::maskIou(a.mask, truth.instanceId, box.id);
      iouBefore += test::maskIou(b.mask, truth.instanceId, box.id);
      ++pairs;
    }
  }
  ASSERT_GT(pairs, 4);
  iouChecked /= pairs, iouBefore /= pairs;
  EXPECT_GT(iouChecked, iouBefore + 0.02) << "mean IoU with the checks " << iouChecked << ", without " << iouBefore;
}

TEST(Mask, FirstBoxInTheListWinsWhereBoxesOverlap) {
  const Intrinsics k = smallCamera();
  const auto vertices = backProjectToWorld(constantDepth(k, 2.0f), k, Pose::Identity());
  const WorldBox a = facingBox(3, -0.2f, 0.0f, 2.1f, 0.8f, 0.8f, 0.2f);
  const WorldBox b = facingBox(9, 0.2f, 0.0f, 2.1f, 0.8f, 0.8f, 0.2f);
  const MaskResult ab = renderMask(Device::cpu(), vertices, {}, k, Pose::Identity(), {a, b});
  const MaskResult ba = renderMask(Device::cpu(), vertices, {}, k, Pose::Identity(), {b, a});
  EXPECT_EQ(ab.mask(32, 24), 3);
  EXPECT_EQ(ba.mask(32, 24), 9);
  EXPECT_EQ(ab.objects[0].maskPixels + ab.objects[1].maskPixels, ba.objects[0].maskPixels + ba.objects[1].maskPixels);
}

TEST(Mask, BadInputIsAnError) {
  const Intrinsics k = smallCamera();
  const auto vertices = backProjectToWorld(constantDepth(k, 2.0f), k, Pose::Identity());
  const WorldBox box = facingBox(1, 0.0f, 0.0f, 2.1f, 0.8f, 0.8f, 0.2f);
  Intrinsics other = k;
  other.width = 32;
  EXPECT_THROW(renderMask(Device::cpu(), vertices, {}, other, Pose::Identity(), {box}), Error);
  EXPECT_THROW(renderMask(Device::cpu(), vertices, Image<float>(3, 3), k, Pose::Identity(), {box}), Error);
  WorldBox bad = box;
  bad.size.x() = -1.0f;
  EXPECT_THROW(renderMask(Device::cpu(), vertices, {}, k, Pose::Identity(), {bad}), Error);
  MaskOptions options;
  options.depthTolerance = -1.0f;
  EXPECT_THROW(MaskRenderer(Device::cpu(), options), Error);
  for (int n : {0, 9}) {
    MaskOptions gaps;
    gaps.gapNeighbours = n;
    EXPECT_THROW(MaskRenderer(Device::cpu(), gaps), Error) << n;
  }
  MaskOptions support;
  support.liveSupportRadius = -1;
  EXPECT_THROW(MaskRenderer(Device::cpu(), support), Error);
  support = MaskOptions{};
  support.liveBehindMargin = std::nanf("");
  EXPECT_THROW(MaskRenderer(Device::cpu(), support), Error);
  support = MaskOptions{};
  support.projectorSide = 2;
  EXPECT_THROW(MaskRenderer(Device::cpu(), support), Error);
}

TEST(Mask, NoBoxesGiveAnEmptyMask) {
  const Intrinsics k = smallCamera();
  const auto vertices = backProjectToWorld(constantDepth(k, 2.0f), k, Pose::Identity());
  const MaskResult r = renderMask(Device::cpu(), vertices, {}, k, Pose::Identity(), {});
  EXPECT_TRUE(r.objects.empty());
  for (std::int64_t i = 0; i < r.mask.pixelCount(); ++i) ASSERT_EQ(r.mask.data()[i], 0);
}

TEST(Mask, MatchesTheGeneratorsInstanceMaskOnAPerfectModel) {
  const test::TinyScene scene;
  MaskRenderer renderer(Device::cpu());
  int compared = 0;
  for (float azimuth : {-20.0f, 40.0f, 130.0f}) {
    const Pose pose = test::TinyScene::viewFrom(azimuth);
    const synth::RenderResult truth = scene.render(pose);
    const auto vertices = backProjectToWorld(truth.depth, scene.camera(), pose);
    const MaskResult r = renderer.render(vertices, truth.depth, scene.camera(), pose, scene.boxes);
    for (const WorldBox& box : scene.boxes) {
      std::int64_t truthPixels = 0;  // NOLINT
      for (std::int64_t i = 0; i < truth.instanceId.pixelCount(); ++i) truthPixels += truth.instanceId.data()[i] == box.id;
      if (truthPixels < 50) continue;
      EXPECT_GT(test::maskIou(r.mask, truth.instanceId, box.id), 0.93) << "azimuth " << azimuth << " box " << box.id;
      ++compared;
    }
  }
  EXPECT_GE(compared, 4);
}

TEST(Mask, TheModelGivenAsDepthGivesTheMaskOfItsVertexMap) {
  const test::TinyScene scene;
  MaskRenderer renderer(Device::cpu());
  for (float azimuth : {-20.0f, 130.0f}) {
    const Pose pose = test::TinyScene::viewFrom(azimuth);
    const synth::RenderResult truth = scene.render(pose);
    const auto vertices = backProjectToWorld(truth.depth, scene.camera(), pose);
    const MaskResult a = renderer.render(vertices, truth.depth, scene.camera(), pose, scene.boxes);
    const MaskResult b = renderer.renderFromDepth(truth.depth, truth.depth, scene.camera(), pose, scene.boxes);
    // The same points, up to float rounding of the world-frame round trip at box faces.
    std::int64_t differ = 0, labelled = 0;
    for (std::int64_t i = 0; i < a.mask.pixelCount(); ++i) {
      differ += a.mask.data()[i] != b.mask.data()[i];
      labelled += a.mask.data()[i] != 0;
    }
    EXPECT_GT(labelled, 500);
    EXPECT_LE(differ, 2) << "azimuth " << azimuth;
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (std::size_t i = 0; i < a.objects.size(); ++i)
      EXPECT_EQ(a.objects[i].silhouettePixels, b.objects[i].silhouettePixels);
  }
  EXPECT_THROW(renderer.renderFromDepth(Image<float>(8, 8, 1.0f), {}, scene.camera(), Pose::Identity(), scene.boxes),
               Error);
}

TEST(Mask, WorksOnEveryDevicePresent) {
  const test::TinyScene scene(80, 60);
  const Pose pose = test::TinyScene::viewFrom(40.0f);
  const synth::RenderResult truth = scene.render(pose);
  const auto vertices = backProjectToWorld(truth.depth, scene.camera(), pose);
  const MaskResult cpu = renderMask(Device::cpu(), vertices, truth.depth, scene.camera(), pose, scene.boxes);
  const MaskResult cpuFromDepth = MaskRenderer(Device::cpu()).renderFromDepth(truth.depth, truth.depth, scene.camera(),
                                                                              pose, scene.boxes);
  for (const Device& device : hf::test::devicesPresent()) {
    const MaskResult r = renderMask(device, vertices, truth.depth, scene.camera(), pose, scene.boxes);
    EXPECT_EQ(r.mask, cpu.mask) << device.toString();
    MaskRenderer renderer(device);
    EXPECT_EQ(renderer.renderFromDepth(truth.depth, truth.depth, scene.camera(), pose, scene.boxes).mask,
              cpuFromDepth.mask)
        << device.toString();
  }
  if (!cudaBuilt()) {
    EXPECT_THROW(MaskRenderer(Device::cuda()), Error);
  }
}

TEST(ObjectPose, CameraFromObjectIsTheInverseCameraPoseTimesTheObjectPose) {
  const Pose worldFromCamera = test::TinyScene::viewFrom(30.0f);
  const Pose worldFromObject = poseFromTum(0.3f, -0.2f, 0.0f, 0.0f, 0.0f, 0.25881905f, 0.96592583f);
  const Pose t = cameraFromObject(worldFromCamera, worldFromObject);
  EXPECT_TRUE((worldFromCamera * t).isApprox(worldFromObject, 1e-5f));
  const WorldBox box{4, 2, "", worldFromObject, {0.5f, 0.5f, 0.9f}};
  const io::ObjectAnnotation a = annotateObject(box, worldFromCamera);
  EXPECT_EQ(a.id, 4);
  EXPECT_EQ(a.classId, 2);
  EXPECT_TRUE(a.cameraFromObject.isApprox(t));
  EXPECT_EQ(a.size, box.size);
  const auto corners = boxCornersWorld(box);
  ASSERT_EQ(corners.size(), 8u);
  EXPECT_TRUE(corners[0].isApprox(worldFromObject * Eigen::Vector3f(-0.25f, -0.25f, 0.0f)));
  EXPECT_TRUE(corners[7].isApprox(worldFromObject * Eigen::Vector3f(0.25f, 0.25f, 0.9f)));
}

}  // namespace
}  // namespace hf::annotate
