#include "PeerEvaluation.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <set>
#include <string>

#include "hf/core/Error.h"
#include "hf/detect/Evaluation.h"
#include "hf/eval/OrientationError.h"
#include "hf/eval/PrecisionRecall.h"
#include "hf/eval/Report.h"
#include "hf/io/DatasetReader.h"

namespace hf::peer {

std::vector<PeerFrame> detectTestSet(const LinemodModel& model, const std::filesystem::path& folder,
                                     std::int64_t maxFrames, const Progress& progress) {
  HF_REQUIRE(io::DatasetReader::isDataset(folder),
             "linemod peer: " + folder.string() +
                 " is not a dataset folder (camera.json and frame-*.json, or folders of them)");
  const io::DatasetReader reader(folder);
  std::int64_t frames = reader.frameCount();
  if (maxFrames > 0) frames = std::min(frames, maxFrames);
  HF_REQUIRE(frames > 0, "linemod peer: the test set " + folder.string() + " has no frames");
  std::vector<PeerFrame> out(static_cast<std::size_t>(frames));
  for (std::int64_t i = 0; i < frames; ++i) {
    progress.throwIfCancelled();
    const io::DatasetFrame frame = reader.read(i);
    PeerFrame& f = out[std::size_t(i)];
    f.sequence = reader.sequenceOf(i);
    for (const io::ObjectAnnotation& object : frame.objects)
      if (object.classId > 0) f.truth.push_back(detect::groundTruthOf(object));
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpuStart = std::clock();
    f.detections = model.detect(frame.color, frame.depthMm, reader.info(f.sequence));
    f.cpuSeconds = double(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.update(double(i + 1) / double(frames));
  }
  progress.finish();
  return out;
}

eval::DepthEvaluation scorePeerFrames(const std::vector<PeerFrame>& frames, float radius) {
  eval::DepthEvaluation result;
  result.depth = 0;
  result.frames = long(frames.size());
  eval::MatchOptions agnostic;
  agnostic.radius = radius;
  std::vector<eval::FrameCandidates> candidates;
  candidates.reserve(frames.size());
  std::set<int> classes;
  double seconds = 0.0;
  for (const PeerFrame& frame : frames) {
    eval::FrameCandidates c;
    c.truth = frame.truth;
    for (const PeerDetection& d : frame.detections) c.predictions.push_back({d.classId, d.centre, d.score});
    const eval::FrameMatch match = eval::matchPredictions(c.predictions, c.truth, agnostic);
    result.detections += long(c.predictions.size());
    result.detectionsCorrect += match.correct;
    for (const eval::GroundTruthObject& t : frame.truth) {
      classes.insert(t.classId);
      // The strongest detection inside the object's sphere answers for it.
      const PeerDetection* best = nullptr;
      for (const PeerDetection& d : frame.detections)
        if ((d.centre - t.centre).norm() <= radius && (!best || d.score > best->score)) best = &d;
      result.confusion.add(t.classId, best ? best->classId : 0);
      if (best) result.orientation.add(eval::orientationErrorRadians(t.orientation, best->rotation));
    }
    result.objects += long(frame.truth.size());
    seconds += frame.seconds;
    candidates.push_back(std::move(c));
  }
  eval::setPrecisionRecall(result, candidates, agnostic, classes.size() > 1);
  result.secondsPerFrame = frames.empty() ? 0.0 : seconds / double(frames.size());
  return result;
}

std::vector<PeerFrame> firstSequences(const std::vector<PeerFrame>& frames, int sequences) {
  std::vector<PeerFrame> out;
  for (const PeerFrame& f : frames)
    if (f.sequence < sequences) out.push_back(f);
  return out;
}

}  // namespace hf::peer
