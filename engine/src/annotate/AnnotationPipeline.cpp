#include "hf/annotate/AnnotationPipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "hf/annotate/ObjectPose.h"
#include "hf/annotate/BopExport.h"
#include "hf/core/Error.h"
#include "hf/fusion/KinectFusion.h"
#include "hf/io/DepthConversion.h"
#include "io/DatasetFileNames.h"

namespace hf::annotate {

// --- Annotator ---------------------------------------------------------------------

namespace {

fusion::FusionOptions fusionOptionsFor(const AnnotatorOptions& options) {
  HF_REQUIRE(std::isfinite(options.truncationVoxels) && options.truncationVoxels > 0.0f,
             "annotation: the truncation must be a positive number of voxels");
  fusion::FusionOptions fusion = options.fusion;
  HF_REQUIRE(std::isfinite(options.minTruncation) && options.minTruncation > 0.0f,
             "annotation: the least truncation must be a positive number of metres");
  if (fusion.truncation == 0.0f && options.useGroundTruthPoses)
    fusion.truncation = std::max(options.minTruncation, options.truncationVoxels * fusion.voxelSize());
  return fusion;
}

}  // namespace

Annotator::Annotator(const Intrinsics& intrinsics, const AnnotatorOptions& options, const Device& device)
    : intrinsics_(intrinsics),
      options_(options),
      fusion_(std::make_unique<fusion::KinectFusion>(intrinsics, fusionOptionsFor(options), device)),
      masks_(device, options.mask) {
  HF_REQUIRE(options.minVisibleFraction >= 0.0f && options.minVisibleFraction <= 1.0f,
             "annotation: the minimum visible fraction must be in [0, 1]");
}
Annotator::~Annotator() = default;

fusion::KinectFusion& Annotator::fusion() { return *fusion_; }
const fusion::KinectFusion& Annotator::fusion() const { return *fusion_; }

AnnotatedFrame Annotator::track(const io::Frame& frame) {
  AnnotatedFrame out;
  out.sourceIndex = frame.index;
  {
    ScopedTimer timer(&timings_, "fusion");
    if (options_.useGroundTruthPoses) {
      if (!frame.groundTruthPose)
        throw Error("annotation: frame " + std::to_string(frame.index) +
                    " has no ground-truth pose; ground-truth poses were asked for");
      out.tracking = fusion_->integrateAtPose(frame, *frame.groundTruthPose);
      out.worldFromCamera = *frame.groundTruthPose;
    } else {
      out.tracking = fusion_->processFrame(frame);
      out.worldFromCamera = out.tracking.pose;
    }
  }
  if (out.tracking.good() && out.tracking.integrated) {
    // Fusion raycast the model from this pose after integrating the frame (its tracking
    // target for the next frame): no second raycast, only the parts asked for are copied.
    ScopedTimer timer(&timings_, "model");
    out.model = fusion_->modelView(options_.modelParts | fusion::ModelViewPart::Depth);
  }
  return out;
}

void Annotator::annotate(AnnotatedFrame& frame, const Image<float>& liveDepth, const std::vector<WorldBox>& boxes) {
  frame.objects.clear();
  frame.annotated = false;
  if (!frame.tracking.good() || frame.model.depth.empty()) return;
  ScopedTimer timer(&timings_, "mask");
  frame.mask = masks_.renderFromDepth(frame.model.depth, liveDepth, intrinsics_, frame.worldFromCamera, boxes);
  std::vector<char> dropped;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const ObjectVisibility& seen = frame.mask.objects[i];
    if (seen.maskPixels > 0 && seen.visibleFraction >= options_.minVisibleFraction) {
      io::ObjectAnnotation object = annotateObject(boxes[i], frame.worldFromCamera);
      object.visibleFraction = seen.visibleFraction;
      frame.objects.push_back(object);
    } else if (seen.maskPixels > 0) {
      if (dropped.size() <= std::size_t(seen.id)) dropped.resize(std::size_t(seen.id) + 1, 0);
      dropped[std::size_t(seen.id)] = 1;
    }
  }
  if (!dropped.empty()) {
    std::uint16_t* m = frame.mask.mask.data();
    for (std::int64_t i = 0, n = frame.mask.mask.pixelCount(); i < n; ++i)
      if (m[i] < dropped.size() && dropped[m[i]]) m[i] = 0;
  }
  frame.annotated = !boxes.empty();
}

AnnotatedFrame Annotator::process(const io::Frame& frame, const std::vector<WorldBox>& boxes) {
  AnnotatedFrame out = track(frame);
  annotate(out, frame.depth, boxes);
  return out;
}

// --- DatasetSink -------------------------------------------------------------------

DatasetSink::DatasetSink(const std::filesystem::path& folder, const io::DatasetInfo& info,
                         const io::DatasetWriter::Options& options)
    : writer_(folder, info, options) {
  std::error_code ec;
  const std::filesystem::path existing = folder / kCameraPosesFileName;
  if (options.append && std::filesystem::exists(existing, ec)) poses_ = io::readTumTrajectory(existing);
}

DatasetSink::~DatasetSink() {
  if (closed_) return;
  try {
    close();
  } catch (const std::exception& e) {
    std::cerr << "dataset " << writer_.folder().string() << ": " << e.what() << "\n";
  }
}

std::int64_t DatasetSink::write(io::DatasetFrame frame, const Pose& worldFromCamera) {
  const std::int64_t index = writer_.write(std::move(frame));
  poses_.push_back(io::TimedPose{double(index), worldFromCamera});
  return index;
}

void DatasetSink::writePoses() {
  // Only the frames on disk: a frame's JSON is written last, so when writing failed the
  // frames queued but never completed (absent) keep no pose either.
  io::TumTrajectory sorted;
  for (const io::TimedPose& p : poses_) {
    std::error_code ec;
    const std::string json = io::detail::frameStem(std::int64_t(p.timestamp)) + ".json";
    if (std::filesystem::exists(writer_.folder() / json, ec)) sorted.push_back(p);
  }
  std::sort(sorted.begin(), sorted.end(), [](const io::TimedPose& a, const io::TimedPose& b) { return a.timestamp < b.timestamp; });
  io::writeTumTrajectory(writer_.folder() / kCameraPosesFileName, sorted);
}

void DatasetSink::close() {
  if (closed_) return;
  closed_ = true;
  try {
    writer_.close();
  } catch (...) {
    try {
      writePoses();  // the frames written so far keep their poses
    } catch (...) {
    }
    throw;
  }
  writePoses();
}

// --- the loop ----------------------------------------------------------------------

float kinectDepthSigma(float z) {
  const float d = z - 0.4f;
  return 0.0012f + 0.0019f * d * d;
}

AnnotatorOptions annotatorOptionsFor(const AnnotationProject& project, const std::optional<Pose>& firstGroundTruthPose,
                                     bool fitToBoxes) {
  AnnotatorOptions options;
  options.fusion.volumeSize = project.volume.size;
  options.fusion.voxelsPerSide = project.volume.voxels;
  options.fusion.photometricWeight = project.tracking.photometricWeight;
  options.useGroundTruthPoses = project.useGroundTruthPoses;
  options.mask.depthTolerance = project.mask.depthTolerance;
  options.mask.floorMargin = project.mask.floorMargin;
  options.mask.labelLivePoints = project.mask.labelLivePoints;
  options.mask.fillGaps = project.mask.fillGaps;
  options.mask.gapNeighbours = project.mask.gapNeighbours;
  options.mask.liveSupportRadius = project.mask.liveSupport ? MaskOptions{}.liveSupportRadius : 0;
  options.mask.liveBehindMargin = project.mask.liveSupport ? MaskOptions{}.liveBehindMargin : 0.0f;
  options.mask.fillGapsOverModel = project.mask.liveSupport;
  options.minVisibleFraction = project.mask.minVisibleFraction;
  if (firstGroundTruthPose) options.fusion.initialPose = *firstGroundTruthPose;
  if (project.volume.pose) {
    options.fusion.volumePose = *project.volume.pose;
    return options;
  }
  // The world-axis bounds of every box the project sets (their eight corners).
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(3.0e38f), hi = Eigen::Vector3f::Constant(-3.0e38f);
  std::vector<Eigen::Vector3f> centres;
  for (const BoxEdit& edit : project.edits) {
    if (edit.kind != BoxEdit::Kind::Set) continue;
    const WorldBox& box = edit.box;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3f local(corner & 1 ? 0.5f * box.size.x() : -0.5f * box.size.x(),
                                  corner & 2 ? 0.5f * box.size.y() : -0.5f * box.size.y(), corner & 4 ? box.size.z() : 0.0f);
      const Eigen::Vector3f world = box.worldFromObject * local;
      lo = lo.cwiseMin(world);
      hi = hi.cwiseMax(world);
    }
    centres.push_back(boxCentreWorld(box));
  }
  if (centres.empty()) return options;
  float size = project.volume.size;
  if (fitToBoxes && project.useGroundTruthPoses) {
    // Voxels small around the objects: the volume need hold only the boxes (the masks
    // test model hits inside them) and a margin for the surfaces beside and under them.
    size = std::min(size, (hi - lo).maxCoeff() + 2.0f * kFittedVolumeMargin);
    options.fusion.volumeSize = size;
    if (firstGroundTruthPose) {
      float nearest = 3.0e38f;
      for (const Eigen::Vector3f& c : centres) nearest = std::min(nearest, (c - firstGroundTruthPose->translation()).norm());
      options.minTruncation = std::max(options.minTruncation, 2.0f * kinectDepthSigma(nearest));
    }
  }
  Pose pose = Pose::Identity();  // the bounds' centre in the middle of an axis-aligned (world) volume
  pose.translation() = 0.5f * (lo + hi) - Eigen::Vector3f::Constant(0.5f * size);
  options.fusion.volumePose = pose;
  return options;
}

ClickRequest parseClick(std::string_view text) {
  const std::string copy(text);  // sscanf needs the terminating zero
  ClickRequest click;
  int u = 0, v = 0;
  long long frame = 0;
  char end = 0;
  const bool withFrame = std::sscanf(copy.c_str(), "%d,%d@%lld%c", &u, &v, &frame, &end) == 3;
  const bool plain = !withFrame && std::sscanf(copy.c_str(), "%d,%d%c", &u, &v, &end) == 2;
  if ((!withFrame && !plain) || u < 0 || v < 0 || frame < 0)
    throw Error("'" + copy + "' is not a pixel; use u,v or u,v@frame (e.g. 320,240@15)");
  click.u = u;
  click.v = v;
  click.frame = withFrame ? frame : 0;
  return click;
}

}  // namespace hf::annotate
