#pragma once
// The peer detector of issue 6: OpenCV's LINEMOD (cv::linemod, getDefaultLINEMOD:
// ColorGradient + DepthNormal, T = {5, 8}) trained on a HoughFusion dataset folder.
//
// Training: one template per visible object of every training frame, from its pixels in
// the instance mask (addTemplate with the mask), one LINEMOD class per object class.
// Beside each template we keep what LINEMOD does not: where the object's box centre
// projects relative to the template's top-left corner, how far the centre lies behind
// the surface under the template's depth features, and the object's rotation.
//
// Detection: a match at (x, y) puts the template's features at (x + fx, y + fy); the
// centre is the pixel (x, y) + centre offset, back-projected at the test frame's median
// depth under the depth features plus the template's centre-behind-surface distance
// (so the 3D centre follows the test depth, not the training one). Matches become
// detections (class, centre, score = similarity / 100, rotation), strongest first, and a
// greedy 3D non-maximum suppression keeps one per nmsRadius.

#include <opencv2/rgbd/linemod.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "hf/core/Image.h"
#include "hf/core/PixelTypes.h"
#include "hf/core/Progress.h"
#include "hf/io/DatasetFrame.h"

namespace hf::peer {

struct LinemodOptions {
  /// DepthNormal's distance_threshold in millimetres: depth beyond it is ignored.
  /// getDefaultLINEMOD() has 2000; the chairs scenes reach 5 m (the Hough space's range).
  int depthRangeMm = 5000;
  /// Objects with fewer visible mask pixels give no template (LINEMOD needs 63 features).
  int minMaskPixels = 400;
  /// Use every N-th training frame.
  int trainEvery = 1;
  /// At most this many training frames (0: all).
  std::int64_t maxTrainFrames = 0;
  /// LINEMOD's similarity threshold for a match, percent (0..100). Low, so that the
  /// precision-recall sweep sees the weak matches too.
  float matchThreshold = 60.0f;
  /// Detections closer than this (metres) to a stronger one are dropped.
  float nmsRadius = 0.20f;
  /// At most this many detections per frame after suppression.
  int maxDetections = 50;
};

/// What LINEMOD does not remember about a template.
struct TemplateInfo {
  int classId = 0;
  std::int64_t trainFrame = 0;  ///< global frame number in the training set
  int objectId = 0;
  cv::Rect box;                 ///< the template's features' box in the training image
  Eigen::Vector2f centreOffset = Eigen::Vector2f::Zero();  ///< projected centre - box top-left, pixels
  float centreBehindSurface = 0.0f;  ///< centre depth - median depth at the depth features, metres
  Eigen::Quaternionf rotation = Eigen::Quaternionf::Identity();  ///< of T_camera_object
};

/// One detection of the peer, in the camera frame.
struct PeerDetection {
  int classId = 0;
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  ///< metres
  float score = 0.0f;                                ///< LINEMOD similarity / 100, in [0, 1]
  Eigen::Quaternionf rotation = Eigen::Quaternionf::Identity();  ///< the matched template's
};

struct TrainingSummary {
  std::int64_t frames = 0;      ///< training frames read
  std::int64_t objects = 0;     ///< objects (class >= 1) in them
  std::int64_t templates = 0;   ///< templates added
  std::int64_t tooSmall = 0;    ///< objects under minMaskPixels
  std::int64_t failed = 0;      ///< objects LINEMOD found too few features on
  std::map<int, std::int64_t> templatesPerClass;
  double seconds = 0.0;            ///< wall time of train(), reading included
  double extractionSeconds = 0.0;  ///< of that, inside cv::linemod (addTemplate)
  double cpuSeconds = 0.0;         ///< process CPU time of train() (all threads)
};

class LinemodModel {
 public:
  explicit LinemodModel(const LinemodOptions& options = {});

  /// Adds templates from every (trainEvery-th) frame of the dataset at `folder` (a
  /// dataset folder or a folder of them). Throws hf::Error for an unreadable or empty
  /// set and when no template could be made.
  TrainingSummary train(const std::filesystem::path& folder, const Progress& progress = Progress());
  /// Adds the templates of one frame (its objects of class >= 1); returns how many.
  int addFrame(const io::DatasetFrame& frame, const io::DatasetInfo& info, std::int64_t globalFrame,
               TrainingSummary& summary);

  /// Detections in one frame, strongest first, after suppression. A frame of another
  /// size than the templates' is fine (it is padded for LINEMOD's pyramid).
  std::vector<PeerDetection> detect(const Image<Rgb8>& colour, const Image<std::uint16_t>& depth,
                                    const io::DatasetInfo& info) const;

  int templateCount() const;
  const LinemodOptions& options() const { return options_; }
  /// The templates of one class (a copy; empty for a class without templates).
  std::vector<TemplateInfo> templatesOf(int classId) const;

 private:
  LinemodOptions options_;
  cv::Ptr<cv::linemod::Detector> detector_;
  int depthModality_ = -1;  ///< index of DepthNormal among the detector's modalities
  std::map<int, std::vector<TemplateInfo>> templates_;  ///< by class; index = LINEMOD template_id
};

/// Greedy suppression: strongest first, a detection is kept unless a kept one lies
/// within `radius` metres (any class); at most `maxCount` are kept.
std::vector<PeerDetection> suppressNonMaxima(std::vector<PeerDetection> detections, float radius, int maxCount);

}  // namespace hf::peer
