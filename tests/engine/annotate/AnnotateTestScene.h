#pragma once
// A small synthetic scene with exact ground truth for the annotation tests: the tiny
// preset (two chairs, a table, a box) rendered at a chosen size, its objects as
// world-frame boxes, and frames whose ground-truth depth back-projected into the world
// stands in for a raycast of a perfect model.

#include <memory>
#include <vector>

#include "hf/annotate/BoxesFile.h"
#include "hf/annotate/Mask.h"
#include "hf/synth/Presets.h"
#include "hf/synth/Renderer.h"
#include "hf/synth/SceneBuilder.h"
#include "hf/synth/Trajectory.h"

namespace hf::annotate::test {

struct TinyScene {
  synth::SceneSet set;
  std::unique_ptr<synth::ModelLibrary> models;
  std::unique_ptr<synth::BuiltScene> built;
  std::vector<WorldBox> boxes;

  explicit TinyScene(int width = 160, int height = 120) {
    synth::PresetOptions options;
    options.width = width;
    options.height = height;
    set = synth::makePreset("tiny", options);
    models = std::make_unique<synth::ModelLibrary>(set);
    built = std::make_unique<synth::BuiltScene>(synth::buildScene(set, set.scenes[0], *models));
    for (const synth::PlacedObject& object : built->objects)
      boxes.push_back(WorldBox{object.id, object.classId, object.model, object.worldFromObject, object.size});
  }
  const Intrinsics& camera() const { return set.camera; }
  /// A camera 2 m from the scene centre at `azimuthDegrees`, 1.3 m high.
  static Pose viewFrom(float azimuthDegrees, float distance = 2.0f, float height = 1.3f) {
    const float a = azimuthDegrees * 3.14159265f / 180.0f;
    return synth::lookAt(Eigen::Vector3f(distance * std::cos(a), distance * std::sin(a), height),
                         Eigen::Vector3f(0.0f, 0.0f, 0.4f));
  }
  synth::RenderResult render(const Pose& worldFromCamera) const {
    return synth::render(built->geometry, camera(), worldFromCamera);
  }
};

/// Intersection over union of the pixels equal to `id` in two masks (1 when both are empty).
inline double maskIou(const Image<std::uint16_t>& a, const Image<std::uint16_t>& b, int id) {
  std::int64_t both = 0, either = 0;
  for (std::int64_t i = 0; i < a.pixelCount(); ++i) {
    const bool x = a.data()[i] == id, y = b.data()[i] == id;
    both += x && y;
    either += x || y;
  }
  return either == 0 ? 1.0 : double(both) / double(either);
}

}  // namespace hf::annotate::test
