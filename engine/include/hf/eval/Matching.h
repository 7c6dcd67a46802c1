#pragma once
// Matching predictions to ground truth as the thesis scores them (§7.1): a prediction is
// correct when its centre lies within a sphere (30 cm) of a ground-truth centre that no
// stronger prediction has taken, and, when class-aware, has that object's class. Each
// object is detected once: a later prediction that lies only in spheres of objects
// already taken is ignored, counting neither as correct nor as a mistake.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace hf::eval {

/// One annotated object of a test frame, in the camera frame.
struct GroundTruthObject {
  int id = 0;       ///< instance id (mask value)
  int classId = 0;  ///< >= 1
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  ///< box centre, camera frame, metres
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();  ///< rotation of T_camera_object
  Eigen::Vector3f size = Eigen::Vector3f::Zero();    ///< full box edge lengths, metres
};

/// A scored guess of an object centre (a detection or a cell of the evaluation grid).
struct ScoredPrediction {
  int classId = 0;  ///< predicted class; ignored when matching is class-agnostic
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  ///< camera frame, metres
  float score = 0.0f;  ///< normalised vote mass, larger is stronger
};

struct MatchOptions {
  float radius = 0.30f;     ///< detection sphere radius, metres
  bool classAware = false;  ///< a prediction must also have the object's class
};

enum class MatchOutcome { Correct, Mistake, Ignored };

struct FrameMatch {
  /// Per prediction, in the order given: the outcome, and for Correct the index of the
  /// ground-truth object it took (else -1).
  std::vector<MatchOutcome> outcomes;
  std::vector<int> truthIndex;
  int correct = 0;
  int mistakes = 0;
  int ignored = 0;
};

/// Matches `predictions` of one frame to its `truth`, strongest first (ties keep the given
/// order); a prediction takes the nearest unmatched eligible object within the radius.
FrameMatch matchPredictions(const std::vector<ScoredPrediction>& predictions,
                            const std::vector<GroundTruthObject>& truth, const MatchOptions& options = {});

}  // namespace hf::eval
