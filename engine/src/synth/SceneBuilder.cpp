#include "hf/synth/SceneBuilder.h"

#include <cmath>

#include "hf/core/Error.h"
#include "hf/io/Jpeg.h"
#include "hf/synth/MeshLoader.h"
#include "hf/synth/ProceduralMeshes.h"
#include "hf/synth/ProceduralTextures.h"

namespace hf::synth {
namespace {

constexpr float kDegree = 0.017453292519943295f;
// Metres between a wall and the back of a model placed against it.
constexpr float kWallGap = 0.02f;

// FNV-1a: unlike std::hash, the same on every standard library.
std::uint64_t stableHash(const std::string& text) {
  std::uint64_t hash = 0xCBF29CE484222325ull;
  for (unsigned char c : text) hash = (hash ^ c) * 0x100000001B3ull;
  return hash;
}

Eigen::Vector3f linear(const Eigen::Vector3f& srgb) {
  return {srgbToLinear(srgb.x()), srgbToLinear(srgb.y()), srgbToLinear(srgb.z())};
}

RoomSurface surfaceOf(const SurfaceSpec& spec, std::uint64_t seed) {
  RoomSurface surface;
  surface.uvMetres = spec.tileMetres;
  if (!spec.textureFile.empty()) {
    surface.material.texture =
        std::make_shared<const Texture>(io::readColorImage(spec.textureFile), spec.textureFile.string());
    surface.material.albedo = linear(spec.colour);
  } else if (!spec.texture.empty()) {
    // The procedural texture carries the colour itself, so the albedo stays white.
    surface.material.texture = makeProceduralTexture(spec.texture, spec.colour, seed, 256);
    surface.material.albedo = Eigen::Vector3f::Ones();
  } else {
    surface.material.albedo = linear(spec.colour);
  }
  return surface;
}

Eigen::AlignedBox3f worldBox(const PlacedObject& placed) {
  Eigen::AlignedBox3f box;
  for (const Eigen::Vector3f& corner : boxCorners(placed.size)) box.extend(placed.worldFromObject * corner);
  return box;
}

}  // namespace

const Model& ModelLibrary::get(const std::string& reference) {
  if (auto it = models_.find(reference); it != models_.end()) return *it->second;
  auto model = std::make_unique<Model>();
  const std::string context = "model \"" + reference + "\"";
  ModelFrame frame;
  if (auto spec = scenes_->models.find(reference); spec != scenes_->models.end()) {
    frame = spec->second.frame;
    if (!spec->second.file.empty()) {
      try {
        model->mesh = loadMeshFile(spec->second.file);
      } catch (const Error& error) {
        throw Error(context + ": " + error.what());
      }
    } else {
      model->mesh = makeProceduralModel(spec->second.procedural, spec->second.detail, spec->second.seed);
    }
  } else if (isProceduralModel(reference)) {
    model->mesh = makeProceduralModel(reference);
  } else {
    throw Error(context + " is neither declared in the scene file nor a procedural model");
  }
  model->size = normaliseToObjectFrame(model->mesh, frame, context);
  return *models_.emplace(reference, std::move(model)).first->second;
}

std::vector<Eigen::Vector3f> boxCorners(const Eigen::Vector3f& size) {
  std::vector<Eigen::Vector3f> corners;
  for (int i = 0; i < 8; ++i)
    corners.emplace_back((i & 1 ? 0.5f : -0.5f) * size.x(), (i & 2 ? 0.5f : -0.5f) * size.y(), i & 4 ? size.z() : 0.0f);
  return corners;
}

BuiltScene buildScene(const SceneSet& scenes, const Scene& scene, ModelLibrary& models) {
  const std::string context = "scene \"" + scene.name + "\"";
  BuiltScene built;
  Room room;
  room.size = scene.room.size;
  room.ceiling = scene.room.hasCeiling;
  // Textures are seeded per scene and face, so two rooms of one set differ.
  const std::uint64_t seed = scenes.seed * 0x9E3779B97F4A7C15ull + stableHash(scene.name);
  room.faces[int(RoomFace::Floor)] = surfaceOf(scene.room.floor, seed + 1);
  room.faces[int(RoomFace::Ceiling)] = surfaceOf(scene.room.ceiling, seed + 2);
  const RoomSurface walls = surfaceOf(scene.room.walls, seed + 3);  // one texture shared by four walls
  for (RoomFace wall : {RoomFace::WallMinusX, RoomFace::WallPlusX, RoomFace::WallMinusY, RoomFace::WallPlusY})
    room.faces[int(wall)] = walls;
  built.geometry.setRoom(room);

  Lighting lighting;
  lighting.ambient = scene.ambient;
  for (const LightSpec& light : scene.lights) {
    if (light.kind == LightSpec::Kind::Point)
      lighting.points.push_back(PointLight{light.vector, light.intensity * light.colour});
    else
      lighting.directionals.push_back(DirectionalLight{light.vector.normalized(), light.intensity * light.colour});
  }
  built.geometry.setLighting(lighting);

  std::map<std::string, std::size_t> propIndex;
  auto place = [&](const std::string& name, const std::string& modelName, const Placement& placement, int id,
                   int classId) {
    const Model& model = models.get(modelName);
    PlacedObject placed;
    placed.id = id;
    placed.classId = classId;
    placed.name = name;
    placed.model = modelName;
    placed.size = placement.scale * model.size;
    if (placement.pose) {
      placed.worldFromObject = *placement.pose;
    } else {
      float z = 0.0f;
      if (placement.on != "floor") {
        const auto it = propIndex.find(placement.on);
        HF_REQUIRE(it != propIndex.end(), context + ": " + name + " stands on \"" + placement.on + "\", which is no earlier prop");
        z = worldBox(built.props[it->second]).max().z();
      }
      // Facing into the room from each wall: its front (+x) along the wall's inward normal.
      float facing = 0.0f;
      if (placement.against == "+x") facing = 180.0f;
      if (placement.against == "-y") facing = 90.0f;
      if (placement.against == "+y") facing = -90.0f;
      placed.worldFromObject = Pose::Identity();
      placed.worldFromObject.linear() =
          Eigen::AngleAxisf((facing + placement.yawDegrees) * kDegree, Eigen::Vector3f::UnitZ()).toRotationMatrix();
      Eigen::Vector3f position(placement.position.x(), placement.position.y(), z);
      if (!placement.against.empty()) {
        const int axis = placement.against[1] == 'x' ? 0 : 1;
        const float sign = placement.against[0] == '+' ? 1.0f : -1.0f;
        placed.worldFromObject.translation() = Eigen::Vector3f::Zero();
        const Eigen::AlignedBox3f box = worldBox(placed);
        const float reach = sign > 0 ? box.max()[axis] : -box.min()[axis];  // from the origin to the back
        position[axis] = sign * (0.5f * room.size[axis] - kWallGap - reach);
      }
      placed.worldFromObject.translation() = position;
    }
    const Eigen::AlignedBox3f box = worldBox(placed);
    const Eigen::Vector3f half(0.5f * room.size.x(), 0.5f * room.size.y(), room.size.z());
    const float slack = 1e-3f;
    HF_REQUIRE(box.min().x() >= -half.x() - slack && box.max().x() <= half.x() + slack &&
                   box.min().y() >= -half.y() - slack && box.max().y() <= half.y() + slack &&
                   box.min().z() >= -slack && box.max().z() <= half.z() + slack,
               context + ": " + name + " (model " + modelName + ") does not fit in the " +
                   std::to_string(room.size.x()) + " x " + std::to_string(room.size.y()) + " x " +
                   std::to_string(room.size.z()) + " m room");
    Eigen::Affine3f transform = Eigen::Affine3f::Identity();
    transform.linear() = placed.worldFromObject.linear() * placement.scale;
    transform.translation() = placed.worldFromObject.translation();
    built.geometry.addMesh(model.mesh, transform, std::uint16_t(id), std::uint16_t(classId));
    return placed;
  };
  for (const PropSpec& prop : scene.props) {
    built.props.push_back(place("prop \"" + prop.name + "\"", prop.model, prop.placement, 0, 0));
    built.props.back().name = prop.name;
    propIndex[prop.name] = built.props.size() - 1;
  }
  for (const ObjectSpec& object : scene.objects) {
    built.objects.push_back(place("object " + std::to_string(object.id), object.model, object.placement, object.id,
                                  object.classId));
    built.objects.back().name = "object-" + std::to_string(object.id);
  }
  built.geometry.build();
  return built;
}

}  // namespace hf::synth
