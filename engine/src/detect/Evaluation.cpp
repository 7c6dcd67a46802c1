#include "hf/detect/Evaluation.h"

#include <chrono>
#include <set>
#include <string>

#include "hf/core/Error.h"
#include "hf/eval/OrientationError.h"
#include "hf/forest/FeatureImages.h"
#include "hf/io/DatasetReader.h"

namespace hf::detect {

eval::GroundTruthObject groundTruthOf(const io::ObjectAnnotation& object) {
  eval::GroundTruthObject truth;
  truth.id = object.id;
  truth.classId = object.classId;
  truth.centre = object.cameraFromObject * Eigen::Vector3f(0.0f, 0.0f, 0.5f * object.size.z());
  truth.orientation = Eigen::Quaternionf(object.cameraFromObject.linear()).normalized();
  truth.size = object.size;
  return truth;
}

std::vector<eval::DepthEvaluation> evaluateForest(const std::vector<forest::Tree>& trees,
                                                  const std::filesystem::path& testFolder,
                                                  const EvaluationOptions& options, const Device& device,
                                                  const Progress& progress) {
  HF_REQUIRE(options.startDepth >= 1 && options.maxDepth >= options.startDepth,
             "evaluation: depths must satisfy 1 <= START <= MAX, got " + std::to_string(options.startDepth) + " and " +
                 std::to_string(options.maxDepth));
  HF_REQUIRE(io::DatasetReader::isDataset(testFolder),
             "evaluation: " + testFolder.string() +
                 " is not a dataset folder (camera.json and frame-*.json, or folders of them)");
  const io::DatasetReader reader(testFolder);
  std::int64_t frames = reader.frameCount();
  if (options.maxFrames > 0) frames = std::min(frames, options.maxFrames);
  HF_REQUIRE(frames > 0, "evaluation: the test set " + testFolder.string() + " has no frames");

  // One detector for every depth (the trees are copied to the device once); every
  // depth is checked before the long work starts.
  DetectorOptions detectorOptions = options.detector;
  detectorOptions.depth = options.startDepth;
  Detector detector(trees, detectorOptions, device);
  for (int depth = options.startDepth; depth <= options.maxDepth; ++depth) {
    detectorOptions.depth = depth;
    detector.checkOptions(detectorOptions);
  }

  std::vector<eval::DepthEvaluation> results;
  const int depthCount = options.maxDepth - options.startDepth + 1;
  for (int depth = options.startDepth; depth <= options.maxDepth; ++depth) {
    const int k = depth - options.startDepth;
    const Progress part = progress.portion(double(k) / depthCount, double(k + 1) / depthCount,
                                           "depth " + std::to_string(depth));
    detectorOptions.depth = depth;
    detector.setOptions(detectorOptions);

    std::vector<eval::FrameCandidates> candidates(static_cast<std::size_t>(frames));
    eval::DepthEvaluation result;
    result.depth = depth;
    result.frames = frames;
    std::set<int> classes;
    double seconds = 0.0;
    eval::MatchOptions agnostic;
    agnostic.radius = options.radius;
    for (std::int64_t i = 0; i < frames; ++i) {
      part.throwIfCancelled();
      const io::DatasetFrame frame = reader.read(i);
      const io::DatasetInfo& info = reader.info(reader.sequenceOf(i));
      const Image<float> depthMetres = forest::depthMetresFromMillimetres(frame.depthMm, info.depthUnitMetres);
      std::vector<eval::GroundTruthObject> truth;
      for (const io::ObjectAnnotation& object : frame.objects) {
        if (object.classId <= 0) continue;
        truth.push_back(groundTruthOf(object));
        classes.insert(object.classId);
      }
      const auto start = std::chrono::steady_clock::now();
      const FrameDetections found = detector.detect(frame.color, depthMetres, info.intrinsics);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

      // Mean-shift detections, class-agnostic.
      std::vector<eval::ScoredPrediction> detections;
      for (const Detection& d : found.detections) detections.push_back({d.classId, d.centre, d.score});
      const eval::FrameMatch match = eval::matchPredictions(detections, truth, agnostic);
      result.detections += long(detections.size());
      result.detectionsCorrect += match.correct;

      // Evaluation grid for the precision-recall curve.
      eval::FrameCandidates& frameCandidates = candidates[std::size_t(i)];
      for (const EvaluationBlock& block : detector.evaluationBlocks(options.blockSize))
        frameCandidates.predictions.push_back({block.classId, block.centre, block.mass});

      // Class and orientation votes inside each object's sphere.
      std::vector<HoughRegion> spheres;
      for (const eval::GroundTruthObject& t : truth) {
        HoughRegion sphere;
        sphere.kind = HoughRegion::Kind::Sphere;
        sphere.centre = t.centre;
        sphere.radius = options.radius;
        spheres.push_back(sphere);
      }
      const std::vector<RegionVotes> votes = detector.retrieve(spheres);
      for (std::size_t t = 0; t < truth.size(); ++t) {
        result.confusion.add(truth[t].classId, votes[t].classId);
        if (votes[t].hasOrientation)
          result.orientation.add(eval::orientationErrorRadians(truth[t].orientation, votes[t].orientation));
      }
      result.objects += long(truth.size());
      frameCandidates.truth = std::move(truth);
      part.update(double(i + 1) / double(frames));
    }
    eval::setPrecisionRecall(result, candidates, agnostic, classes.size() > 1);
    result.secondsPerFrame = seconds / double(frames);
    results.push_back(std::move(result));
  }
  progress.finish();
  return results;
}

}  // namespace hf::detect
