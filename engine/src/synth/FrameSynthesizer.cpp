#include "hf/synth/FrameSynthesizer.h"

#include <vector>

namespace hf::synth {

void synthesizeFrame(const BuiltScene& scene, const Intrinsics& intrinsics, const KinectNoiseModel& noise,
                     const Pose& worldFromCamera, std::int64_t frame, double timeSeconds, SyntheticFrame& out,
                     StageTimings* timings) {
  {
    ScopedTimer timer(timings, "render");
    render(scene.geometry, intrinsics, worldFromCamera, out.truth);
  }
  {
    ScopedTimer timer(timings, "depth noise");
    noise.applyDepth(out.truth, intrinsics, frame, out.sensorDepth, &out.workspace);
  }
  {
    ScopedTimer timer(timings, "colour noise");
    noise.applyColour(out.truth.radiance, frame, timeSeconds, out.sensorColour, &out.workspace);
    encodeSrgb(out.truth.radiance, out.truthColour);
  }
  ScopedTimer timer(timings, "annotate");
  std::vector<std::int64_t> pixels(65536, 0);  // by instance id
  const std::uint16_t* mask = out.truth.instanceId.data();
  for (std::int64_t i = 0, n = out.truth.instanceId.pixelCount(); i < n; ++i) ++pixels[mask[i]];
  const Pose cameraFromWorld = worldFromCamera.inverse();
  out.visibleObjects.clear();
  for (const PlacedObject& object : scene.objects) {
    if (pixels[std::size_t(object.id)] == 0) continue;
    io::ObjectAnnotation annotation;
    annotation.id = object.id;
    annotation.classId = object.classId;
    annotation.cameraFromObject = cameraFromWorld * object.worldFromObject;
    annotation.size = object.size;
    out.visibleObjects.push_back(annotation);
  }
}

}  // namespace hf::synth
