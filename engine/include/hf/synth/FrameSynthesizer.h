#pragma once
// One synthetic RGB-D frame: the noise-free render (ground truth), what a Kinect v1
// would report (noisy depth and colour), and the annotation of every visible object.

#include <cstdint>
#include <vector>

#include "hf/core/Image.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/PixelTypes.h"
#include "hf/core/Pose.h"
#include "hf/core/Timing.h"
#include "hf/io/DatasetFrame.h"
#include "hf/synth/KinectNoiseModel.h"
#include "hf/synth/Renderer.h"
#include "hf/synth/SceneBuilder.h"

namespace hf::synth {

struct SyntheticFrame {
  RenderResult truth;        ///< noise-free render
  Image<Rgb8> truthColour;   ///< truth.radiance as 8-bit sRGB
  Image<float> sensorDepth;  ///< metres, 0 = no depth (Kinect noise model)
  Image<Rgb8> sensorColour;  ///< 8-bit sRGB (blur, exposure, sensor noise)
  /// Objects with at least one mask pixel: id, class, T_camera_object (metres) and box size.
  std::vector<io::ObjectAnnotation> visibleObjects;
  NoiseWorkspace workspace;  ///< scratch, reused from frame to frame
};

/// Renders frame `frame` at time t (seconds) seen from T_world_camera into `out`,
/// reusing its images; stage times go to `timings` when given.
void synthesizeFrame(const BuiltScene& scene, const Intrinsics& intrinsics, const KinectNoiseModel& noise,
                     const Pose& worldFromCamera, std::int64_t frame, double timeSeconds, SyntheticFrame& out,
                     StageTimings* timings = nullptr);

}  // namespace hf::synth
