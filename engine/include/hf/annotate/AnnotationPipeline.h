#pragma once
// The annotation pipeline (thesis chapter 3): frames from a source are tracked and
// fused (KinectFusion), the model is raycast from each frame's pose, the boxes give
// each object's pose T_camera_object (§3.4) and pixel mask (§3.5), and the frame goes
// to a dataset folder. Writing is asynchronous on the writer's threads behind a
// bounded queue (back-pressure: the pipeline waits, frames are never dropped).
//
//   Annotator     one frame at a time, no I/O (session::AnnotationSession drives it)
//   FrameSink     where annotated frames go; DatasetSink writes a dataset folder
//   session::annotateSource (hf/session/AnnotateSource.h) runs the whole loop over a
//                 source with progress, cancel and clicks: an AnnotationSession stepped
//                 to the end (hf annotate)
//
// Frames where tracking is lost are not written (their pose would be wrong); frames
// before any box exists are not written. Objects whose visible fraction is below the
// minimum are left out of the frame's JSON and their pixels out of its mask.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "hf/annotate/AnnotationProject.h"
#include "hf/annotate/Mask.h"
#include "hf/core/Device.h"
#include "hf/core/Progress.h"
#include "hf/core/Timing.h"
#include "hf/fusion/FusionOptions.h"
#include "hf/fusion/KinectFusion.h"
#include "hf/fusion/RaycastImages.h"
#include "hf/fusion/TrackingResult.h"
#include "hf/io/DatasetFrame.h"
#include "hf/io/DatasetWriter.h"
#include "hf/io/Frame.h"
#include "hf/io/FrameSource.h"
#include "hf/io/TumTrajectory.h"

namespace hf::annotate {

struct AnnotatorOptions {
  fusion::FusionOptions fusion;      ///< volume, tracking (volume size and voxels: thesis -ms, -vs)
  /// With ground-truth poses, where fusion.truncation is 0 (its default of 4 voxels): the
  /// truncation distance in voxels (at least 1 cm). The projective TSDF fattens
  /// silhouettes by up to the band, so masks want a narrow one (docs/annotate.md,
  /// "Measured": 2 voxels beat 1.5, 2.5 and 3); tracking keeps fusion's default, which its
  /// ICP was tuned with.
  float truncationVoxels = 2.0f;
  /// With ground-truth poses, where fusion.truncation is 0: the least truncation distance,
  /// metres. annotatorOptionsFor raises it to twice the sensor's depth noise at the
  /// objects' distance (kinectDepthSigma): a band narrower than the noise leaves far
  /// surfaces thin and ragged (docs/annotate.md, "Measured": 1.6 cm best at 2.3 m).
  float minTruncation = 0.01f;
  bool useGroundTruthPoses = false;  ///< integrate at the frame's ground-truth pose instead of tracking
  MaskOptions mask;
  float minVisibleFraction = 0.1f;   ///< objects seen less are left out of a frame
  /// Parts of fusion's model view copied into AnnotatedFrame::model each frame. The masks
  /// need the depth (always copied); a GUI preview may add the vertices or normals, at a
  /// cost of 3.7 MB a part per 640x480 frame from a GPU.
  fusion::ModelViewPart modelParts = fusion::ModelViewPart::Depth;
};

/// One annotated frame, as a plain value.
struct AnnotatedFrame {
  std::int64_t sourceIndex = 0;
  fusion::TrackingResult tracking;
  Pose worldFromCamera = Pose::Identity();  ///< the pose annotated with (tracked or ground truth)
  /// The model seen from that pose: fusion's end-of-frame raycast (its model view), with
  /// the parts of AnnotatorOptions::modelParts (depth at least); empty when not integrated.
  fusion::RaycastImages model;
  MaskResult mask;                          ///< mask (objects left out cleared) and visibility of every box
  std::vector<io::ObjectAnnotation> objects;  ///< the objects written for this frame
  /// True when the frame has a trustworthy pose and at least one box.
  bool annotated = false;
};

/// Fusion + masks for one sequence, frame by frame (no I/O, no threads of its own).
class Annotator {
 public:
  /// The volume goes where options.fusion says; throws hf::Error for bad options or a
  /// volume that does not fit on the device.
  Annotator(const Intrinsics& intrinsics, const AnnotatorOptions& options, const Device& device);
  ~Annotator();
  Annotator(const Annotator&) = delete;
  Annotator& operator=(const Annotator&) = delete;

  /// Tracks (or places at its ground truth) and integrates the frame, takes the model seen
  /// from its pose (fusion's model view: the one raycast of the frame) and annotates
  /// `boxes` (world frame). Throws hf::Error for a frame of the wrong size, or without
  /// ground truth when ground-truth poses are asked for.
  AnnotatedFrame process(const io::Frame& frame, const std::vector<WorldBox>& boxes);
  /// The first half of process(): tracking, integration and the model view, no boxes.
  AnnotatedFrame track(const io::Frame& frame);
  /// The second half: masks and objects of `boxes` for a tracked frame (again after an
  /// edit of the boxes, without tracking again). `liveDepth` is the frame's depth.
  void annotate(AnnotatedFrame& frame, const Image<float>& liveDepth, const std::vector<WorldBox>& boxes);

  /// The reconstruction (for renders from other viewpoints, meshes, reset).
  fusion::KinectFusion& fusion();
  const fusion::KinectFusion& fusion() const;
  const AnnotatorOptions& options() const { return options_; }
  /// Stage times: "fusion" (track, integrate and raycast), "model" (the model view's copy
  /// to the host), "mask".
  const StageTimings& timings() const { return timings_; }

 private:
  Intrinsics intrinsics_;
  AnnotatorOptions options_;
  std::unique_ptr<fusion::KinectFusion> fusion_;
  MaskRenderer masks_;
  StageTimings timings_;
};

/// Where annotated frames go.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// Queues a frame seen from T_world_camera; blocks while the queue is full. Returns
  /// the index its files get. Throws hf::Error when writing has failed.
  virtual std::int64_t write(io::DatasetFrame frame, const Pose& worldFromCamera) = 0;
  /// Waits until every queued frame is written; throws the first error.
  virtual void close() = 0;
  /// Frames completely written so far.
  virtual std::int64_t framesWritten() const = 0;
  /// Frames accepted by write() and not yet completely written (safe from any thread).
  virtual std::int64_t framesQueued() const = 0;
  /// Where frames go, for messages.
  virtual std::string location() const = 0;
};

/// A dataset folder (io::DatasetWriter), plus camera-poses.txt (T_world_camera per
/// frame index, TUM layout) written on close, so BOP export can give camera poses; only
/// frames completely on disk get a line (after a failed write, the frames lost have none).
class DatasetSink : public FrameSink {
 public:
  /// Refuses a folder holding another dataset unless options.append (io::DatasetWriter).
  DatasetSink(const std::filesystem::path& folder, const io::DatasetInfo& info, const io::DatasetWriter::Options& options);
  ~DatasetSink() override;
  std::int64_t write(io::DatasetFrame frame, const Pose& worldFromCamera) override;
  void close() override;
  std::int64_t framesWritten() const override { return writer_.framesWritten(); }
  std::int64_t framesQueued() const override { return writer_.queued(); }
  std::string location() const override { return writer_.folder().string(); }

 private:
  void writePoses();
  io::DatasetWriter writer_;
  io::TumTrajectory poses_;
  bool closed_ = false;
};

/// A box to place with one click when the pipeline reaches `frame` ("u,v@frame").
struct ClickRequest {
  int u = 0, v = 0;             ///< pixel of the model render from the frame's pose
  std::int64_t frame = 0;       ///< source frame index
  int id = 0;                   ///< 0: the next free id
  int classId = 1;
  Eigen::Vector3f size = Eigen::Vector3f(0.5f, 0.5f, 0.9f);  ///< metres
  bool fitSize = false;  ///< fit the box to the clicked object (Placement.h) instead of `size`
};

/// Parses a click as "u,v" (frame 0) or "u,v@frame" (pixels, a source frame index), e.g.
/// "320,240@15"; the other fields keep their defaults. Throws hf::Error quoting the text
/// when it is neither or has a negative number.
ClickRequest parseClick(std::string_view text);

struct AnnotationRun {
  std::int64_t maxFrames = 0;  ///< source frames to read at most; 0: all (a live source needs a limit)
  std::vector<ClickRequest> clicks;
  /// Called on the pipeline's thread after each processed frame (e.g. a GUI's preview).
  std::function<void(const AnnotatedFrame&)> onFrame;
};

struct AnnotationSummary {
  std::int64_t framesRead = 0;       ///< source frames looked at (after --every)
  std::int64_t framesWritten = 0;
  std::int64_t framesLost = 0;       ///< tracking lost: not written
  std::int64_t objectsWritten = 0;   ///< object entries over all written frames
  double seconds = 0.0;
  std::vector<StageTiming> stages;   ///< "read", "fusion", "model", "mask", "queue", "close"
  /// Frames read per second of the run (including waiting for the writer).
  double framesPerSecond() const { return seconds > 0.0 ? double(framesRead) / seconds : 0.0; }
};

/// Axial depth noise (standard deviation, metres) of a Kinect-type sensor at depth z
/// metres (Nguyen, Izadi, Lovell 2012: 0.0012 + 0.0019 (z - 0.4)^2).
float kinectDepthSigma(float z);

/// Margin (metres) around the boxes' bounds of a volume fitted to them.
inline constexpr float kFittedVolumeMargin = 0.15f;

/// The fusion and mask settings of a project (the world of a source with ground truth is
/// its ground truth's, so the first pose is the first ground-truth pose). Unless the
/// project gives a volume pose, the volume is centred on the boxes' world-axis bounds;
/// with ground-truth poses and `fitToBoxes` its edge shrinks to those bounds plus
/// kFittedVolumeMargin a side (at most the project's size, same voxel count: smaller
/// voxels at the objects) and the truncation's floor rises to twice kinectDepthSigma at
/// the first camera's distance to the nearest box. Tracking keeps the project's volume
/// (its ICP needs the scene around the objects), as does a run that places boxes by
/// clicks (they may lie outside the boxes known at the start).
AnnotatorOptions annotatorOptionsFor(const AnnotationProject& project, const std::optional<Pose>& firstGroundTruthPose,
                                     bool fitToBoxes = true);

}  // namespace hf::annotate
