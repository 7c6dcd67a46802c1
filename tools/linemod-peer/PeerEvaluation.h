#pragma once
// Scores the peer's detections with the engine's evaluation (hf::eval), the protocol of
// `hf predict` (§7.1, docs/detect.md): the detections are the scored predictions of the
// precision-recall sweep (threshold raised in 0.2% steps on the score, a prediction
// correct within 30 cm of an object not yet taken, class-aware when the frames hold
// several classes), AP = the area under that curve. Where the forest reads the class
// and orientation votes inside each object's sphere, the peer's answer for an object is
// its strongest detection inside the sphere (class 0 and no orientation when none).

#include <cstdint>
#include <filesystem>
#include <vector>

#include "LinemodModel.h"
#include "hf/core/Progress.h"
#include "hf/eval/Matching.h"
#include "hf/eval/Report.h"

namespace hf::peer {

/// One test frame: its ground truth, the peer's detections and the time they took.
struct PeerFrame {
  int sequence = 0;  ///< index of its sequence in the test set (sorted folder order)
  std::vector<eval::GroundTruthObject> truth;
  std::vector<PeerDetection> detections;
  double seconds = 0.0;     ///< detection wall time (colour/depth conversion, matching, 3D centres)
  double cpuSeconds = 0.0;  ///< the same in process CPU time (all threads)
};

/// Detects every frame (the first `maxFrames`; 0: all) of the test set at `folder`,
/// timing each detection; reading a frame is not timed. Throws hf::Error for an
/// unreadable or empty test set.
std::vector<PeerFrame> detectTestSet(const LinemodModel& model, const std::filesystem::path& folder,
                                     std::int64_t maxFrames = 0, const Progress& progress = Progress());

/// The evaluation of `frames` as one DepthEvaluation (its depth is 0: LINEMOD has no
/// tree depth). Never NaN: no frames or no objects give zeros.
eval::DepthEvaluation scorePeerFrames(const std::vector<PeerFrame>& frames, float radius = 0.30f);

/// The frames whose sequence index is below `sequences` (e.g. 2: the thesis's
/// single-class test on the first two sequences).
std::vector<PeerFrame> firstSequences(const std::vector<PeerFrame>& frames, int sequences);

}  // namespace hf::peer
