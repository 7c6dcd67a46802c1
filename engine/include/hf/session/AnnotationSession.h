#pragma once
// AnnotationSession: the annotation tool of the thesis (chapter 3, Appendix A) as an
// engine object that a window and `hf annotate` both drive. It owns the source, the
// reconstruction (fusion), the mask renderer, the project (boxes and their edits) and,
// while writing, the dataset writer. Frames are processed one step() at a time; between
// steps the caller may add, move, resize, delete or click-place boxes, seek, reset, ask
// for a render from any viewpoint or a mesh, and start or stop writing.
//
//   session::AnnotationSession s(session::openSource(project.source), project, device);
//   s.startWriting("out/train-0", {});
//   while (auto snapshot = s.step()) {
//     if (snapshot->frameIndex == 20) s.setBox(myBox);   // holds from frame 20 on
//   }
//   s.stopWriting();
//
// Threading: thread-confined. Every method is called from one thread (a GUI's engine
// worker, or the CLI's main thread); only cancelling a Progress passed to a method and
// FrameSource::interrupt() on the source may come from elsewhere. Results are plain
// values (AnnotationSnapshot), safe to hand to another thread.
//
// Box edits hold from the frame they are made at (the current frame: the last one
// step() returned) on, as in the thesis's tool, or from an earlier frame (setBoxFrom);
// the edit re-annotates the current frame and returns its new snapshot. Frames already
// written keep the boxes they were written with until rewrite() writes them again.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hf/annotate/AnnotationPipeline.h"
#include "hf/annotate/AnnotationProject.h"
#include "hf/annotate/BoxesFile.h"
#include "hf/annotate/Mask.h"
#include "hf/annotate/Placement.h"
#include "hf/annotate/Refine.h"
#include "hf/core/Device.h"
#include "hf/core/Image.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/PixelTypes.h"
#include "hf/core/Pose.h"
#include "hf/core/Progress.h"
#include "hf/core/Timing.h"
#include "hf/fusion/RaycastImages.h"
#include "hf/fusion/SurfaceMesh.h"
#include "hf/fusion/TrackingResult.h"
#include "hf/io/DatasetWriter.h"
#include "hf/io/FrameSource.h"

namespace hf::session {

/// The writer's state, for a status bar.
struct WriterStatus {
  bool active = false;            ///< between startWriting() and stopWriting()
  std::filesystem::path folder;   ///< the dataset folder written to
  std::int64_t queued = 0;        ///< frames handed to the writer and not yet on disk
  std::int64_t written = 0;       ///< frames completely on disk
};

/// One processed frame, as a plain value.
struct AnnotationSnapshot {
  std::int64_t frameIndex = 0;                 ///< source frame index
  std::optional<std::int64_t> frameCount;      ///< frames in the source; nullopt for a live device
  double timestamp = 0.0;                      ///< seconds, source clock
  Image<Rgb8> color;                           ///< the live frame
  Image<float> depth;                          ///< metres, 0 = none
  Intrinsics intrinsics;                       ///< of color and depth
  fusion::TrackingResult tracking;
  Pose worldFromCamera = Pose::Identity();     ///< the pose annotated with (tracked or ground truth)
  std::optional<Pose> groundTruthPose;         ///< the source's, when it has one
  /// The model seen from worldFromCamera (fusion's model view: vertices, normals, depth;
  /// shaded and colour empty); empty when the frame was not integrated.
  fusion::RaycastImages model;
  std::vector<annotate::WorldBox> boxes;       ///< the boxes holding at this frame
  annotate::MaskResult mask;                   ///< mask and visibility of every box (in boxes' order)
  std::vector<io::ObjectAnnotation> objects;   ///< what is (or would be) written for this frame
  /// Per box (in boxes' order): the fraction of its mask pixels with both depths whose
  /// rendered model depth and live depth agree within max(2 cm, 3 sigma of the sensor's
  /// noise at that depth). A box in view (visible fraction at least the project's
  /// minimum) with no such pixel scores 0 (it labels nothing: off its object); a box out
  /// of view scores 1 (nothing to check). 0 for every box of a frame without a model
  /// view (tracking lost). Low values flag frames whose masks drift from the live image.
  std::vector<float> agreement;
  float minAgreement = 1.0f;                   ///< the least of agreement; 1 without boxes
  bool annotated = false;                      ///< tracked and at least one box: writable
  bool written = false;                        ///< handed to the writer
  WriterStatus writer;
};

struct AnnotationSessionOptions {
  /// Parts of the model view copied into each snapshot (depth is always copied).
  fusion::ModelViewPart modelParts = fusion::ModelViewPart::All;
  /// Frames to read at most (0: all; a live source gets no limit and runs until stopped):
  /// step() reads no source frame at or after index maxFrames.
  std::int64_t maxFrames = 0;
  /// Fit the volume to the boxes known at the start (annotatorOptionsFor's fitToBoxes);
  /// a window that places boxes while playing turns it off.
  bool fitVolumeToBoxes = true;
};

class AnnotationSession {
 public:
  /// Validates the project (throws hf::Error naming the bad setting); the volume is
  /// allocated at the first step() (it may be placed from the first frame's ground truth).
  /// The project's intrinsics, when it gives them, are used instead of the source's (a
  /// corrected calibration; their image size must be the source's); a project without
  /// intrinsics gets the source's.
  AnnotationSession(std::unique_ptr<io::FrameSource> source, annotate::AnnotationProject project,
                    const Device& device, const AnnotationSessionOptions& options = {});
  /// The same over a source the caller owns; it must outlive the session.
  AnnotationSession(io::FrameSource& source, annotate::AnnotationProject project, const Device& device,
                    const AnnotationSessionOptions& options = {});
  ~AnnotationSession();
  AnnotationSession(const AnnotationSession&) = delete;
  AnnotationSession& operator=(const AnnotationSession&) = delete;

  // --- frames -----------------------------------------------------------------------
  /// Reads, tracks (or places at ground truth), integrates and annotates the next frame,
  /// and hands it to the writer when writing and annotated. nullopt at the end of the
  /// source (or after maxFrames). Throws hf::Error for a bad frame; writing errors stop
  /// writing and throw, saying how many frames are complete.
  /// Frames are taken every project.every-th counting from the start or the last seek();
  /// a live source's read waits in short timeouts and ends the step with nullopt when
  /// FrameSource::interrupt() is called (the next step() waits again).
  std::optional<AnnotationSnapshot> step();
  /// The next step() reads source frame `frame`. With ground-truth poses the model is
  /// kept; when tracking, the model is kept and tracking goes on from the last pose.
  void seek(std::int64_t frame);
  /// Clears the reconstruction; the next frame starts it again.
  void reset();
  /// The last snapshot step() (or an edit) returned; nullopt before the first step.
  const std::optional<AnnotationSnapshot>& current() const;

  // --- boxes (hold from the current frame on) ----------------------------------------
  /// Adds the box, or replaces the box with its id; returns the current frame again.
  std::optional<AnnotationSnapshot> setBox(const annotate::WorldBox& box);
  /// Removes box `id` from the current frame on.
  std::optional<AnnotationSnapshot> removeBox(int id);
  /// One-click placement on the current frame's model (pixel u, v of its model view):
  /// a box of `size` (metres) and `classId` standing on the supporting plane; id 0 takes
  /// the next free id. Adds it (setBox) and returns the placement. Throws hf::Error when
  /// there is no model surface there or no plane.
  annotate::PlacementResult placeBoxAtClick(int u, int v, int classId, const Eigen::Vector3f& size, int id = 0);
  /// The placement placeBoxAtClick would make, without adding the box (a draft for the
  /// window): fitted to the clicked object unless `size` is given (annotate::Placement.h).
  /// The fit sees the model from the current view and from four more around the click.
  annotate::PlacementResult proposeBoxAtClick(int u, int v, int classId, std::optional<Eigen::Vector3f> size = {},
                                              int id = 0) const;
  /// As proposeBoxAtClick, for pixel (u, v) of the model rendered from any camera
  /// (T_world_camera, intrinsics): the window's RGB view or a free viewpoint.
  annotate::PlacementResult proposeBoxInView(const Pose& worldFromCamera, const Intrinsics& intrinsics, int u, int v,
                                             int classId, std::optional<Eigen::Vector3f> size = {},
                                             int id = 0) const;
  /// `box` aligned to the current model (annotate::refineBox over the model seen from the
  /// current view and four more around the box), with its fitness and RMSE; adds nothing.
  annotate::RefineResult refineBox(const annotate::WorldBox& box) const;
  /// Sets the box from `firstFrame` (at or before the current frame, or any frame before
  /// the first step) on: an edit that holds from an earlier frame, for frames to re-write.
  /// A later edit of the same box still wins from its own frame on. Re-annotates the
  /// current frame when the edit holds there; returns it.
  std::optional<AnnotationSnapshot> setBoxFrom(std::int64_t firstFrame, const annotate::WorldBox& box);
  /// The next free box id.
  int nextFreeId() const;
  /// A click to place when step() reaches click.frame: on the first tracked frame at or
  /// after it, after tracking and before that frame is annotated and written, through
  /// placeBoxAtClick (the box holds from that frame on). Clicks are placed in frame order.
  void addClick(const annotate::ClickRequest& click);

  // --- writing -------------------------------------------------------------------------
  /// From the next step() on, annotated frames go to the dataset folder (created; refused
  /// when it holds another dataset unless options.append). Throws when already writing.
  void startWriting(const std::filesystem::path& folder, const io::DatasetWriter::Options& options = {});
  /// The same into a sink the caller owns (it must outlive stopWriting()); stopWriting()
  /// closes it.
  void startWriting(annotate::FrameSink& sink);
  /// Waits for the queued frames, closes the writer (camera-poses.txt written) and
  /// returns the final status; throws the first writing error.
  WriterStatus stopWriting();
  WriterStatus writerStatus() const;
  /// Re-annotates source frames this annotation session wrote into a dataset folder (by
  /// startWriting(folder, ...)), with the boxes project().boxesAt(frame) gives now, the
  /// frame's depth as written, the pose it was annotated with and the current model, and
  /// overwrites their masks and JSON (colour, depth and camera-poses.txt stay: the poses
  /// do not change). Works while writing (a frame still queued is waited for) and after
  /// stopWriting(); a frame written twice (two folders) is re-written where it went last.
  /// All frames are annotated before any file is replaced (io::rewriteFrameLabels): a
  /// frame not written, a cancel or any error leaves every old file. Returns the frames
  /// re-written. Throws hf::Error naming the frame.
  std::int64_t rewrite(const std::vector<std::int64_t>& sourceFrames, const Progress& progress = Progress());
  /// The source frames written to a dataset folder so far, ascending (what rewrite() takes).
  std::vector<std::int64_t> writtenFrames() const;

  // --- views -------------------------------------------------------------------------
  /// The model rendered from any camera (shaded and colour images included).
  fusion::RaycastImages render(const Pose& worldFromCamera, const Intrinsics& intrinsics) const;
  /// Marching cubes over the volume; honours cancel.
  fusion::SurfaceMesh mesh(const Progress* progress = nullptr) const;
  /// T_world_volume and the volume's edge (metres): where the model can be.
  Pose volumePose() const;
  float volumeSize() const;

  const annotate::AnnotationProject& project() const;
  const io::FrameSource& source() const;
  io::FrameSource& source();
  const Device& device() const;
  /// Stage times so far: the session's ("read", "queue", "close": stopWriting()) then the
  /// annotator's ("fusion", "model", "mask"), each in the order first reported.
  std::vector<StageTiming> timings() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace hf::session
