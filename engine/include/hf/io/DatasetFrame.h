#pragma once
// One frame of a dataset folder (docs/architecture.md, "Dataset folder"): colour, depth in
// millimetres as stored on disk, the object-id mask and the annotated objects.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "hf/core/Image.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/PixelTypes.h"
#include "hf/core/Pose.h"

namespace hf::io {

/// One annotated object of a frame; in frame-NNNNNN.json as
/// {"id":1,"class":2,"object_transform":[tx,ty,tz,qx,qy,qz,qw,sx,sy,sz]}, plus
/// "visib_fract":0.83 when the visible fraction is known (hf annotate writes it).
struct ObjectAnnotation {
  int id = 0;       ///< instance id, the value of its pixels in the mask; 0 is the background
  int classId = 0;  ///< object class; 0 is the background
  Pose cameraFromObject = Pose::Identity();       ///< T_camera_object, metres
  Eigen::Vector3f size = Eigen::Vector3f::Zero();  ///< full box edge lengths, metres
  /// Fraction of the object in view and not occluded, in [0, 1] (docs/annotate.md);
  /// negative when unknown (then not written).
  float visibleFraction = -1.0f;
};

struct DatasetFrame {
  std::int64_t index = 0;          ///< the NNNNNN of its file names
  Image<Rgb8> color;               ///< 8-bit RGB
  Image<std::uint16_t> depthMm;    ///< millimetres, 0 = no depth
  Image<std::uint16_t> mask;       ///< object id per pixel, 0 = background; empty = all background
  std::vector<ObjectAnnotation> objects;
};

/// What camera.json says about a sequence.
struct DatasetInfo {
  Intrinsics intrinsics;          ///< includes the frame size in pixels
  double depthUnitMetres = 0.001; ///< metres per unit of the depth PNGs

  friend bool operator==(const DatasetInfo&, const DatasetInfo&) = default;
};

}  // namespace hf::io
