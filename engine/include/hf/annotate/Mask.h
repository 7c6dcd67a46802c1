#pragma once
// Object masks (thesis §3.5, Listing 3.2): the model surface raycast from a frame's
// pose, given as a world-frame vertex map, is labelled pixel by pixel with the id of
// the first box (in list order) whose six faces contain the hit, unless the frame's own
// depth contradicts it (the live surface well behind the hit, or no depth there and no
// live point of the box next to it). Optionally the live
// depth must agree with the model, so that moving clutter in front of an object is not
// labelled. Where the model has no surface the live depth's point can stand in (on by
// default: early frames of a reconstruction have holes), and pixels with neither take
// their neighbours' label (gaps at silhouettes). Also measures each object's visible
// fraction (docs/annotate.md):
//
//   visible fraction = (box silhouette pixels inside the image not hidden by a surface
//                       in front of the box) / (area of the whole projected box)
//
// i.e. how much of the object's box the camera sees, cut by the image border and by
// occluders (the model, and the live depth when checked). Both backends, one kernel.

#include <cstdint>
#include <memory>
#include <vector>

#include "hf/annotate/BoxesFile.h"
#include "hf/core/Device.h"
#include "hf/core/Image.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"
#include "hf/fusion/Float3.h"

namespace hf::annotate {

/// Labelled neighbours (of 8) that give a pixel without evidence their label: 3. On the
/// long benchmark videos 4 is better by 0.4-1.7 points of IoU, on the main job's 4-frame
/// videos (a model seen from few views) 3 by 1.1 (docs/annotate.md, "Measured").
inline constexpr int kDefaultGapNeighbours = 3;

struct MaskOptions {
  /// Metres; > 0: a pixel whose live depth is known must agree with the model hit
  /// within this distance to be labelled (pixels without live depth keep the model's
  /// label). 0: the model alone decides (the thesis).
  float depthTolerance = 0.0f;
  /// Metres above a box's base that belong to the supporting surface (floor, table),
  /// not to the object: the bottom face of the half-space test is raised by this.
  float floorMargin = 0.015f;
  /// Metres: a surface at least this far in front of where a pixel's ray enters a box
  /// hides the box there (for the visible fraction).
  float occlusionMargin = 0.01f;
  /// Pixels where the model has no surface (not yet reconstructed, a hole) are tested
  /// with the live depth's point instead, when the frame has depth there.
  bool fillFromLiveDepth = true;
  /// A pixel whose live depth point lies inside a box is labelled even where the model
  /// hit is not (the TSDF erodes thin parts and silhouette edges by about a pixel).
  bool labelLivePoints = true;
  /// A pixel with no evidence (no model hit, no live depth) whose ray passes through a box
  /// takes its id when at least `gapNeighbours` of its 8 neighbours have it: the sensor
  /// drops depth at silhouettes, where the fused surface is eroded by about a pixel.
  bool fillGaps = true;
  int gapNeighbours = kDefaultGapNeighbours;  ///< 1..8
  /// Pixels (0: off): where the frame has no depth, a model hit labels its pixel only when
  /// a live point within this Chebyshev radius lies inside the same box. The TSDF widens
  /// silhouettes into the projector's shadow and into background beyond the sensor's
  /// range, where no measurement carves free space; the sensor's own dropouts at an
  /// object's edge lie next to its measured points (docs/annotate.md, "Masks").
  int liveSupportRadius = 1;
  /// Where the depth sensor's projector sits: +1 along the camera's +x axis (the Kinect v1,
  /// and hf synth's sensor model), so its shadow falls on the background left of objects;
  /// -1 along -x; 0 unknown. A pixel without depth is not supported by live points on the
  /// projector's side of it (right of it for +1): its depth is missing because the object
  /// there shadows it, not because it is the object.
  int projectorSide = 1;
  /// Metres (0: off): a model hit with the live depth more than this behind it is not the
  /// object's surface in this frame (the model is wider, or the pose is off); the pixel
  /// is then decided by its live point alone.
  float liveBehindMargin = 0.03f;
  /// With fillGaps: a pixel without live depth whose model hit was not taken (outside
  /// the box, or vetoed above) is a gap too, unless the hit is in front of the box (an
  /// occluder): the TSDF erodes silhouettes where the sensor drops their depth.
  bool fillGapsOverModel = true;

  /// Throws hf::Error unless the values are finite and >= 0.
  void validate() const;
};

/// What one box looks like in one frame.
struct ObjectVisibility {
  int id = 0;
  std::int64_t maskPixels = 0;        ///< pixels labelled with this id
  std::int64_t silhouettePixels = 0;  ///< image pixels whose ray passes through the box
  std::int64_t occludedPixels = 0;    ///< of those, pixels with a surface in front of the box
  double projectedArea = 0.0;         ///< pixels² of the whole projected box (beyond the image too)
  float visibleFraction = 0.0f;       ///< in [0, 1], see above
};

struct MaskResult {
  Image<std::uint16_t> mask;            ///< [H, W] box id, 0 = background
  std::vector<ObjectVisibility> objects;  ///< one per box, in the order of the boxes
};

/// Renders masks on one device, keeping its buffers from frame to frame. Not
/// thread-safe; one per worker. Each call makes the renderer's CUDA device current for
/// its length and restores the caller's (core/DeviceGuard.h), so any thread may use it.
class MaskRenderer {
 public:
  explicit MaskRenderer(const Device& device = Device::cpu(), const MaskOptions& options = {});
  ~MaskRenderer();
  MaskRenderer(MaskRenderer&&) noexcept;
  MaskRenderer& operator=(MaskRenderer&&) noexcept;

  /// The mask of `boxes` for a frame seen from T_world_camera with `intrinsics`:
  /// `worldVertices` is the model raycast from that pose ([H, W], x = NaN where no
  /// hit), `liveDepth` the frame's depth in metres (empty: none). Throws hf::Error for
  /// images of another size than the intrinsics or an invalid box.
  MaskResult render(const Image<fusion::Float3>& worldVertices, const Image<float>& liveDepth,
                    const Intrinsics& intrinsics, const Pose& worldFromCamera, const std::vector<WorldBox>& boxes);
  /// The same with the model given as its depth from that pose (camera z in metres, 0
  /// where no hit: fusion's model view), a third of the bytes of a vertex map to move;
  /// a pixel's hit is its depth's point on the pixel's ray.
  MaskResult renderFromDepth(const Image<float>& modelDepth, const Image<float>& liveDepth,
                             const Intrinsics& intrinsics, const Pose& worldFromCamera,
                             const std::vector<WorldBox>& boxes);

  const Device& device() const { return device_; }
  const MaskOptions& options() const { return options_; }

 private:
  // Host pointers, [H, W] of the intrinsics' size; exactly one of the first two non-null.
  MaskResult render(const fusion::Float3* worldVertices, const float* modelDepth, const Image<float>& liveDepth,
                    const Intrinsics& intrinsics, const Pose& worldFromCamera, const std::vector<WorldBox>& boxes);
  struct Buffers;
  Device device_;
  MaskOptions options_;
  std::unique_ptr<Buffers> buffers_;
};

/// One mask without keeping buffers (see MaskRenderer::render).
MaskResult renderMask(const Device& device, const Image<fusion::Float3>& worldVertices, const Image<float>& liveDepth,
                      const Intrinsics& intrinsics, const Pose& worldFromCamera, const std::vector<WorldBox>& boxes,
                      const MaskOptions& options = {});

/// Pixels² of the convex hull of the box's eight corners projected into the image
/// plane (not clipped to the image); negative when a corner is not in front of the camera.
double projectedBoxArea(const WorldBox& box, const Intrinsics& intrinsics, const Pose& worldFromCamera);

/// A world-frame vertex map from a depth image seen from T_world_camera (x = NaN where
/// the depth is 0): what a raycast of a perfect model gives, for tests and tools.
Image<fusion::Float3> backProjectToWorld(const Image<float>& depth, const Intrinsics& intrinsics,
                                         const Pose& worldFromCamera);

}  // namespace hf::annotate
