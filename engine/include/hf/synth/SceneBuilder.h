#pragma once
// From a scene description to something to render: loads and normalises the models
// (once each), places props and objects (on the floor, on top of a prop, or by a full
// pose), builds the room, lights and BVH, and lists each object's box.

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hf/core/Pose.h"
#include "hf/synth/Mesh.h"
#include "hf/synth/RenderScene.h"
#include "hf/synth/Scene.h"

namespace hf::synth {

/// A model in its object frame (docs/scene-format.md): metres, z up, box
/// [-sx/2, sx/2] x [-sy/2, sy/2] x [0, sz].
struct Model {
  Mesh mesh;
  Eigen::Vector3f size = Eigen::Vector3f::Zero();  ///< box edge lengths, metres
};

/// Models by reference (a declared model or a procedural name), loaded on first use.
class ModelLibrary {
 public:
  explicit ModelLibrary(const SceneSet& scenes) : scenes_(&scenes) {}
  /// The normalised model; throws hf::Error naming the model for a file that cannot be loaded.
  const Model& get(const std::string& reference);

 private:
  const SceneSet* scenes_;
  std::map<std::string, std::unique_ptr<Model>> models_;
};

/// A placed object or prop.
struct PlacedObject {
  int id = 0;       ///< instance id (0 for props)
  int classId = 0;  ///< class (0 for props)
  std::string name;   ///< prop name, or "object-<id>"
  std::string model;
  Pose worldFromObject = Pose::Identity();         ///< T_world_object (base centre, metres)
  Eigen::Vector3f size = Eigen::Vector3f::Zero();  ///< box edge lengths after scaling, metres
};

struct BuiltScene {
  RenderScene geometry;                ///< built, ready to render
  std::vector<PlacedObject> objects;   ///< annotated objects, in scene order
  std::vector<PlacedObject> props;
};

/// Builds one scene of a set; throws hf::Error naming the scene and the object for a
/// bad placement (e.g. outside the room).
BuiltScene buildScene(const SceneSet& scenes, const Scene& scene, ModelLibrary& models);

/// The eight corners (metres, object frame) of a box of `size` whose base centre is the origin.
std::vector<Eigen::Vector3f> boxCorners(const Eigen::Vector3f& size);

}  // namespace hf::synth
