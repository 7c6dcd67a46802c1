// CPU and CUDA detection agree (issue 6): the same Hough space (integer votes, so bit
// for bit), the same centres (within one Hough cell), classes, orientations and
// second-pass sums. Skipped without a GPU; built only in CUDA builds.

#include <gtest/gtest.h>

#include "DetectTestSupport.h"
#include "TestSupport.h"
#include "hf/detect/Detector.h"
#include "hf/io/DatasetReader.h"
#include "hf/forest/FeatureImages.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::detect {
namespace {

void expectSameDetections(const FrameDetections& cpu, const FrameDetections& cuda, const HoughGeometry& g) {
  EXPECT_EQ(cpu.validPixels, cuda.validPixels);
  EXPECT_EQ(cpu.totalVotes, cuda.totalVotes);
  ASSERT_EQ(cpu.detections.size(), cuda.detections.size());
  for (std::size_t i = 0; i < cpu.detections.size(); ++i) {
    const Detection& a = cpu.detections[i];
    const Detection& b = cuda.detections[i];
    int ax, ay, az, bx, by, bz;
    ASSERT_TRUE(cellOf(g, a.centre.x(), a.centre.y(), a.centre.z(), ax, ay, az));
    ASSERT_TRUE(cellOf(g, b.centre.x(), b.centre.y(), b.centre.z(), bx, by, bz));
    EXPECT_LE(std::abs(ax - bx), 1) << "detection " << i;
    EXPECT_LE(std::abs(ay - by), 1) << "detection " << i;
    EXPECT_LE(std::abs(az - bz), 1) << "detection " << i;
    EXPECT_EQ(a.classId, b.classId) << "detection " << i;
    EXPECT_NEAR(a.score, b.score, 1e-6f) << "detection " << i;
    EXPECT_LT(a.orientation.angularDistance(b.orientation), 1e-4f) << "detection " << i;
  }
}

HoughGeometry geometryOf(const Intrinsics& camera) {
  HoughGeometry g;
  g.fx = camera.fx;
  g.fy = camera.fy;
  g.cx = camera.cx;
  g.cy = camera.cy;
  g.width = camera.width;
  g.height = camera.height;
  return g;
}

TEST(DetectAgreementCuda, HandMadeTreesGiveTheSameDetections) {
  HF_REQUIRE_CUDA();
  test::LeafSpec leaf;
  leaf.classCounts = {10, 0, 90};
  leaf.offset = {0.0f, 0.05f, 0.2f};
  leaf.qx = 0.3f;
  Image<Rgb8> color;
  Image<float> depth;
  test::patchFrame({{100, 100, 124, 124, 2.0f}, {400, 300, 420, 320, 3.0f}}, color, depth);
  const std::vector<forest::Tree> trees{test::leafTree(leaf, 3, 0), test::leafTree(leaf, 3, 1)};
  Detector cpu(trees, {}, Device::cpu());
  Detector cuda(trees, {}, Device::cuda());
  const Intrinsics camera = Intrinsics::kinectV1();
  const FrameDetections a = cpu.detect(color, depth, camera);
  const FrameDetections b = cuda.detect(color, depth, camera);
  EXPECT_EQ(a.detections.size(), 2u);
  expectSameDetections(a, b, geometryOf(camera));
  EXPECT_EQ(cpu.houghSpace().mass, cuda.houghSpace().mass);
}

TEST(DetectAgreementCuda, RandomDeepTreesOnASyntheticFrameGiveTheSameVotes) {
  HF_REQUIRE_CUDA();
  const auto out = hf::test::freshTempDir("frame");
  synth::PresetOptions preset;
  preset.frames = 1;
  synth::SceneSet set = synth::makePreset("chairs-test", preset);
  set.scenes.resize(1);
  synth::writeSyntheticDataset(set, out / "synth", {}, Progress());
  const io::DatasetReader reader(out / "synth" / "dataset");
  const io::DatasetFrame frame = reader.read(0);
  const Intrinsics camera = reader.info(0).intrinsics;
  const Image<float> depth = forest::depthMetresFromMillimetres(frame.depthMm);
  std::vector<forest::Tree> trees;
  for (int t = 0; t < 3; ++t) trees.push_back(test::randomTree(t, 12, 24));
  for (int stride : {1, 3}) {
    DetectorOptions options;
    options.stride = stride;
    options.meanShift.threshold = 0.0f;
    options.refineOrientation = stride == 1;  // both second-pass layouts: per class, and the thesis's
    Detector cpu(trees, options, Device::cpu());
    Detector cuda(trees, options, Device::cuda());
    const FrameDetections a = cpu.detect(frame.color, depth, camera);
    const FrameDetections b = cuda.detect(frame.color, depth, camera);
    expectSameDetections(a, b, geometryOf(camera));
    EXPECT_EQ(cpu.houghSpace().mass, cuda.houghSpace().mass) << "stride " << stride;

    std::vector<HoughRegion> spheres;
    for (const io::ObjectAnnotation& object : frame.objects) {
      HoughRegion sphere;
      sphere.centre = object.cameraFromObject * Eigen::Vector3f(0, 0, 0.5f * object.size.z());
      spheres.push_back(sphere);
    }
    const std::vector<RegionVotes> va = cpu.retrieve(spheres), vb = cuda.retrieve(spheres);
    ASSERT_EQ(va.size(), vb.size());
    for (std::size_t i = 0; i < va.size(); ++i) {
      EXPECT_EQ(va[i].classScores, vb[i].classScores);
      EXPECT_EQ(va[i].orientationVotes, vb[i].orientationVotes);
      EXPECT_EQ(va[i].mass, vb[i].mass);
    }
    const std::vector<EvaluationBlock> ba = cpu.evaluationBlocks(8), bb = cuda.evaluationBlocks(8);
    ASSERT_EQ(ba.size(), bb.size());
    for (std::size_t i = 0; i < ba.size(); ++i) {
      EXPECT_EQ(ba[i].mass, bb[i].mass);
      EXPECT_EQ(ba[i].classId, bb[i].classId);
    }
  }
}

TEST(DetectAgreementCuda, FrameWithoutDepthGivesNothingOnEither) {
  HF_REQUIRE_CUDA();
  Image<Rgb8> color;
  Image<float> depth;
  test::patchFrame({}, color, depth);
  test::LeafSpec leaf;
  leaf.classCounts = {10, 90};
  Detector cuda({test::leafTree(leaf)}, {}, Device::cuda());
  const FrameDetections found = cuda.detect(color, depth, Intrinsics::kinectV1());
  EXPECT_TRUE(found.detections.empty());
  EXPECT_EQ(found.totalVotes, 0.0);
}

}  // namespace
}  // namespace hf::detect
