#pragma once
// The description of a synthetic benchmark, as a scene file holds it
// (docs/scene-format.md): shared camera, noise model, models and seed, and one or
// more scenes, each a room with objects, props, lights and camera sequences.
// World frame: metres, z up, floor at z = 0, the room centred on the origin.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"
#include "hf/synth/KinectNoiseModel.h"
#include "hf/synth/Mesh.h"
#include "hf/synth/Trajectory.h"

namespace hf::synth {

/// The look of a room face: a colour (sRGB in [0, 1]) times a texture, if any.
struct SurfaceSpec {
  Eigen::Vector3f colour = Eigen::Vector3f::Constant(0.8f);
  std::string texture;                  ///< a procedural texture name; empty: none
  std::filesystem::path textureFile;    ///< an image file (absolute); empty: none
  float tileMetres = 1.0f;              ///< the texture repeats every this many metres
};

struct RoomSpec {
  Eigen::Vector3f size = Eigen::Vector3f(6.0f, 6.0f, 2.7f);  ///< metres
  SurfaceSpec floor, walls, ceiling;
  bool hasCeiling = true;
};

struct LightSpec {
  enum class Kind { Point, Directional };
  Kind kind = Kind::Point;
  Eigen::Vector3f vector = Eigen::Vector3f(0.0f, 0.0f, 2.5f);  ///< position (point) or direction of travel (directional), metres
  Eigen::Vector3f colour = Eigen::Vector3f::Ones();           ///< linear RGB
  float intensity = 4.0f;  ///< point: irradiance at 1 m; directional: irradiance
};

/// A model: a mesh file or a procedural model, and how it maps to the object frame.
struct ModelSpec {
  std::filesystem::path file;  ///< absolute; empty for a procedural model
  std::string procedural;      ///< procedural model name; empty for a file
  ModelFrame frame;
  int detail = 16;             ///< facets of round parts (procedural)
  std::uint64_t seed = 1;      ///< colour variation (procedural)
};

/// Where an object or prop stands: a full pose, or a position on the floor or on top
/// of a prop, turned by a yaw about +z. Against a wall, the model turns so that its
/// front (+x of its object frame) faces into the room (before the yaw) and its back
/// stands 2 cm from that wall; the position's coordinate across the wall is ignored.
struct Placement {
  std::optional<Pose> pose;                          ///< T_world_object; overrides the rest
  Eigen::Vector2f position = Eigen::Vector2f::Zero(); ///< x, y in metres
  float yawDegrees = 0.0f;
  std::string on = "floor";                          ///< "floor" or the name of an earlier prop
  std::string against;                               ///< "", "-x", "+x", "-y" or "+y": a wall
  float scale = 1.0f;                                ///< uniform scale of the model
};

/// An annotated object instance (it gets a box and mask pixels).
struct ObjectSpec {
  int id = 1;       ///< instance id in masks, 1..65535, unique in its scene
  int classId = 1;  ///< 1..65535
  std::string model;
  Placement placement;
};

/// Furniture or clutter: rendered, never annotated (background in masks).
struct PropSpec {
  std::string name;
  std::string model;
  Placement placement;
};

struct SequenceSpec {
  std::string name;
  int frames = 30;
  double durationSeconds = 10.0;  ///< frames are spread evenly over it (timestamps)
  Trajectory trajectory;
};

struct Scene {
  std::string name;
  RoomSpec room;
  Eigen::Vector3f ambient = Eigen::Vector3f::Constant(0.25f);  ///< linear RGB irradiance
  std::vector<LightSpec> lights;
  std::vector<PropSpec> props;
  std::vector<ObjectSpec> objects;
  std::vector<SequenceSpec> sequences;
};

struct SceneSet {
  std::uint64_t seed = 1;
  Intrinsics camera = Intrinsics::kinectV1();
  KinectNoiseParameters noise;
  std::filesystem::path modelsFolder;  ///< where relative model and texture files are found
  std::map<std::string, ModelSpec> models;
  std::vector<Scene> scenes;

  /// Sequences over all scenes.
  std::size_t sequenceCount() const;
  /// Frames over all sequences.
  std::int64_t frameCount() const;
};

/// The folder name of a sequence: "<scene>-<sequence>".
inline std::string sequenceFolderName(const Scene& scene, const SequenceSpec& sequence) {
  return scene.name + "-" + sequence.name;
}

}  // namespace hf::synth
