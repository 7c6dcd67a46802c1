#include "LinemodModel.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <numeric>
#include <string>

#include "OpenCvFrames.h"
#include "hf/core/Error.h"
#include "hf/detect/Evaluation.h"
#include "hf/io/DatasetReader.h"

namespace hf::peer {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double cpuSeconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

std::string classKey(int classId) { return std::to_string(classId); }

/// Median of the valid depths (metres) at `origin` + each feature; negative when fewer
/// than three features land on valid depth.
float medianDepthAt(const cv::Mat& depthMm, const std::vector<cv::linemod::Feature>& features, cv::Point origin) {
  std::vector<std::uint16_t> values;
  values.reserve(features.size());
  for (const cv::linemod::Feature& f : features) {
    const int x = origin.x + f.x, y = origin.y + f.y;
    if (x < 0 || y < 0 || x >= depthMm.cols || y >= depthMm.rows) continue;
    const std::uint16_t d = depthMm.at<std::uint16_t>(y, x);
    if (d > 0) values.push_back(d);
  }
  if (values.size() < 3) return -1.0f;
  const auto middle = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return 0.001f * float(*middle);
}

/// Median depth (metres) of the mask's pixels with depth; negative when none.
float medianDepthInMask(const cv::Mat& depthMm, const cv::Mat& mask) {
  std::vector<std::uint16_t> values;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (mask.at<std::uint8_t>(y, x) && depthMm.at<std::uint16_t>(y, x) > 0)
        values.push_back(depthMm.at<std::uint16_t>(y, x));
  if (values.empty()) return -1.0f;
  const auto middle = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return 0.001f * float(*middle);
}

/// LINEMOD linearises each pyramid level's response maps in T x T tiles, so level l
/// needs a size divisible by T_l; padding to a multiple of lcm(T_l 2^l) satisfies all.
int sizeMultiple(const cv::linemod::Detector& detector) {
  int multiple = 1;
  for (int l = 0; l < detector.pyramidLevels(); ++l) multiple = std::lcm(multiple, detector.getT(l) << l);
  return multiple;
}

cv::Mat padded(const cv::Mat& image, int multiple) {
  const int w = (image.cols + multiple - 1) / multiple * multiple;
  const int h = (image.rows + multiple - 1) / multiple * multiple;
  if (w == image.cols && h == image.rows) return image;
  cv::Mat out;
  cv::copyMakeBorder(image, out, 0, h - image.rows, 0, w - image.cols, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

}  // namespace

LinemodModel::LinemodModel(const LinemodOptions& options) : options_(options) {
  HF_REQUIRE(options.depthRangeMm > 0 && options.minMaskPixels >= 1 && options.trainEvery >= 1 &&
                 options.matchThreshold >= 0.0f && options.matchThreshold <= 100.0f && options.nmsRadius >= 0.0f &&
                 options.maxDetections >= 1,
             "linemod peer: bad options (depth range > 0 mm, min mask pixels >= 1, train every >= 1, match "
             "threshold in [0, 100], NMS radius >= 0, max detections >= 1)");
  detector_ = cv::linemod::getDefaultLINEMOD();
  const std::vector<cv::Ptr<cv::linemod::Modality>>& modalities = detector_->getModalities();
  for (std::size_t i = 0; i < modalities.size(); ++i) {
    // The header allows tweaking the modalities' parameters through a dynamic_cast.
    if (auto* normals = dynamic_cast<cv::linemod::DepthNormal*>(modalities[i].get())) {
      normals->distance_threshold = options.depthRangeMm;
      depthModality_ = int(i);
    }
  }
  HF_REQUIRE(depthModality_ >= 0, "linemod peer: getDefaultLINEMOD() has no DepthNormal modality");
}

int LinemodModel::addFrame(const io::DatasetFrame& frame, const io::DatasetInfo& info, std::int64_t globalFrame,
                           TrainingSummary& summary) {
  const cv::Mat bgr = bgrMat(frame.color);
  const cv::Mat depth = depthMillimetresMat(frame.depthMm, info.depthUnitMetres);
  const std::vector<cv::Mat> sources{bgr, depth};
  const Intrinsics& camera = info.intrinsics;
  int added = 0;
  for (const io::ObjectAnnotation& object : frame.objects) {
    if (object.classId <= 0) continue;
    ++summary.objects;
    if (frame.mask.empty()) {
      ++summary.tooSmall;
      continue;
    }
    const cv::Mat mask = objectMaskMat(frame.mask, object.id);
    if (cv::countNonZero(mask) < options_.minMaskPixels) {
      ++summary.tooSmall;
      continue;
    }
    const std::string key = classKey(object.classId);
    cv::Rect box;
    const auto start = Clock::now();
    const int id = detector_->addTemplate(sources, key, mask, &box);
    summary.extractionSeconds += secondsSince(start);
    if (id < 0) {
      ++summary.failed;
      continue;
    }
    std::vector<TemplateInfo>& infos = templates_[object.classId];
    HF_REQUIRE(std::size_t(id) == infos.size(), "linemod peer: LINEMOD numbered template " + std::to_string(id) +
                                                    " of class " + key + " out of order");
    const eval::GroundTruthObject truth = detect::groundTruthOf(object);
    TemplateInfo t;
    t.classId = object.classId;
    t.trainFrame = globalFrame;
    t.objectId = object.id;
    t.box = box;
    t.rotation = truth.orientation;
    float u = 0.0f, v = 0.0f;
    camera.project(truth.centre.x(), truth.centre.y(), truth.centre.z(), u, v);
    t.centreOffset = Eigen::Vector2f(u - float(box.x), v - float(box.y));
    const std::vector<cv::linemod::Template>& pyramid = detector_->getTemplates(key, id);
    float surface = medianDepthAt(depth, pyramid[std::size_t(depthModality_)].features, box.tl());
    if (surface <= 0.0f) surface = medianDepthInMask(depth, mask);
    t.centreBehindSurface = surface > 0.0f ? truth.centre.z() - surface : 0.0f;
    infos.push_back(t);
    ++summary.templates;
    ++summary.templatesPerClass[object.classId];
    ++added;
  }
  return added;
}

TrainingSummary LinemodModel::train(const std::filesystem::path& folder, const Progress& progress) {
  const auto start = Clock::now();
  const double cpuStart = cpuSeconds();
  HF_REQUIRE(io::DatasetReader::isDataset(folder),
             "linemod peer: " + folder.string() +
                 " is not a dataset folder (camera.json and frame-*.json, or folders of them)");
  const io::DatasetReader reader(folder);
  std::int64_t frames = reader.frameCount();
  HF_REQUIRE(frames > 0, "linemod peer: the training set " + folder.string() + " has no frames");
  TrainingSummary summary;
  for (std::int64_t i = 0; i < frames; i += options_.trainEvery) {
    if (options_.maxTrainFrames > 0 && summary.frames >= options_.maxTrainFrames) break;
    progress.throwIfCancelled();
    const io::DatasetFrame frame = reader.read(i);
    addFrame(frame, reader.info(reader.sequenceOf(i)), i, summary);
    ++summary.frames;
    progress.update(double(i + 1) / double(frames));
  }
  HF_REQUIRE(summary.templates > 0, "linemod peer: no template could be made from " + folder.string() + " (" +
                                        std::to_string(summary.objects) + " objects, " +
                                        std::to_string(summary.tooSmall) + " under " +
                                        std::to_string(options_.minMaskPixels) + " mask pixels, " +
                                        std::to_string(summary.failed) + " with too few LINEMOD features)");
  summary.seconds = secondsSince(start);
  summary.cpuSeconds = cpuSeconds() - cpuStart;
  progress.finish();
  return summary;
}

std::vector<PeerDetection> LinemodModel::detect(const Image<Rgb8>& colour, const Image<std::uint16_t>& depthImage,
                                                const io::DatasetInfo& info) const {
  HF_REQUIRE(colour.sameSize(depthImage), "linemod peer: colour " + std::to_string(colour.width()) + "x" +
                                              std::to_string(colour.height()) + " and depth " +
                                              std::to_string(depthImage.width()) + "x" +
                                              std::to_string(depthImage.height()) + " differ in size");
  if (templates_.empty()) return {};
  const int multiple = sizeMultiple(*detector_);
  const cv::Mat depth = padded(depthMillimetresMat(depthImage, info.depthUnitMetres), multiple);
  const std::vector<cv::Mat> sources{padded(bgrMat(colour), multiple), depth};
  std::vector<cv::linemod::Match> matches;
  detector_->match(sources, options_.matchThreshold, matches);

  std::vector<PeerDetection> detections;
  detections.reserve(matches.size());
  for (const cv::linemod::Match& m : matches) {
    const int classId = std::stoi(m.class_id);
    const TemplateInfo& t = templates_.at(classId).at(std::size_t(m.template_id));
    const std::vector<cv::linemod::Template>& pyramid = detector_->getTemplates(m.class_id, m.template_id);
    const cv::Point origin(m.x, m.y);
    float surface = medianDepthAt(depth, pyramid[std::size_t(depthModality_)].features, origin);
    if (surface <= 0.0f) {
      // No depth under the normal features: the gradient features (on the silhouette).
      for (std::size_t k = 0; k < detector_->getModalities().size() && surface <= 0.0f; ++k)
        surface = medianDepthAt(depth, pyramid[k].features, origin);
    }
    if (surface <= 0.0f) continue;  // nothing to place it in 3D
    const float z = surface + t.centreBehindSurface;
    if (z <= 0.0f) continue;
    PeerDetection d;
    d.classId = classId;
    float x = 0.0f, y = 0.0f;
    info.intrinsics.backProject(float(m.x) + t.centreOffset.x(), float(m.y) + t.centreOffset.y(), z, x, y);
    d.centre = Eigen::Vector3f(x, y, z);
    d.score = std::clamp(m.similarity / 100.0f, 0.0f, 1.0f);
    d.rotation = t.rotation;
    detections.push_back(d);
  }
  return suppressNonMaxima(std::move(detections), options_.nmsRadius, options_.maxDetections);
}

int LinemodModel::templateCount() const { return detector_->numTemplates(); }

std::vector<TemplateInfo> LinemodModel::templatesOf(int classId) const {
  const auto found = templates_.find(classId);
  return found == templates_.end() ? std::vector<TemplateInfo>() : found->second;
}

std::vector<PeerDetection> suppressNonMaxima(std::vector<PeerDetection> detections, float radius, int maxCount) {
  std::stable_sort(detections.begin(), detections.end(),
                   [](const PeerDetection& a, const PeerDetection& b) { return a.score > b.score; });
  std::vector<PeerDetection> kept;
  const float radiusSquared = radius * radius;
  for (const PeerDetection& d : detections) {
    if (int(kept.size()) >= maxCount) break;
    const bool near = std::any_of(kept.begin(), kept.end(), [&](const PeerDetection& k) {
      return (k.centre - d.centre).squaredNorm() < radiusSquared;
    });
    if (!near) kept.push_back(d);
  }
  return kept;
}

}  // namespace hf::peer
