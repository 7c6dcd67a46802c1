#pragma once
// What a raycast of the TSDF model gives, as plain host images (value semantics, safe
// to hand to another thread or a GUI). Element types also work in kernels:
//   vertices, normals  Image<Float3>, world frame (metres / unit length); x = NaN where no hit
//   depth              Image<float>, metres along the camera's z axis; 0 where no hit
//   shaded             Image<Rgb8>, grey Lambertian shading, light at the camera; black where no hit
//   color              Image<Rgb8>, the colour volume's colour; black where no hit or no colour volume

#include "hf/core/Image.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/PixelTypes.h"
#include "hf/core/Pose.h"
#include "hf/fusion/Float3.h"

namespace hf::fusion {

struct RaycastImages {
  Pose pose = Pose::Identity();  ///< T_world_camera the images were rendered from
  Intrinsics intrinsics;         ///< of the rendered images
  Image<Float3> vertices;        ///< [H, W] world-frame surface points
  Image<Float3> normals;         ///< [H, W] world-frame unit normals (from the TSDF gradient)
  Image<float> depth;            ///< [H, W] camera z of the hit, metres; 0 = none
  Image<Rgb8> shaded;            ///< [H, W]
  Image<Rgb8> color;             ///< [H, W] empty when the engine has no colour volume

  /// Pixels with a hit.
  std::int64_t hitCount() const;
};

}  // namespace hf::fusion
