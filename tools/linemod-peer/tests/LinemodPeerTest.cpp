// hf-linemod-peer: the image conversions, the suppression, the scoring through the
// engine's evaluation, and LINEMOD trained and tested on a small synthetic set.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "LinemodModel.h"
#include "OpenCvFrames.h"
#include "PeerEvaluation.h"
#include "PeerReport.h"
#include "TestSupport.h"
#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/DatasetReader.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::peer {
namespace {

eval::GroundTruthObject object(int classId, float x, float y, float z) {
  eval::GroundTruthObject t;
  t.id = classId;
  t.classId = classId;
  t.centre = Eigen::Vector3f(x, y, z);
  return t;
}

PeerDetection detection(int classId, float x, float y, float z, float score) {
  PeerDetection d;
  d.classId = classId;
  d.centre = Eigen::Vector3f(x, y, z);
  d.score = score;
  return d;
}

TEST(OpenCvFrames, ColourBecomesBgrAndMasksSelectOneObject) {
  Image<Rgb8> colour(3, 2);
  colour(2, 1) = Rgb8{10, 20, 30};
  const cv::Mat bgr = bgrMat(colour);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  EXPECT_EQ(bgr.at<cv::Vec3b>(1, 2), cv::Vec3b(30, 20, 10));

  Image<std::uint16_t> mask(3, 2);
  mask(0, 0) = 1;
  mask(1, 0) = 2;
  const cv::Mat two = objectMaskMat(mask, 2);
  EXPECT_EQ(two.at<std::uint8_t>(0, 1), 255);
  EXPECT_EQ(two.at<std::uint8_t>(0, 0), 0);
  EXPECT_EQ(cv::countNonZero(two), 1);
}

TEST(OpenCvFrames, DepthInOtherUnitsIsConvertedToMillimetres) {
  Image<std::uint16_t> depth(2, 1);
  depth(0, 0) = 5000;  // TUM: 1/5000 m
  depth(1, 0) = 0;
  const cv::Mat mm = depthMillimetresMat(depth, 0.0002);
  EXPECT_EQ(mm.at<std::uint16_t>(0, 0), 1000);
  EXPECT_EQ(mm.at<std::uint16_t>(0, 1), 0);
  EXPECT_EQ(depthMillimetresMat(depth, 0.001).at<std::uint16_t>(0, 0), 5000);
}

TEST(Suppression, KeepsTheStrongestOfNeighboursAndCapsTheCount) {
  const std::vector<PeerDetection> kept = suppressNonMaxima(
      {detection(1, 0, 0, 2, 0.7f), detection(2, 0.05f, 0, 2, 0.9f), detection(1, 1, 0, 2, 0.8f),
       detection(1, 2, 0, 2, 0.6f)},
      0.2f, 2);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].classId, 2);  // 0.9 beat the 0.7 five centimetres away
  EXPECT_FLOAT_EQ(kept[1].score, 0.8f);
}

TEST(PeerScoring, PerfectDetectionsGiveApOneAndRightClasses) {
  PeerFrame frame;
  frame.truth = {object(1, 0, 0, 2), object(2, 1, 0, 3)};
  frame.detections = {detection(1, 0.05f, 0, 2, 0.9f), detection(2, 1, 0.1f, 3, 0.8f)};
  frame.seconds = 0.5;
  const eval::DepthEvaluation r = scorePeerFrames({frame});
  EXPECT_TRUE(r.classAware);
  EXPECT_NEAR(r.averagePrecisionClassAware, 1.0, 1e-9);
  EXPECT_NEAR(r.confusion.accuracy(), 1.0, 1e-9);
  EXPECT_EQ(r.detectionsCorrect, 2);
  EXPECT_NEAR(r.secondsPerFrame, 0.5, 1e-12);
}

TEST(PeerScoring, WrongClassCountsOnlyClassAwareAndFarDetectionsNever) {
  PeerFrame frame;
  frame.truth = {object(1, 0, 0, 2), object(2, 1, 0, 3)};
  // The first object is found with the wrong class; the second is missed by 50 cm.
  frame.detections = {detection(2, 0, 0, 2, 0.9f), detection(2, 1.5f, 0, 3, 0.8f)};
  const eval::DepthEvaluation r = scorePeerFrames({frame});
  EXPECT_GT(r.averagePrecisionClassAgnostic, 0.3);
  EXPECT_LT(r.averagePrecisionClassAgnostic, 0.9);
  EXPECT_NEAR(r.averagePrecisionClassAware, 0.0, 1e-9);
  EXPECT_EQ(r.confusion.count(1, 2), 1);
  EXPECT_EQ(r.confusion.count(2, 0), 1);  // nothing inside its sphere
}

TEST(PeerScoring, NoFramesGiveZerosNotNaN) {
  const eval::DepthEvaluation r = scorePeerFrames({});
  EXPECT_EQ(r.averagePrecisionClassAgnostic, 0.0);
  EXPECT_EQ(r.secondsPerFrame, 0.0);
  EXPECT_EQ(r.confusion.accuracy(), 0.0);
}

TEST(PeerScoring, FirstSequencesKeepsOnlyThose) {
  std::vector<PeerFrame> frames(4);
  for (int i = 0; i < 4; ++i) frames[std::size_t(i)].sequence = i;
  EXPECT_EQ(firstSequences(frames, 2).size(), 2u);
}

TEST(LinemodModel, RefusesAFolderThatIsNotADataset) {
  LinemodModel model;
  const std::filesystem::path folder = test::freshTempDir("empty");
  try {
    model.train(folder);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(folder.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a dataset folder"), std::string::npos) << e.what();
  }
}

TEST(LinemodModel, RefusesBadOptions) {
  LinemodOptions options;
  options.matchThreshold = 120.0f;
  EXPECT_THROW(LinemodModel{options}, Error);
}

/// The tiny synthetic preset at 320 x 240: two sequences of three frames, two chairs.
const std::filesystem::path& tinyDataset() {
  static const std::filesystem::path dataset = [] {
    const std::filesystem::path out = test::processTempDir("linemod-tiny");
    std::filesystem::remove_all(out);
    synth::PresetOptions preset;
    preset.width = 320;
    preset.height = 240;
    synth::SynthOutputOptions output;
    output.writerThreads = 1;
    synth::writeSyntheticDataset(synth::makePreset("tiny", preset), out, output, Progress());
    return out / "dataset";
  }();
  return dataset;
}

TEST(LinemodModel, TemplatesRememberWhereTheCentreIs) {
  LinemodModel model;
  const TrainingSummary summary = model.train(tinyDataset());
  ASSERT_GT(summary.templates, 0);
  EXPECT_EQ(summary.templates, model.templateCount());
  EXPECT_EQ(summary.templates + summary.tooSmall + summary.failed, summary.objects);
  EXPECT_LE(summary.extractionSeconds, summary.seconds);
  for (const auto& [classId, count] : summary.templatesPerClass) {
    for (const TemplateInfo& t : model.templatesOf(classId)) {
      EXPECT_EQ(t.classId, classId);
      // The box centre lies within a chair's size of its visible surface (in front of
      // it, too, when the backrest is what the camera sees most of), and projects near
      // the template's features.
      EXPECT_LT(std::abs(t.centreBehindSurface), 0.6f);
      ASSERT_GT(t.box.area(), 0);
      EXPECT_GT(t.centreOffset.x(), -0.5f * float(t.box.width));
      EXPECT_LT(t.centreOffset.x(), 1.5f * float(t.box.width));
      EXPECT_GT(t.centreOffset.y(), -0.5f * float(t.box.height));
      EXPECT_LT(t.centreOffset.y(), 1.5f * float(t.box.height));
    }
  }
}

TEST(LinemodModel, FindsTheObjectsOfItsOwnTrainingFrames) {
  LinemodModel model;
  model.train(tinyDataset());
  const std::vector<PeerFrame> frames = detectTestSet(model, tinyDataset());
  const io::DatasetReader reader(tinyDataset());
  ASSERT_EQ(std::int64_t(frames.size()), reader.frameCount());
  int objects = 0, found = 0;
  for (const PeerFrame& f : frames) {
    for (const eval::GroundTruthObject& t : f.truth) {
      ++objects;
      for (const PeerDetection& d : f.detections)
        if (d.classId == t.classId && (d.centre - t.centre).norm() < 0.10f) {
          ++found;
          break;
        }
    }
  }
  ASSERT_GT(objects, 0);
  // Every template matches its own frame exactly; objects too small for a template may
  // still be missed.
  EXPECT_GE(found, objects * 3 / 4) << found << " of " << objects;
  const eval::DepthEvaluation r = scorePeerFrames(frames);
  EXPECT_GT(r.averagePrecisionClassAware, 0.6);
  EXPECT_TRUE(std::isfinite(r.orientation.meanDegrees()));
}

TEST(PeerReport, WritesTheReportAndThePredictFiles) {
  PeerReport report;
  report.trainingFolder = "train";
  report.testFolder = "test";
  report.training.templates = 7;
  report.training.templatesPerClass[1] = 7;
  report.training.seconds = 1.5;
  PeerFrame frame;
  frame.truth = {object(1, 0, 0, 2)};
  frame.detections = {detection(1, 0, 0, 2, 0.9f)};
  report.single = scorePeerFrames({frame});
  report.multi = report.single;
  const std::filesystem::path out = test::freshTempDir("report");
  writePeerReport(out, report);
  const std::string json = io::readFileText(out / "report.json");
  EXPECT_NE(json.find("\"tool\":\"hf-linemod-peer\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"templates\":7"), std::string::npos) << json;
  EXPECT_NE(json.find("\"single_class\":{\"sequences\":2"), std::string::npos) << json;
  for (const char* name : {"performance.data", "precision_recall.data", "confusion_matrix.data", "report.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out / "single" / name)) << name;
    EXPECT_TRUE(std::filesystem::exists(out / "multi" / name)) << name;
  }
}

}  // namespace
}  // namespace hf::peer
