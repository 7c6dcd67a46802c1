// Train a tiny forest on the synthetic `tiny` preset (two chairs in a small room), then
// detect and evaluate with it: the whole of chapters 4, 5 and 7.1 on a few frames.

#include <gtest/gtest.h>

#include <fstream>

#include "TestSupport.h"
#include "TinyWorld.h"
#include "hf/detect/Detector.h"
#include "hf/detect/Evaluation.h"
#include "hf/detect/Overlay.h"
#include "hf/forest/FeatureImages.h"
#include "hf/forest/ForestFile.h"
#include "hf/io/DatasetReader.h"
#include "hf/io/DatasetWriter.h"

namespace hf::detect {
namespace {

using test::TinyWorld;

forest::TrainingParameters tinyParameters() {
  forest::TrainingParameters p;
  p.trees = 2;
  p.maxTrainingSamples = 50;
  p.featureCount = 60;
  p.numThresholds = 10;
  p.samplesPerImage = 1500;
  p.maxDepth = 10;
  p.minSampleCount = 20;
  p.boxRadius = 20;
  p.regionSize = 3;
  p.percentageUsageOfDispersion = 50;
  p.trainAllDepths = true;
  p.randomSeed = 7;
  return p;
}

const TinyWorld& tinyWorld() {
  static const TinyWorld world = test::makeTinyWorld("detect-tiny-world", 4, tinyParameters());
  return world;
}

TEST(EndToEnd, TrainedForestFindsTheObjectsOfItsTrainingFrames) {
  const TinyWorld& world = tinyWorld();
  const io::DatasetReader reader(world.dataset);
  Detector detector(world.trees, {}, Device::cpu());
  int found = 0, classified = 0, objects = 0;
  for (std::int64_t i = 0; i < reader.frameCount(); ++i) {
    const io::DatasetFrame frame = reader.read(i);
    const io::DatasetInfo& info = reader.info(reader.sequenceOf(i));
    const Image<float> depth = forest::depthMetresFromMillimetres(frame.depthMm, info.depthUnitMetres);
    const FrameDetections detections = detector.detect(frame.color, depth, info.intrinsics);
    for (const io::ObjectAnnotation& object : frame.objects) {
      const eval::GroundTruthObject truth = groundTruthOf(object);
      ++objects;
      double nearest = 1e9;
      int nearestClass = -1;
      for (const Detection& d : detections.detections)
        if ((d.centre - truth.centre).norm() < nearest) {
          nearest = (d.centre - truth.centre).norm();
          nearestClass = d.classId;
        }
      if (nearest < 0.06) ++found;
      if (nearestClass == object.classId) ++classified;
    }
  }
  ASSERT_GT(objects, 0);
  // Measured: all 16 within 4.1 cm, all with the right class.
  EXPECT_GE(double(found) / objects, 0.9) << found << " of " << objects << " objects within 6 cm";
  EXPECT_GE(double(classified) / objects, 0.9) << classified << " of " << objects << " objects of the right class";
}

TEST(EndToEnd, FilesRoundTripAndPredictWritesTheThesisFiles) {
  const TinyWorld& world = tinyWorld();
  const auto forestDir = test::freshTempDir("forest");
  forest::writeForest(forestDir, world.trees);
  const std::vector<forest::Tree> loaded = forest::readForest({forestDir});
  ASSERT_EQ(loaded.size(), world.trees.size());

  EvaluationOptions options;
  options.startDepth = 9;
  options.maxDepth = 10;
  options.detector.stride = 2;
  const std::vector<eval::DepthEvaluation> results = evaluateForest(loaded, world.dataset, options, Device::cpu());
  ASSERT_EQ(results.size(), 2u);
  for (const eval::DepthEvaluation& r : results) {
    EXPECT_GT(r.objects, 0);

    // Measured on these (training) frames: AP 1, accuracy 1, orientation error ~18 degrees.
    EXPECT_GT(r.curve.averagePrecision, 0.8) << "depth " << r.depth;
    EXPECT_GT(r.confusion.accuracy(), 0.8) << "depth " << r.depth;
    EXPECT_LT(r.orientation.meanDegrees(), 45.0) << "depth " << r.depth;
    EXPECT_GT(r.detectionsCorrect, r.objects / 2);
    EXPECT_TRUE(std::isfinite(r.orientation.meanDegrees()));
  }
  const auto stats = test::freshTempDir("stats");
  eval::writeEvaluationFiles(stats, results, {});
  std::ifstream performance(stats / "performance.data");
  std::string header, first, second;
  std::getline(performance, header);
  std::getline(performance, first);
  std::getline(performance, second);
  EXPECT_EQ(header, "# Avg_Precision Avg_Accuracy Avg_Orientation_Error(Degrees)");
  EXPECT_EQ(first.rfind("9 ", 0), 0u);
  EXPECT_EQ(second.rfind("10 ", 0), 0u);
}

TEST(EndToEnd, DepthBeyondTheTrainedDepthAndEmptyTestFoldersAreErrors) {
  const TinyWorld& world = tinyWorld();
  EvaluationOptions options;
  options.startDepth = 10;
  options.maxDepth = 11;
  EXPECT_THROW(evaluateForest(world.trees, world.dataset, options, Device::cpu()), Error);
  const auto empty = test::freshTempDir("empty");
  options.maxDepth = 10;
  try {
    evaluateForest(world.trees, empty, options, Device::cpu());
    ADD_FAILURE() << "no error for an empty folder";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is not a dataset folder"), std::string::npos) << e.what();
  }
}

TEST(EndToEnd, GroundTruthWithoutObjectsGivesZerosNotNaN) {
  const TinyWorld& world = tinyWorld();
  const io::DatasetReader reader(world.dataset);
  const auto folder = test::freshTempDir("no-objects");
  {
    io::DatasetWriter writer(folder, reader.info(0));
    for (std::int64_t i = 0; i < 2; ++i) {
      io::DatasetFrame frame = reader.read(i);
      frame.objects.clear();
      frame.mask.fill(0);
      writer.write(std::move(frame));
    }
    writer.close();
  }
  EvaluationOptions options;
  options.startDepth = options.maxDepth = 10;
  const std::vector<eval::DepthEvaluation> results = evaluateForest(world.trees, folder, options, Device::cpu());
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].objects, 0);
  EXPECT_EQ(results[0].frames, 2);
  EXPECT_EQ(results[0].curve.averagePrecision, 0.0);
  EXPECT_EQ(results[0].confusion.accuracy(), 0.0);
  EXPECT_EQ(results[0].orientation.meanDegrees(), 0.0);
  EXPECT_GT(results[0].detections, 0);  // the chairs are still there, now as mistakes
  EXPECT_EQ(eval::formatPerformanceData(results), "# Avg_Precision Avg_Accuracy Avg_Orientation_Error(Degrees)\n"
                                                  "10 0.0000 0.0000 0.00\n");
}

TEST(EndToEnd, ClassBoxSizesComeFromTheAnnotations) {
  const std::map<int, Eigen::Vector3f> sizes = classBoxSizesFromDataset(tinyWorld().dataset);
  ASSERT_FALSE(sizes.empty());
  for (const auto& [c, size] : sizes) {
    EXPECT_GE(c, 1);
    EXPECT_GT(size.minCoeff(), 0.05f);
  }
}

TEST(EndToEnd, OverlayDrawsTheBoxOfADetection) {
  Image<Rgb8> colour(160, 120, Rgb8{0, 0, 0});
  Detection d;
  d.classId = 1;
  d.centre = {0.0f, 0.0f, 2.0f};
  d.size = {0.5f, 0.5f, 0.5f};
  const Intrinsics camera = Intrinsics::kinectV1().resized(160, 120);
  const Image<Rgb8> overlay = renderDetectionOverlay(colour, {d}, camera);
  long coloured = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) coloured += overlay(x, y) == classColour(1);
  EXPECT_GT(coloured, 100);
  EXPECT_EQ(boxCorners(d).size(), 8u);
  EXPECT_NEAR(boxCorners(d)[7].x(), 0.25f, 1e-6f);
}

}  // namespace
}  // namespace hf::detect
