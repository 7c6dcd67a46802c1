#include "hf/annotate/Mask.h"

#include <algorithm>
#include <cmath>

#include "annotate/MaskBackends.h"
#include "hf/Config.h"
#include "hf/annotate/ObjectPose.h"
#include "hf/core/DeviceBuffer.h"
#include "hf/core/DeviceGuard.h"
#include "hf/core/Error.h"

namespace hf::annotate {

namespace {

double convexHullArea(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {  // Andrew's monotone chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0) --k;
    hull[k++] = points[i - 1];
  }
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < k; ++i) area += hull[i].x() * hull[i + 1].y() - hull[i + 1].x() * hull[i].y();
  return 0.5 * std::abs(area);
}

void checkSize(int width, int height, const Intrinsics& k, const char* what) {
  HF_REQUIRE(width == k.width && height == k.height,
             std::string("object mask: ") + what + " is " + std::to_string(width) + "x" + std::to_string(height) +
                 ", the camera " + std::to_string(k.width) + "x" + std::to_string(k.height));
}

}  // namespace

void MaskOptions::validate() const {
  for (const auto& [value, name] : {std::pair{depthTolerance, "depth tolerance"}, std::pair{floorMargin, "floor margin"},
                                    std::pair{occlusionMargin, "occlusion margin"},
                                    std::pair{liveBehindMargin, "live-behind margin"}})
    if (!std::isfinite(value) || value < 0.0f)
      throw Error(std::string("mask options: the ") + name + " must be finite and >= 0, got " + std::to_string(value));
  if (gapNeighbours < 1 || gapNeighbours > 8)
    throw Error("mask options: the gap neighbours must be 1..8, got " + std::to_string(gapNeighbours));
  if (projectorSide < -1 || projectorSide > 1)
    throw Error("mask options: the projector side must be -1, 0 or 1, got " + std::to_string(projectorSide));
  if (liveSupportRadius < 0 || liveSupportRadius > 8)
    throw Error("mask options: the live support radius must be 0..8 pixels, got " + std::to_string(liveSupportRadius));
}

double projectedBoxArea(const WorldBox& box, const Intrinsics& k, const Pose& worldFromCamera) {
  const Pose cameraFromWorld = worldFromCamera.inverse(Eigen::Isometry);
  std::vector<Eigen::Vector2d> points;
  for (const Eigen::Vector3f& corner : boxCornersWorld(box)) {
    const Eigen::Vector3f c = cameraFromWorld * corner;
    if (!(c.z() > 1e-3f)) return -1.0;
    float u = 0, v = 0;
    k.project(c.x(), c.y(), c.z(), u, v);
    points.emplace_back(u, v);
  }
  return convexHullArea(std::move(points));
}

Image<fusion::Float3> backProjectToWorld(const Image<float>& depth, const Intrinsics& k, const Pose& worldFromCamera) {
  Image<fusion::Float3> vertices(depth.width(), depth.height(), fusion::Float3::invalid());
  for (int v = 0; v < depth.height(); ++v)
    for (int u = 0; u < depth.width(); ++u) {
      const float z = depth(u, v);
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      float x = 0, y = 0;
      k.backProject(float(u), float(v), z, x, y);
      vertices(u, v) = fusion::Float3::fromEigen(worldFromCamera * Eigen::Vector3f(x, y, z));
    }
  return vertices;
}

struct MaskRenderer::Buffers {
  std::vector<detail::MaskBox> boxes;
  std::vector<std::int32_t> chunkCounts;  // CPU scratch
  std::vector<std::uint16_t> labels;      // CPU scratch: the first pass's labels
  std::vector<std::int64_t> totals;
#if HF_HAVE_CUDA
  DeviceBuffer<detail::MaskBox> deviceBoxes;
  DeviceBuffer<fusion::Float3> deviceVertices;
  DeviceBuffer<float> deviceModelDepth;
  DeviceBuffer<float> deviceDepth;
  DeviceBuffer<std::uint16_t> deviceLabels;
  DeviceBuffer<std::uint16_t> deviceMask;
  DeviceBuffer<std::int32_t> deviceChunkCounts;
  DeviceBuffer<std::int64_t> deviceTotals;
#endif
};

MaskRenderer::MaskRenderer(const Device& device, const MaskOptions& options)
    : device_(device), options_(options), buffers_(std::make_unique<Buffers>()) {
  options_.validate();
#if !HF_HAVE_CUDA
  if (device_.isCuda()) throw DeviceError("object mask: device " + device_.toString() + " needs CUDA, which this build lacks");
#endif
}
MaskRenderer::~MaskRenderer() {
  // Device buffers are freed on their device, and the caller's current device is kept.
  const DeviceGuard guard(device_, std::nothrow);
  buffers_.reset();
}

MaskRenderer::MaskRenderer(MaskRenderer&& other) noexcept
    : device_(other.device_), options_(other.options_), buffers_(std::move(other.buffers_)) {}

MaskRenderer& MaskRenderer::operator=(MaskRenderer&& other) noexcept {
  if (this != &other) {
    {
      const DeviceGuard guard(device_, std::nothrow);
      buffers_.reset();
    }
    device_ = other.device_;
    options_ = other.options_;
    buffers_ = std::move(other.buffers_);
  }
  return *this;
}

MaskResult MaskRenderer::render(const Image<fusion::Float3>& worldVertices, const Image<float>& liveDepth,
                                const Intrinsics& intrinsics, const Pose& worldFromCamera,
                                const std::vector<WorldBox>& boxes) {
  checkSize(worldVertices.width(), worldVertices.height(), intrinsics, "the vertex map");
  return render(worldVertices.data(), nullptr, liveDepth, intrinsics, worldFromCamera, boxes);
}

MaskResult MaskRenderer::renderFromDepth(const Image<float>& modelDepth, const Image<float>& liveDepth,
                                         const Intrinsics& intrinsics, const Pose& worldFromCamera,
                                         const std::vector<WorldBox>& boxes) {
  checkSize(modelDepth.width(), modelDepth.height(), intrinsics, "the model depth");
  return render(nullptr, modelDepth.data(), liveDepth, intrinsics, worldFromCamera, boxes);
}

MaskResult MaskRenderer::render(const fusion::Float3* worldVertices, const float* modelDepth,
                                const Image<float>& liveDepth, const Intrinsics& intrinsics,
                                const Pose& worldFromCamera, const std::vector<WorldBox>& boxes) {
  if (!liveDepth.empty()) checkSize(liveDepth.width(), liveDepth.height(), intrinsics, "the live depth");
  validateWorldBoxes(boxes, "object mask");
  HF_REQUIRE(isFinite(worldFromCamera), "object mask: the camera pose is not finite");
  // Launches, copies and (re)allocations go to this renderer's device, whatever the
  // calling thread's current one is.
  const DeviceGuard guard(device_);

  detail::MaskParams p;
  p.intrinsics = intrinsics;
  const Pose cameraFromWorld = worldFromCamera.inverse(Eigen::Isometry);
  p.cameraFromWorld = Rigid3f::fromPose(cameraFromWorld);
  p.depthTolerance = options_.depthTolerance;
  p.occlusionMargin = options_.occlusionMargin;
  p.fillFromLiveDepth = options_.fillFromLiveDepth;
  p.labelLivePoints = options_.labelLivePoints;
  p.fillGaps = options_.fillGaps;
  p.gapNeighbours = options_.gapNeighbours;
  p.liveSupportRadius = options_.liveSupportRadius;
  p.projectorSide = options_.projectorSide;
  p.liveBehindMargin = options_.liveBehindMargin;
  p.gapsOverModel = options_.fillGapsOverModel;
  p.boxCount = int(boxes.size());
  p.pixelCount = std::int64_t(intrinsics.width) * intrinsics.height;
  Buffers& b = *buffers_;
  b.boxes.clear();
  for (const WorldBox& box : boxes) {
    detail::MaskBox m;
    m.objectFromCamera = Rigid3f::fromPose(box.worldFromObject.inverse(Eigen::Isometry) * worldFromCamera);
    m.halfX = 0.5f * box.size.x();
    m.halfY = 0.5f * box.size.y();
    m.height = box.size.z();
    m.floorMargin = std::min(options_.floorMargin, 0.5f * box.size.z());
    m.id = std::uint16_t(box.id);
    // The rectangle of the projected corners, one pixel wider; the whole image when a
    // corner is not in front of the camera.
    m.u0 = 0, m.v0 = 0, m.u1 = intrinsics.width - 1, m.v1 = intrinsics.height - 1;
    float umin = 1e30f, vmin = 1e30f, umax = -1e30f, vmax = -1e30f;
    bool inFront = true;
    for (const Eigen::Vector3f& corner : boxCornersWorld(box)) {
      const Eigen::Vector3f c = cameraFromWorld * corner;
      if (!(c.z() > 1e-3f)) {
        inFront = false;
        break;
      }
      float pu = 0, pv = 0;
      intrinsics.project(c.x(), c.y(), c.z(), pu, pv);
      umin = std::min(umin, pu), vmin = std::min(vmin, pv), umax = std::max(umax, pu), vmax = std::max(vmax, pv);
    }
    if (inFront) {
      const auto clampTo = [](float x, int hi) { return int(std::clamp(x, -1.0f, float(hi) + 1.0f)); };
      m.u0 = clampTo(std::floor(umin) - 1.0f, intrinsics.width), m.v0 = clampTo(std::floor(vmin) - 1.0f, intrinsics.height);
      m.u1 = clampTo(std::ceil(umax) + 1.0f, intrinsics.width), m.v1 = clampTo(std::ceil(vmax) + 1.0f, intrinsics.height);
    }
    b.boxes.push_back(m);
  }
  const std::int64_t chunks = detail::maskChunkCount(p.pixelCount);
  const std::size_t countSize = std::size_t(chunks) * boxes.size() * detail::kMaskCounters;
  b.totals.assign(boxes.size() * detail::kMaskCounters, 0);
  MaskResult result;
  result.mask = Image<std::uint16_t>(intrinsics.width, intrinsics.height, 0);
  const bool needsDepth = options_.depthTolerance > 0.0f || options_.fillFromLiveDepth || options_.labelLivePoints ||
                          options_.fillGaps || options_.liveSupportRadius > 0 || options_.liveBehindMargin > 0.0f;
  const float* depth = liveDepth.empty() || !needsDepth ? nullptr : liveDepth.data();

  if (device_.isCpu()) {
    b.chunkCounts.resize(std::max<std::size_t>(countSize, 1));
    b.labels.resize(std::size_t(p.pixelCount));
    detail::maskCpu(p, b.boxes.data(), worldVertices, modelDepth, depth, b.labels.data(), result.mask.data(),
                    b.chunkCounts.data(), b.totals.data());
  } else {
#if HF_HAVE_CUDA
    const auto fit = [&](auto& buffer, std::size_t count) {
      if (buffer.size() != count) buffer = std::remove_reference_t<decltype(buffer)>(count, device_);
    };
    const std::size_t pixels = std::size_t(p.pixelCount);
    fit(b.deviceBoxes, std::max<std::size_t>(boxes.size(), 1));
    fit(b.deviceLabels, pixels);
    fit(b.deviceMask, pixels);
    fit(b.deviceChunkCounts, std::max<std::size_t>(countSize, 1));
    fit(b.deviceTotals, std::max<std::size_t>(b.totals.size(), 1));
    if (!boxes.empty()) b.deviceBoxes.upload(b.boxes.data(), b.boxes.size());
    // One upload of the model (vertices, or the 3x smaller depth) and of the live depth,
    // one download of the mask and the counts; the buffers are kept between frames.
    const fusion::Float3* deviceVertices = nullptr;
    const float* deviceModelDepth = nullptr;
    if (worldVertices) {
      fit(b.deviceVertices, pixels);
      b.deviceVertices.upload(worldVertices, pixels);
      deviceVertices = b.deviceVertices.data();
    } else {
      fit(b.deviceModelDepth, pixels);
      b.deviceModelDepth.upload(modelDepth, pixels);
      deviceModelDepth = b.deviceModelDepth.data();
    }
    const float* deviceDepth = nullptr;
    if (depth) {
      fit(b.deviceDepth, pixels);
      b.deviceDepth.upload(depth, pixels);
      deviceDepth = b.deviceDepth.data();
    }
    detail::maskCuda(p, b.deviceBoxes.data(), deviceVertices, deviceModelDepth, deviceDepth, b.deviceLabels.data(),
                     b.deviceMask.data(), b.deviceChunkCounts.data(), b.deviceTotals.data());
    b.deviceMask.download(result.mask.data(), pixels);
    if (!boxes.empty()) b.deviceTotals.download(b.totals.data(), b.totals.size());
#else
    throw DeviceError("object mask: device " + device_.toString() + " needs CUDA, which this build lacks");
#endif
  }

  for (std::size_t i = 0; i < boxes.size(); ++i) {
    ObjectVisibility o;
    o.id = boxes[i].id;
    o.maskPixels = b.totals[i * detail::kMaskCounters + detail::kCountMask];
    o.silhouettePixels = b.totals[i * detail::kMaskCounters + detail::kCountSilhouette];
    o.occludedPixels = b.totals[i * detail::kMaskCounters + detail::kCountOccluded];
    o.projectedArea = projectedBoxArea(boxes[i], intrinsics, worldFromCamera);
    // A box partly behind the camera has no finite projection: the in-image silhouette stands in.
    const double whole = std::max(o.projectedArea, double(o.silhouettePixels));
    o.visibleFraction = whole > 0.0 ? float(std::clamp(double(o.silhouettePixels - o.occludedPixels) / whole, 0.0, 1.0)) : 0.0f;
    result.objects.push_back(o);
  }
  return result;
}

MaskResult renderMask(const Device& device, const Image<fusion::Float3>& worldVertices, const Image<float>& liveDepth,
                      const Intrinsics& intrinsics, const Pose& worldFromCamera, const std::vector<WorldBox>& boxes,
                      const MaskOptions& options) {
  MaskRenderer renderer(device, options);
  return renderer.render(worldVertices, liveDepth, intrinsics, worldFromCamera, boxes);
}

}  // namespace hf::annotate
