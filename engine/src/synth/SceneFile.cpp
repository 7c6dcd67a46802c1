#include "hf/synth/SceneFile.h"

#include <cmath>
#include <set>
#include <system_error>

#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/CameraFile.h"
#include "hf/io/Json.h"
#include "hf/synth/ProceduralMeshes.h"
#include "hf/synth/ProceduralTextures.h"

namespace hf::synth {
namespace {

using io::JsonValue;
using io::JsonWriter;

constexpr int kFormatVersion = 1;

float toFloat(const JsonValue& value) {
  const double number = value.number();
  if (std::abs(number) > 1e30) value.fail("is out of range (" + std::to_string(number) + ")");
  return float(number);
}

float positiveFloat(const JsonValue& value) {
  const float number = toFloat(value);
  if (!(number > 0.0f)) value.fail("must be > 0, got " + std::to_string(number));
  return number;
}

float nonNegativeFloat(const JsonValue& value) {
  const float number = toFloat(value);
  if (number < 0.0f) value.fail("must be >= 0, got " + std::to_string(number));
  return number;
}

Eigen::Vector3f vector3(const JsonValue& value) {
  value.requireArray();
  if (value.size() != 3) value.fail("must be an array of 3 numbers, got " + std::to_string(value.size()) + " elements");
  return {toFloat(value.at(0)), toFloat(value.at(1)), toFloat(value.at(2))};
}

Eigen::Vector2f vector2(const JsonValue& value) {
  value.requireArray();
  if (value.size() != 2) value.fail("must be an array of 2 numbers, got " + std::to_string(value.size()) + " elements");
  return {toFloat(value.at(0)), toFloat(value.at(1))};
}

Eigen::Vector3f unitColour(const JsonValue& value) {
  const Eigen::Vector3f colour = vector3(value);
  if ((colour.array() < 0.0f).any() || (colour.array() > 1.0f).any()) value.fail("must have components in [0, 1]");
  return colour;
}

// An RGB triple, or one number for grey.
Eigen::Vector3f rgbOrGrey(const JsonValue& value) {
  if (value.isNumber()) return Eigen::Vector3f::Constant(nonNegativeFloat(value));
  const Eigen::Vector3f colour = vector3(value);
  if ((colour.array() < 0.0f).any()) value.fail("must have components >= 0");
  return colour;
}

// A number, or a non-empty array of keyframes.
std::vector<float> keyframeList(const JsonValue& value) {
  if (value.isNumber()) return {toFloat(value)};
  value.requireArray();
  if (value.size() == 0) value.fail("must be a number or a non-empty array of numbers");
  std::vector<float> list;
  for (std::size_t i = 0; i < value.size(); ++i) list.push_back(toFloat(value.at(i)));
  return list;
}

Pose poseOf(const JsonValue& value) {
  value.requireArray();
  if (value.size() != 7) value.fail("must be [tx, ty, tz, qx, qy, qz, qw], got " + std::to_string(value.size()) + " elements");
  float v[7];
  for (std::size_t i = 0; i < 7; ++i) v[i] = toFloat(value.at(i));
  const float norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
  if (!(norm > 1e-6f)) value.fail("has a zero quaternion");
  return poseFromTum(v[0], v[1], v[2], v[3], v[4], v[5], v[6], value.path());
}

std::string nameOf(const JsonValue& value) {
  const std::string name = value.string();
  if (name.empty() || name.size() > 64) value.fail("must be 1 to 64 characters");
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
      value.fail("must hold only letters, digits, '-', '_' and '.' (it names folders), got \"" + name + "\"");
  return name;
}

std::filesystem::path resolve(const std::filesystem::path& folder, const std::string& relative) {
  const std::filesystem::path path(relative);
  return (path.is_absolute() ? path : folder / path).lexically_normal();
}

bool optionalBool(const JsonValue& object, std::string_view key, bool fallback) {
  const auto field = object.optionalField(key);
  return field ? field->boolean() : fallback;
}

void parseJitter(const JsonValue& value, Jitter& jitter) {
  value.requireOnlyKeys({"position_m", "rotation_deg", "period_s"});
  if (auto f = value.optionalField("position_m")) jitter.positionMetres = nonNegativeFloat(*f);
  if (auto f = value.optionalField("rotation_deg")) jitter.rotationDegrees = nonNegativeFloat(*f);
  if (auto f = value.optionalField("period_s")) jitter.periodSeconds = positiveFloat(*f);
}

Trajectory parseTrajectory(const JsonValue& value) {
  value.requireObject();
  const std::string type = value.field("type").string();
  if (type == "orbit") {
    value.requireOnlyKeys({"type", "target", "azimuth_deg", "distance_m", "height_m", "jitter"});
    OrbitTrajectory orbit;
    orbit.target = vector3(value.field("target"));
    orbit.azimuthDegrees = keyframeList(value.field("azimuth_deg"));
    orbit.distanceMetres = keyframeList(value.field("distance_m"));
    for (std::size_t i = 0; i < orbit.distanceMetres.size(); ++i)
      if (!(orbit.distanceMetres[i] > 0.0f)) value.field("distance_m").fail("must be > 0");
    orbit.heightMetres = keyframeList(value.field("height_m"));
    if (auto f = value.optionalField("jitter")) parseJitter(*f, orbit.jitter);
    return orbit;
  }
  if (type == "walk") {
    value.requireOnlyKeys({"type", "waypoints", "look_at", "jitter"});
    WalkTrajectory walk;
    const JsonValue points = value.field("waypoints");
    points.requireArray();
    if (points.size() < 2) points.fail("needs at least two waypoints");
    for (std::size_t i = 0; i < points.size(); ++i) walk.waypoints.push_back(vector3(points.at(i)));
    walk.lookAt = vector3(value.field("look_at"));
    if (auto f = value.optionalField("jitter")) parseJitter(*f, walk.jitter);
    return walk;
  }
  value.field("type").fail("must be \"orbit\" or \"walk\", got \"" + type + "\"");
}

void parseNoise(const JsonValue& value, KinectNoiseParameters& noise) {
  value.requireOnlyKeys({"enabled", "range", "axial", "lateral", "quantisation", "grazing", "shadow", "edge_dropout",
                         "colour", "blur", "exposure"});
  if (!optionalBool(value, "enabled", true)) noise = KinectNoiseParameters::none();
  // Each effect: an object with "enabled" and its parameters, all optional.
  auto section = [&](std::string_view key, bool& enabled, auto&& read) {
    const auto field = value.optionalField(key);
    if (!field) return;
    read(*field);
    enabled = optionalBool(*field, "enabled", enabled);
  };
  section("range", noise.range.enabled, [&](const JsonValue& f) {
    f.requireOnlyKeys({"enabled", "min_m", "max_m"});
    if (auto v = f.optionalField("min_m")) noise.range.minMetres = nonNegativeFloat(*v);
    if (auto v = f.optionalField("max_m")) noise.range.maxMetres = positiveFloat(*v);
  });
  section("axial", noise.axial.enabled, [&](const JsonValue& f) {
    f.requireOnlyKeys({"enabled", "a_m", "b_per_m", "z0_m"});
    if (auto v = f.optionalField("a_m")) noise.axial.a = nonNegativeFloat(*v);
    if (auto v = f.optionalField("b_per_m")) noise.axial.b = nonNegativeFloat(*v);
    if (auto v = f.optionalField("z0_m")) noise.axial.z0 = toFloat(*v);
  });
  section("lateral", noise.lateral.enabled, [&](const JsonValue& f) {
    f.requireOnlyKeys({"enabled", "sigma_px", "angle_px"});
    if (auto v = f.optionalField("sigma_px")) noise.lateral.sigmaPixels = nonNegativeFloat(*v);
    if (auto v = f.optionalField("angle_px")) noise.lateral.angleCoefficientPixels = nonNegativeFloat(*v);
  });
  section("quantisation", noise.quantisation.enabled, [&](const JsonValue& f) {
    f.requireOnlyKeys({"enabled", "steps_per_px", "baseline_m", "focal_px"});
    if (auto v = f.optionalField("steps_per_px")) noise.quantisation.stepsPerPixel = positiveFloat(*v);
    if (auto v = f.optionalField("baseline_m")) noise.quantisation.baselineMetres = positiveFloat(*v);
    if (auto v = f.optionalField("focal_px")) noise.quantisation.focalPixels = positiveFloat(*v);
  });
  section("grazing", noise.grazing.enabled, [&](const JsonValue& f) {
    f.requireOnlyKeys({"enabled", "max_angle_deg"});
    if (auto v = f.optionalField("max_angle_deg")) noise.grazing.maxAngleDegrees = positiveFloat(*v);
  });
  section("shadow", noise.shadow.enabled, [&](const JsonValue& f) {
    f.requireOnlyKeys({"enabled", "baseline_m"});
    if (auto v = f.optionalField("baseline_m")) noise.shadow.baselineMetres = nonNegativeFloat(*v);
  });
  section("edge_dropout", noise.edgeDropout.enabled, [&](const JsonValue& f) {
    f.requireOnlyKeys({"enabled", "radius_px", "probability", "jump_fraction"});
    if (auto v = f.optionalField("radius_px")) noise.edgeDropout.radiusPixels = v->int32(0, 16);
    if (auto v = f.optionalField("probability")) noise.edgeDropout.probability = nonNegativeFloat(*v);
    if (auto v = f.optionalField("jump_fraction")) noise.edgeDropout.jumpFraction = positiveFloat(*v);
  });
  section("colour", noise.colourNoise.enabled, [&](const JsonValue& f) {
    f.requireOnlyKeys({"enabled", "read_sigma", "shot_gain"});
    if (auto v = f.optionalField("read_sigma")) noise.colourNoise.readSigma = nonNegativeFloat(*v);
    if (auto v = f.optionalField("shot_gain")) noise.colourNoise.shotGain = nonNegativeFloat(*v);
  });
  section("blur", noise.blur.enabled, [&](const JsonValue& f) {
    f.requireOnlyKeys({"enabled", "sigma_px"});
    if (auto v = f.optionalField("sigma_px")) noise.blur.sigmaPixels = positiveFloat(*v);
  });
  section("exposure", noise.exposure.enabled, [&](const JsonValue& f) {
    f.requireOnlyKeys({"enabled", "sigma_stops", "period_s"});
    if (auto v = f.optionalField("sigma_stops")) noise.exposure.sigmaStops = nonNegativeFloat(*v);
    if (auto v = f.optionalField("period_s")) noise.exposure.periodSeconds = positiveFloat(*v);
  });
  try {
    noise.validate("noise");
  } catch (const Error& error) {
    value.fail(std::string("is invalid: ") + error.what());
  }
}

SurfaceSpec parseSurface(const JsonValue& value, const std::filesystem::path& folder) {
  value.requireOnlyKeys({"colour", "texture", "texture_file", "tile_m"});
  SurfaceSpec surface;
  if (auto f = value.optionalField("colour")) surface.colour = unitColour(*f);
  if (auto f = value.optionalField("texture")) {
    surface.texture = f->string();
    if (!isProceduralTexture(surface.texture)) {
      std::string list;
      for (const auto& n : proceduralTextureNames()) list += (list.empty() ? "" : ", ") + n;
      f->fail("names no procedural texture (known: " + list + "), got \"" + surface.texture + "\"");
    }
  }
  if (auto f = value.optionalField("texture_file")) {
    surface.textureFile = resolve(folder, f->string());
    std::error_code ec;
    if (!std::filesystem::is_regular_file(surface.textureFile, ec))
      f->fail("names a texture file that does not exist: " + surface.textureFile.string());
  }
  if (auto f = value.optionalField("tile_m")) surface.tileMetres = positiveFloat(*f);
  return surface;
}

RoomSpec parseRoom(const JsonValue& value, const std::filesystem::path& folder) {
  value.requireOnlyKeys({"size_m", "floor", "walls", "ceiling"});
  RoomSpec room;
  room.size = vector3(value.field("size_m"));
  if ((room.size.array() < 0.5f).any() || (room.size.array() > 100.0f).any())
    value.field("size_m").fail("must have edges between 0.5 and 100 m");
  if (auto f = value.optionalField("floor")) room.floor = parseSurface(*f, folder);
  if (auto f = value.optionalField("walls")) room.walls = parseSurface(*f, folder);
  if (auto f = value.optionalField("ceiling")) {
    if (!f->isObject()) {
      room.hasCeiling = f->boolean();
    } else {
      room.ceiling = parseSurface(*f, folder);
    }
  }
  return room;
}

Placement parsePlacement(const JsonValue& value) {
  Placement placement;
  if (auto pose = value.optionalField("pose")) {
    placement.pose = poseOf(*pose);
    for (std::string_view key : {"position", "yaw_deg", "on", "against"})
      if (value.has(key)) value.field(key).fail("cannot be given together with \"pose\"");
  } else {
    placement.position = vector2(value.field("position"));
    if (auto f = value.optionalField("yaw_deg")) placement.yawDegrees = toFloat(*f);
    if (auto f = value.optionalField("on")) placement.on = f->string();
    if (auto f = value.optionalField("against")) {
      placement.against = f->string();
      if (placement.against != "-x" && placement.against != "+x" && placement.against != "-y" &&
          placement.against != "+y")
        f->fail("must be \"-x\", \"+x\", \"-y\" or \"+y\" (a wall), got \"" + placement.against + "\"");
    }
  }
  if (auto f = value.optionalField("scale")) placement.scale = positiveFloat(*f);
  return placement;
}

void requireModel(const JsonValue& value, const std::string& model, const SceneSet& set) {
  if (set.models.count(model) || isProceduralModel(model)) return;
  std::string list;
  for (const auto& [name, spec] : set.models) list += (list.empty() ? "" : ", ") + name;
  for (const auto& name : proceduralModelNames()) list += (list.empty() ? "" : ", ") + name;
  value.fail("names an unknown model \"" + model + "\" (declared or procedural: " + list + ")");
}

ModelSpec parseModel(const JsonValue& value, const std::filesystem::path& modelsFolder) {
  value.requireOnlyKeys({"name", "file", "procedural", "up", "metres_per_unit", "yaw_deg", "height_m", "detail", "seed"});
  ModelSpec model;
  const bool hasFile = value.has("file"), hasProcedural = value.has("procedural");
  if (hasFile == hasProcedural) value.fail("needs exactly one of \"file\" and \"procedural\"");
  if (hasFile) {
    const JsonValue f = value.field("file");
    model.file = resolve(modelsFolder, f.string());
    std::error_code ec;
    if (!std::filesystem::is_regular_file(model.file, ec))
      f.fail("names a mesh file that does not exist: " + model.file.string());
    // glTF is Y-up by specification; other formats say nothing, and our models are Z-up.
    const std::string extension = model.file.extension().string();
    model.frame.up = (extension == ".gltf" || extension == ".glb") ? UpAxis::Y : UpAxis::Z;
  } else {
    const JsonValue f = value.field("procedural");
    model.procedural = f.string();
    if (!isProceduralModel(model.procedural)) {
      std::string list;
      for (const auto& n : proceduralModelNames()) list += (list.empty() ? "" : ", ") + n;
      f.fail("names no procedural model (known: " + list + "), got \"" + model.procedural + "\"");
    }
  }
  if (auto f = value.optionalField("up")) {
    const std::string up = f->string();
    if (up == "y")
      model.frame.up = UpAxis::Y;
    else if (up == "z")
      model.frame.up = UpAxis::Z;
    else
      f->fail("must be \"y\" or \"z\", got \"" + up + "\"");
  }
  if (auto f = value.optionalField("metres_per_unit")) model.frame.metresPerUnit = positiveFloat(*f);
  if (auto f = value.optionalField("yaw_deg")) model.frame.yawRadians = toFloat(*f) * 0.017453292519943295f;
  if (auto f = value.optionalField("height_m")) model.frame.targetHeight = nonNegativeFloat(*f);
  if (auto f = value.optionalField("detail")) model.detail = f->int32(3, 1024);
  if (auto f = value.optionalField("seed")) model.seed = std::uint64_t(f->integer(0, INT64_MAX));
  return model;
}

Scene parseScene(const JsonValue& value, const SceneSet& set, const std::filesystem::path& folder) {
  value.requireOnlyKeys({"name", "room", "ambient", "lights", "props", "objects", "sequences"});
  Scene scene;
  scene.name = nameOf(value.field("name"));
  scene.room = parseRoom(value.field("room"), folder);
  if (auto f = value.optionalField("ambient")) scene.ambient = rgbOrGrey(*f);
  if (auto lights = value.optionalField("lights")) {
    lights->requireArray();
    for (std::size_t i = 0; i < lights->size(); ++i) {
      const JsonValue l = lights->at(i);
      l.requireOnlyKeys({"type", "position", "direction", "intensity", "colour"});
      LightSpec light;
      const std::string type = l.field("type").string();
      if (type == "point") {
        light.kind = LightSpec::Kind::Point;
        light.vector = vector3(l.field("position"));
        if (l.has("direction")) l.field("direction").fail("is for directional lights");
      } else if (type == "directional") {
        light.kind = LightSpec::Kind::Directional;
        light.vector = vector3(l.field("direction"));
        // Kept as written (the builder normalises it), so writing gives the same text back.
        if (!(light.vector.norm() > 1e-6f)) l.field("direction").fail("must not be zero");
        if (l.has("position")) l.field("position").fail("is for point lights");
      } else {
        l.field("type").fail("must be \"point\" or \"directional\", got \"" + type + "\"");
      }
      if (auto f = l.optionalField("intensity")) light.intensity = nonNegativeFloat(*f);
      if (auto f = l.optionalField("colour")) light.colour = rgbOrGrey(*f);
      scene.lights.push_back(light);
    }
  }
  std::set<std::string> propNames;
  if (auto props = value.optionalField("props")) {
    props->requireArray();
    for (std::size_t i = 0; i < props->size(); ++i) {
      const JsonValue p = props->at(i);
      p.requireOnlyKeys({"name", "model", "pose", "position", "yaw_deg", "on", "against", "scale"});
      PropSpec prop;
      prop.name = nameOf(p.field("name"));
      if (!propNames.insert(prop.name).second) p.field("name").fail("repeats the prop name \"" + prop.name + "\"");
      prop.model = p.field("model").string();
      requireModel(p.field("model"), prop.model, set);
      prop.placement = parsePlacement(p);
      if (prop.placement.on != "floor" && (!propNames.count(prop.placement.on) || prop.placement.on == prop.name))
        p.field("on").fail("must be \"floor\" or the name of an earlier prop, got \"" + prop.placement.on + "\"");
      scene.props.push_back(std::move(prop));
    }
  }
  std::set<int> ids;
  const JsonValue objects = value.field("objects");
  objects.requireArray();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const JsonValue o = objects.at(i);
    o.requireOnlyKeys({"id", "class", "model", "pose", "position", "yaw_deg", "on", "against", "scale"});
    ObjectSpec object;
    object.id = o.field("id").int32(1, 65535);
    if (!ids.insert(object.id).second) o.field("id").fail("repeats the instance id " + std::to_string(object.id));
    object.classId = o.field("class").int32(1, 65535);
    object.model = o.field("model").string();
    requireModel(o.field("model"), object.model, set);
    object.placement = parsePlacement(o);
    if (object.placement.on != "floor" && !propNames.count(object.placement.on))
      o.field("on").fail("must be \"floor\" or the name of a prop, got \"" + object.placement.on + "\"");
    scene.objects.push_back(std::move(object));
  }
  std::set<std::string> sequenceNames;
  const JsonValue sequences = value.field("sequences");
  sequences.requireArray();
  if (sequences.size() == 0) sequences.fail("must hold at least one sequence");
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    const JsonValue s = sequences.at(i);
    s.requireOnlyKeys({"name", "frames", "duration_s", "trajectory"});
    SequenceSpec sequence;
    sequence.name = nameOf(s.field("name"));
    if (!sequenceNames.insert(sequence.name).second)
      s.field("name").fail("repeats the sequence name \"" + sequence.name + "\"");
    sequence.frames = s.field("frames").int32(1, 1000000);
    if (auto f = s.optionalField("duration_s")) sequence.durationSeconds = double(positiveFloat(*f));
    sequence.trajectory = parseTrajectory(s.field("trajectory"));
    scene.sequences.push_back(std::move(sequence));
  }
  return scene;
}

// ---- writing ----

void writeVector(JsonWriter& w, const Eigen::Vector3f& v) {
  w.beginArray();
  for (int k = 0; k < 3; ++k) w.value(v[k]);
  w.endArray();
}

void writeList(JsonWriter& w, const std::vector<float>& values) {
  w.beginArray();
  for (float v : values) w.value(v);
  w.endArray();
}

void writeJitter(JsonWriter& w, const Jitter& jitter) {
  w.key("jitter");
  w.beginObject();
  w.field("position_m", jitter.positionMetres);
  w.field("rotation_deg", jitter.rotationDegrees);
  w.field("period_s", jitter.periodSeconds);
  w.endObject();
}

void writeSurface(JsonWriter& w, const SurfaceSpec& surface) {
  w.beginObject();
  w.key("colour");
  writeVector(w, surface.colour);
  if (!surface.texture.empty()) {
    w.field("texture", surface.texture);
  }
  if (!surface.textureFile.empty()) {
    w.field("texture_file", surface.textureFile.string());
  }
  w.field("tile_m", surface.tileMetres);
  w.endObject();
}

void writePlacement(JsonWriter& w, const Placement& placement) {
  if (placement.pose) {
    w.key("pose");
    w.beginArray();
    for (float v : poseToTum(*placement.pose)) w.value(v);
    w.endArray();
  } else {
    w.key("position");
    w.beginArray();
    w.value(placement.position.x());
    w.value(placement.position.y());
    w.endArray();
    w.field("yaw_deg", placement.yawDegrees);
    w.field("on", placement.on);
    if (!placement.against.empty()) {
      w.field("against", placement.against);
    }
  }
  w.field("scale", placement.scale);
}

void writeNoise(JsonWriter& w, const KinectNoiseParameters& n) {
  auto section = [&](const char* name, bool enabled) {
    w.key(name);
    w.beginObject();
    w.field("enabled", enabled);
  };
  auto field = [&](const char* name, auto value) {
    w.key(name);
    w.value(value);
  };
  w.beginObject();
  section("range", n.range.enabled);
  field("min_m", n.range.minMetres);
  field("max_m", n.range.maxMetres);
  w.endObject();
  section("axial", n.axial.enabled);
  field("a_m", n.axial.a);
  field("b_per_m", n.axial.b);
  field("z0_m", n.axial.z0);
  w.endObject();
  section("lateral", n.lateral.enabled);
  field("sigma_px", n.lateral.sigmaPixels);
  field("angle_px", n.lateral.angleCoefficientPixels);
  w.endObject();
  section("quantisation", n.quantisation.enabled);
  field("steps_per_px", n.quantisation.stepsPerPixel);
  field("baseline_m", n.quantisation.baselineMetres);
  field("focal_px", n.quantisation.focalPixels);
  w.endObject();
  section("grazing", n.grazing.enabled);
  field("max_angle_deg", n.grazing.maxAngleDegrees);
  w.endObject();
  section("shadow", n.shadow.enabled);
  field("baseline_m", n.shadow.baselineMetres);
  w.endObject();
  section("edge_dropout", n.edgeDropout.enabled);
  field("radius_px", n.edgeDropout.radiusPixels);
  field("probability", n.edgeDropout.probability);
  field("jump_fraction", n.edgeDropout.jumpFraction);
  w.endObject();
  section("colour", n.colourNoise.enabled);
  field("read_sigma", n.colourNoise.readSigma);
  field("shot_gain", n.colourNoise.shotGain);
  w.endObject();
  section("blur", n.blur.enabled);
  field("sigma_px", n.blur.sigmaPixels);
  w.endObject();
  section("exposure", n.exposure.enabled);
  field("sigma_stops", n.exposure.sigmaStops);
  field("period_s", n.exposure.periodSeconds);
  w.endObject();
  w.endObject();
}

}  // namespace

std::size_t SceneSet::sequenceCount() const {
  std::size_t count = 0;
  for (const Scene& scene : scenes) count += scene.sequences.size();
  return count;
}

std::int64_t SceneSet::frameCount() const {
  std::int64_t count = 0;
  for (const Scene& scene : scenes)
    for (const SequenceSpec& sequence : scene.sequences) count += sequence.frames;
  return count;
}

SceneSet parseSceneJson(std::string_view text, const std::string& name, const std::filesystem::path& folder) {
  const io::JsonDocument document = io::JsonDocument::parse(text, name);
  const JsonValue root = document.root();
  root.requireOnlyKeys({"version", "seed", "models_dir", "camera", "noise", "models", "scenes"});
  if (auto f = root.optionalField("version"); f && f->int32() != kFormatVersion)
    f->fail("must be " + std::to_string(kFormatVersion) + " (this build reads scene format version " +
            std::to_string(kFormatVersion) + ")");
  SceneSet set;
  if (auto f = root.optionalField("seed")) set.seed = std::uint64_t(f->integer(0, INT64_MAX));
  // Relative model files are found in models_dir (itself relative to the scene file's
  // folder), or beside the scene file when there is none.
  std::filesystem::path modelFiles = folder;
  if (auto f = root.optionalField("models_dir"); f && !f->string().empty()) {
    set.modelsFolder = resolve(folder, f->string());
    modelFiles = set.modelsFolder;
  }
  if (auto f = root.optionalField("camera")) {
    f->requireOnlyKeys({"fx", "fy", "cx", "cy", "width", "height"});
    Intrinsics& k = set.camera;
    k.fx = positiveFloat(f->field("fx"));
    k.fy = positiveFloat(f->field("fy"));
    k.cx = toFloat(f->field("cx"));
    k.cy = toFloat(f->field("cy"));
    k.width = f->field("width").int32(1, 16384);
    k.height = f->field("height").int32(1, 16384);
  }
  if (auto f = root.optionalField("noise")) parseNoise(*f, set.noise);
  if (auto models = root.optionalField("models")) {
    models->requireArray();
    for (std::size_t i = 0; i < models->size(); ++i) {
      const JsonValue m = models->at(i);
      m.requireObject();
      const JsonValue nameField = m.field("name");
      const std::string modelName = nameOf(nameField);
      if (set.models.count(modelName)) nameField.fail("repeats the model name \"" + modelName + "\"");
      set.models.emplace(modelName, parseModel(m, modelFiles));
    }
  }
  const JsonValue scenes = root.field("scenes");
  scenes.requireArray();
  if (scenes.size() == 0) scenes.fail("must hold at least one scene");
  std::set<std::string> sceneNames;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    Scene scene = parseScene(scenes.at(i), set, modelFiles);
    if (!sceneNames.insert(scene.name).second)
      scenes.at(i).field("name").fail("repeats the scene name \"" + scene.name + "\"");
    set.scenes.push_back(std::move(scene));
  }
  return set;
}

SceneSet readSceneFile(const std::filesystem::path& path) {
  return parseSceneJson(io::readFileText(path), path.string(), path.parent_path());
}

std::string sceneToJson(const SceneSet& set) {
  JsonWriter w;
  w.beginObject();
  w.field("version", kFormatVersion);
  w.field("seed", std::int64_t(set.seed));
  w.field("models_dir", set.modelsFolder.string());
  w.key("camera");
  w.beginObject();
  io::writeIntrinsicsFields(w, set.camera);
  w.endObject();
  w.key("noise");
  writeNoise(w, set.noise);
  w.key("models");
  w.beginArray();
  for (const auto& [name, model] : set.models) {
    w.beginObject();
    w.field("name", name);
    if (!model.file.empty()) {
      w.field("file", model.file.string());
    } else {
      w.field("procedural", model.procedural);
      w.field("detail", model.detail);
      w.field("seed", std::int64_t(model.seed));
    }
    w.field("up", model.frame.up == UpAxis::Y ? "y" : "z");
    w.field("metres_per_unit", model.frame.metresPerUnit);
    w.field("yaw_deg", model.frame.yawRadians / 0.017453292519943295f);
    w.field("height_m", model.frame.targetHeight);
    w.endObject();
  }
  w.endArray();
  w.key("scenes");
  w.beginArray();
  for (const Scene& scene : set.scenes) {
    w.beginObject();
    w.field("name", scene.name);
    w.key("room");
    w.beginObject();
    w.key("size_m");
    writeVector(w, scene.room.size);
    w.key("floor");
    writeSurface(w, scene.room.floor);
    w.key("walls");
    writeSurface(w, scene.room.walls);
    w.key("ceiling");
    if (scene.room.hasCeiling)
      writeSurface(w, scene.room.ceiling);
    else
      w.value(false);
    w.endObject();
    w.key("ambient");
    writeVector(w, scene.ambient);
    w.key("lights");
    w.beginArray();
    for (const LightSpec& light : scene.lights) {
      w.beginObject();
      w.field("type", light.kind == LightSpec::Kind::Point ? "point" : "directional");
      w.key(light.kind == LightSpec::Kind::Point ? "position" : "direction");
      writeVector(w, light.vector);
      w.field("intensity", light.intensity);
      w.key("colour");
      writeVector(w, light.colour);
      w.endObject();
    }
    w.endArray();
    w.key("props");
    w.beginArray();
    for (const PropSpec& prop : scene.props) {
      w.beginObject();
      w.field("name", prop.name);
      w.field("model", prop.model);
      writePlacement(w, prop.placement);
      w.endObject();
    }
    w.endArray();
    w.key("objects");
    w.beginArray();
    for (const ObjectSpec& object : scene.objects) {
      w.beginObject();
      w.field("id", object.id);
      w.field("class", object.classId);
      w.field("model", object.model);
      writePlacement(w, object.placement);
      w.endObject();
    }
    w.endArray();
    w.key("sequences");
    w.beginArray();
    for (const SequenceSpec& sequence : scene.sequences) {
      w.beginObject();
      w.field("name", sequence.name);
      w.field("frames", sequence.frames);
      w.field("duration_s", float(sequence.durationSeconds));
      w.key("trajectory");
      w.beginObject();
      if (const auto* orbit = std::get_if<OrbitTrajectory>(&sequence.trajectory)) {
        w.field("type", "orbit");
        w.key("target");
        writeVector(w, orbit->target);
        w.key("azimuth_deg");
        writeList(w, orbit->azimuthDegrees);
        w.key("distance_m");
        writeList(w, orbit->distanceMetres);
        w.key("height_m");
        writeList(w, orbit->heightMetres);
        writeJitter(w, orbit->jitter);
      } else {
        const auto& walk = std::get<WalkTrajectory>(sequence.trajectory);
        w.field("type", "walk");
        w.key("waypoints");
        w.beginArray();
        for (const Eigen::Vector3f& p : walk.waypoints) writeVector(w, p);
        w.endArray();
        w.key("look_at");
        writeVector(w, walk.lookAt);
        writeJitter(w, walk.jitter);
      }
      w.endObject();
      w.endObject();
    }
    w.endArray();
    w.endObject();
  }
  w.endArray();
  w.endObject();
  return w.text();
}

}  // namespace hf::synth
