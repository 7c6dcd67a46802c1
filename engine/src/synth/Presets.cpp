#include "hf/synth/Presets.h"

#include <algorithm>
#include <cmath>
#include <system_error>

#include "hf/core/Error.h"
#include "hf/core/Random.h"
#include "hf/synth/MeshLoader.h"

namespace hf::synth {
namespace {

constexpr std::uint32_t kStreamLayout = 0x9E5E7u;
constexpr float kTargetHeight = 0.45f;  // orbit target: about seat height

// A model role of the presets: the shared model file when present, else a procedural one.
struct Role {
  const char* name;
  const char* file;  // relative to the models folder; null: procedural only
  UpAxis up;
  float yawDegrees;    // turns the model's front to +x
  float heightMetres;  // > 0: rescale (Kenney models are not in metres)
  const char* procedural;
};

// glTF assets face +z, which the Y-up conversion turns to -y: a yaw of 90° faces them +x.
constexpr Role kRoles[] = {
    {"chair-dining", "chair2_dining_WoodenChair/meshes/WoodenChair.obj", UpAxis::Z, 90.0f, 0.0f, "dining-chair"},
    {"chair-office", "chair1_office_OfficeChairBlack/meshes/OfficeChairBlack.obj", UpAxis::Z, 0.0f, 0.0f, "office-chair"},
    {"chair-upholstered", "chair4_SheenChair/glTF/SheenChair.gltf", UpAxis::Y, 90.0f, 0.0f, "armchair"},
    {"table", "bg2_polyhaven_wooden_table_02/wooden_table_02_1k.gltf", UpAxis::Y, 0.0f, 0.0f, "table"},
    {"cabinet", "bg4_polyhaven_painted_wooden_cabinet/painted_wooden_cabinet_1k.gltf", UpAxis::Y, 90.0f, 0.0f, "cabinet"},
    {"stool", "chair6_stool_polyhaven_painted_wooden_stool/painted_wooden_stool_1k.gltf", UpAxis::Y, 0.0f, 0.0f, "bin"},
    {"tea-set", "obj4_polyhaven_tea_set_01/tea_set_01_1k.gltf", UpAxis::Y, 0.0f, 0.0f, "bottle"},
    {"bottle", "obj5_khronos_WaterBottle/glTF/WaterBottle.gltf", UpAxis::Y, 0.0f, 0.0f, "bottle"},
    {"bookcase", "bg7_kenney_room_kit/bookcaseOpen.glb", UpAxis::Y, 90.0f, 1.9f, "bookcase"},
    {"sofa", "bg7_kenney_room_kit/loungeSofa.glb", UpAxis::Y, 90.0f, 0.85f, "cabinet"},
    {"plant", "bg7_kenney_room_kit/pottedPlant.glb", UpAxis::Y, 0.0f, 1.1f, "plant"},
    {"lamp", "bg7_kenney_room_kit/lampRoundFloor.glb", UpAxis::Y, 0.0f, 1.6f, "floor-lamp"},
    {"box", nullptr, UpAxis::Z, 0.0f, 0.0f, "cardboard-box"},
    {"bin", nullptr, UpAxis::Z, 0.0f, 0.0f, "bin"},
    {"ball", nullptr, UpAxis::Z, 0.0f, 0.0f, "ball"},
};

// Whether the folder has the role's model file (declareModels and missingModelFiles agree by this).
bool hasModelFile(const std::filesystem::path& modelsFolder, const Role& role) {
  std::error_code ec;
  return role.file && std::filesystem::is_regular_file(modelsFolder / role.file, ec);
}

void declareModels(SceneSet& set, const std::filesystem::path& modelsFolder) {
  set.modelsFolder = modelsFolder;
  const bool files = !modelsFolder.empty() && meshFilesSupported();
  for (const Role& role : kRoles) {
    ModelSpec spec;
    if (files && hasModelFile(modelsFolder, role)) {
      spec.file = (modelsFolder / role.file).lexically_normal();
      spec.frame.up = role.up;
      spec.frame.yawRadians = role.yawDegrees * 0.017453292519943295f;
      spec.frame.targetHeight = role.heightMetres;
    } else {
      spec.procedural = role.procedural;
    }
    set.models.emplace(role.name, spec);
  }
}

SurfaceSpec surface(const char* texture, Eigen::Vector3f colour, float tile) {
  SurfaceSpec s;
  s.texture = texture;
  s.colour = colour;
  s.tileMetres = tile;
  return s;
}

LightSpec pointLight(Eigen::Vector3f position, float intensity, Eigen::Vector3f colour) {
  LightSpec light;
  light.kind = LightSpec::Kind::Point;
  light.vector = position;
  light.intensity = intensity;
  light.colour = colour;
  return light;
}

LightSpec directionalLight(Eigen::Vector3f direction, float intensity, Eigen::Vector3f colour) {
  LightSpec light;
  light.kind = LightSpec::Kind::Directional;
  light.vector = direction.normalized();
  light.intensity = intensity;
  light.colour = colour;
  return light;
}

PropSpec prop(const std::string& name, const std::string& model, Eigen::Vector2f position, const std::string& against,
              float yaw = 0.0f) {
  PropSpec p;
  p.name = name;
  p.model = model;
  p.placement.position = position;
  p.placement.against = against;
  p.placement.yawDegrees = yaw;
  return p;
}

// The three rooms: two for training, one for testing (thesis §6.1–6.2).
Scene lounge() {
  Scene scene;
  scene.room.size = {7.6f, 7.6f, 2.8f};
  scene.room.floor = surface("planks", {0.56f, 0.38f, 0.23f}, 2.0f);
  scene.room.walls = surface("plaster", {0.86f, 0.83f, 0.76f}, 2.5f);
  scene.room.ceiling = surface("plaster", {0.93f, 0.93f, 0.91f}, 3.0f);
  scene.ambient = Eigen::Vector3f(0.2f, 0.2f, 0.21f);
  scene.lights = {pointLight({-1.3f, -1.0f, 2.6f}, 2.2f, {1.0f, 0.93f, 0.82f}),
                  pointLight({1.5f, 1.3f, 2.6f}, 2.0f, {1.0f, 0.93f, 0.82f}),
                  directionalLight({-0.4f, 0.6f, -0.7f}, 0.3f, {0.9f, 0.95f, 1.0f})};
  scene.props = {prop("bookcase", "bookcase", {0, 1.2f}, "-x"),  prop("sofa", "sofa", {-0.6f, 0}, "+y"),
                 prop("cabinet", "cabinet", {0, -1.1f}, "+x"),   prop("plant", "plant", {2.6f, 0}, "-y"),
                 prop("lamp", "lamp", {-2.6f, 0}, "-y"),         prop("box", "box", {0, 2.6f}, "+x", 20.0f),
                 prop("bin", "bin", {0, -2.6f}, "-x")};
  return scene;
}

Scene office() {
  Scene scene;
  scene.room.size = {7.6f, 7.8f, 3.0f};
  scene.room.floor = surface("carpet", {0.4f, 0.43f, 0.48f}, 1.0f);
  scene.room.walls = surface("plaster", {0.74f, 0.8f, 0.84f}, 2.5f);
  scene.room.ceiling = surface("tiles", {0.9f, 0.9f, 0.9f}, 2.4f);
  scene.ambient = Eigen::Vector3f(0.24f, 0.24f, 0.25f);
  scene.lights = {pointLight({-1.5f, 0.0f, 2.8f}, 2.4f, {0.95f, 0.97f, 1.0f}),
                  pointLight({1.5f, 0.0f, 2.8f}, 2.4f, {0.95f, 0.97f, 1.0f})};
  scene.props = {prop("desk", "table", {1.2f, 0}, "+y"),          prop("cabinet", "cabinet", {0, -1.6f}, "-x"),
                 prop("bookcase", "bookcase", {-1.2f, 0}, "-y"),  prop("plant", "plant", {0, 2.4f}, "+x"),
                 prop("bin", "bin", {-2.4f, 0}, "+y"),            prop("lamp", "lamp", {0, 1.2f}, "-x"),
                 prop("box", "box", {2.3f, 0}, "-y", -15.0f)};
  return scene;
}

Scene kitchen() {
  Scene scene;
  scene.room.size = {8.0f, 8.0f, 2.7f};
  scene.room.floor = surface("tiles", {0.8f, 0.78f, 0.74f}, 1.2f);
  scene.room.walls = surface("plaster", {0.92f, 0.86f, 0.72f}, 2.5f);
  scene.room.ceiling = surface("plaster", {0.94f, 0.94f, 0.92f}, 3.0f);
  scene.ambient = Eigen::Vector3f(0.22f, 0.21f, 0.2f);
  scene.lights = {pointLight({0.0f, 0.0f, 2.5f}, 2.6f, {1.0f, 0.95f, 0.86f}),
                  pointLight({-2.0f, 2.0f, 2.5f}, 1.6f, {1.0f, 0.95f, 0.86f}),
                  directionalLight({0.5f, -0.5f, -0.6f}, 0.35f, {0.92f, 0.96f, 1.0f})};
  scene.props = {prop("cabinet", "cabinet", {0, 1.5f}, "-x"),   prop("bookcase", "bookcase", {0, -1.5f}, "+x"),
                 prop("sofa", "sofa", {0.5f, 0}, "-y"),          prop("plant", "plant", {-2.8f, 0}, "+y"),
                 prop("lamp", "lamp", {2.8f, 0}, "+y")};
  return scene;
}

OrbitTrajectory testOrbit(CounterRng& rng) {
  OrbitTrajectory orbit;
  orbit.target = {0.0f, 0.0f, kTargetHeight};
  const float start = rng.uniform(0.0f, 360.0f), sweep = rng.uniform(100.0f, 150.0f);
  orbit.azimuthDegrees = {start, start + 0.5f * sweep, start + sweep};
  orbit.distanceMetres = {rng.uniform(2.3f, 2.9f), rng.uniform(2.2f, 2.6f), rng.uniform(2.5f, 3.0f)};
  orbit.heightMetres = {rng.uniform(1.3f, 1.6f), rng.uniform(1.3f, 1.6f), rng.uniform(1.3f, 1.6f)};
  return orbit;
}

// Test scene `k` of chairs-test: a few chairs (class 1 only in the first two) close
// together, some around a table, with clutter; rejection-sampled footprints never overlap.
Scene testScene(int k, std::uint64_t seed) {
  Scene scene = kitchen();
  scene.name = "test" + std::to_string(k + 1);
  CounterRng rng(seed, kStreamLayout, std::uint64_t(k));
  struct Footprint {
    Eigen::Vector2f centre;
    float radius;
  };
  std::vector<Footprint> taken;
  auto free = [&](Eigen::Vector2f p, float r) {
    for (const Footprint& f : taken)
      if ((f.centre - p).norm() < f.radius + r + 0.03f) return false;
    return true;
  };
  auto sample = [&](float r, float maxDistance) -> std::optional<Eigen::Vector2f> {
    for (int attempt = 0; attempt < 200; ++attempt) {
      const float a = rng.uniform(0.0f, 6.2831853f), d = maxDistance * std::sqrt(rng.uniform());
      const Eigen::Vector2f p(d * std::cos(a), d * std::sin(a));
      if (free(p, r)) return p;
    }
    return std::nullopt;
  };
  const bool withTable = k < 2 || k % 2 == 1;
  Eigen::Vector2f tableCentre(0.0f, 0.0f);
  if (withTable) {
    tableCentre = Eigen::Vector2f(rng.uniform(-0.3f, 0.3f), rng.uniform(-0.3f, 0.3f));
    PropSpec table = prop("table", "table", tableCentre, "", rng.uniform(0.0f, 180.0f));
    scene.props.push_back(table);
    taken.push_back({tableCentre, 0.62f});
    PropSpec onTable = prop(k % 3 == 0 ? "tea-set" : "bottle", k % 3 == 0 ? "tea-set" : "bottle",
                            tableCentre + Eigen::Vector2f(rng.uniform(-0.1f, 0.1f), rng.uniform(-0.1f, 0.1f)), "",
                            table.placement.yawDegrees);
    onTable.placement.on = "table";
    scene.props.push_back(onTable);
  }
  const float chairRadius[4] = {0.0f, 0.3f, 0.42f, 0.45f};
  const char* chairModel[4] = {"", "chair-dining", "chair-office", "chair-upholstered"};
  const int chairs = k < 2 ? 3 + int(rng.below(2)) : 4 + int(rng.below(2));
  for (int j = 0; j < chairs; ++j) {
    const int cls = k < 2 ? 1 : 1 + (k + j) % 3;
    const auto p = sample(chairRadius[cls], 1.25f);
    if (!p) continue;
    taken.push_back({*p, chairRadius[cls]});
    ObjectSpec object;
    object.id = j + 1;
    object.classId = cls;
    object.model = chairModel[cls];
    object.placement.position = *p;
    // Chairs near the table face it (front is +x), the others stand anyhow.
    const Eigen::Vector2f toTable = tableCentre - *p;
    const float facing = std::atan2(toTable.y(), toTable.x()) * 57.29578f;
    object.placement.yawDegrees = withTable && toTable.norm() < 1.2f ? facing + rng.uniform(-25.0f, 25.0f)
                                                                       : rng.uniform(0.0f, 360.0f);
    scene.objects.push_back(object);
  }
  const char* clutter[3] = {"box", "stool", "ball"};
  for (int j = 0; j < 2; ++j) {
    const char* model = clutter[(k + j) % 3];
    const auto p = sample(0.3f, 1.5f);
    if (!p) continue;
    taken.push_back({*p, 0.3f});
    scene.props.push_back(prop(std::string(model) + std::to_string(j), model, *p, "", rng.uniform(0.0f, 360.0f)));
  }
  SequenceSpec sequence;
  sequence.name = "video";
  sequence.durationSeconds = 12.0;
  sequence.trajectory = testOrbit(rng);
  scene.sequences.push_back(sequence);
  return scene;
}

Scene tinyScene() {
  Scene scene;
  scene.name = "tiny";
  scene.room.size = {4.6f, 4.6f, 2.6f};
  scene.room.floor = surface("planks", {0.56f, 0.38f, 0.23f}, 2.0f);
  scene.room.walls = surface("plaster", {0.86f, 0.83f, 0.76f}, 2.5f);
  scene.room.ceiling = surface("plaster", {0.93f, 0.93f, 0.91f}, 3.0f);
  scene.lights = {pointLight({0.5f, 0.5f, 2.4f}, 2.5f, {1.0f, 0.95f, 0.88f})};
  scene.props = {prop("table", "table", {0.6f, 0}, "+y"), prop("box", "box", {0, -1.0f}, "-x", 15.0f)};
  ObjectSpec a;
  a.id = 1;
  a.classId = 1;
  a.model = "chair-dining";
  a.placement.position = {0.35f, 0.2f};
  a.placement.yawDegrees = 30.0f;
  ObjectSpec b;
  b.id = 2;
  b.classId = 2;
  b.model = "chair-office";
  b.placement.position = {-0.5f, -0.45f};
  b.placement.yawDegrees = -60.0f;
  scene.objects = {a, b};
  SequenceSpec orbit;
  orbit.name = "orbit";
  orbit.durationSeconds = 1.0;
  OrbitTrajectory o;
  o.target = {0.0f, 0.0f, kTargetHeight};
  o.azimuthDegrees = {-20.0f, 40.0f};
  o.distanceMetres = {2.0f};
  o.heightMetres = {1.3f};
  orbit.trajectory = o;
  SequenceSpec walk;
  walk.name = "walk";
  walk.durationSeconds = 1.0;
  WalkTrajectory w;
  w.waypoints = {{1.6f, -1.5f, 1.4f}, {1.7f, 1.2f, 1.2f}};
  w.lookAt = {0.0f, 0.0f, kTargetHeight};
  walk.trajectory = w;
  scene.sequences = {orbit, walk};
  return scene;
}

Intrinsics cameraOf(const PresetOptions& options, int defaultWidth, int defaultHeight) {
  const int width = options.width > 0 ? options.width : defaultWidth;
  const int height = options.height > 0 ? options.height : defaultHeight;
  HF_REQUIRE(width >= 8 && height >= 6 && width <= 8192 && height <= 8192,
             "preset image size must be between 8x6 and 8192x8192, got " + std::to_string(width) + "x" +
                 std::to_string(height));
  return Intrinsics::kinectV1().resized(width, height);
}

}  // namespace

const std::vector<std::string>& presetNames() {
  static const std::vector<std::string> names{"chairs-train", "chairs-test", "tiny"};
  return names;
}

int presetDefaultFrames(const std::string& name) {
  if (name == "chairs-train") return 20;
  if (name == "chairs-test") return 60;
  if (name == "tiny") return 3;
  throw Error("unknown preset \"" + name + "\" (known: chairs-train, chairs-test, tiny)");
}

SceneSet makePreset(const std::string& name, const PresetOptions& options) {
  const int frames = options.frames > 0 ? options.frames : presetDefaultFrames(name);
  HF_REQUIRE(frames <= 100000, "frames per sequence must be at most 100000, got " + std::to_string(frames));
  SceneSet set;
  set.seed = options.seed;
  if (name == "tiny") {
    set.camera = cameraOf(options, 80, 60);
    declareModels(set, {});  // always procedural: unit tests must not depend on model files
    set.scenes.push_back(tinyScene());
  } else if (name == "chairs-train") {
    set.camera = cameraOf(options, 640, 480);
    declareModels(set, options.modelsFolder);
    const char* chairs[3] = {"chair-dining", "chair-office", "chair-upholstered"};
    int room = 0;
    for (Scene (*makeRoom)() : {lounge, office}) {
      ++room;
      for (int cls = 1; cls <= 3; ++cls) {
        Scene scene = makeRoom();
        scene.name = std::string(room == 1 ? "lounge" : "office") + "-class" + std::to_string(cls);
        CounterRng rng(options.seed, kStreamLayout + 1, std::uint64_t(room * 8 + cls));
        ObjectSpec chair;
        chair.id = 1;
        chair.classId = cls;
        chair.model = chairs[cls - 1];
        chair.placement.yawDegrees = rng.uniform(0.0f, 360.0f);
        scene.objects.push_back(chair);
        for (const ProtocolVideo& video :
             thesisProtocol({0.0f, 0.0f, kTargetHeight}, rng.uniform(0.0f, 90.0f), options.seed + std::uint64_t(room * 8 + cls))) {
          SequenceSpec sequence;
          sequence.name = video.name;
          sequence.durationSeconds = 10.0;
          sequence.trajectory = video.orbit;
          scene.sequences.push_back(sequence);
        }
        set.scenes.push_back(std::move(scene));
      }
    }
  } else if (name == "chairs-test") {
    set.camera = cameraOf(options, 640, 480);
    declareModels(set, options.modelsFolder);
    for (int k = 0; k < 8; ++k) set.scenes.push_back(testScene(k, options.seed));
  } else {
    presetDefaultFrames(name);  // throws, naming the presets
  }
  for (Scene& scene : set.scenes)
    for (SequenceSpec& sequence : scene.sequences) sequence.frames = frames;
  return set;
}

std::vector<std::filesystem::path> missingModelFiles(const std::filesystem::path& modelsFolder) {
  std::vector<std::filesystem::path> missing;
  for (const Role& role : kRoles)
    if (role.file && !hasModelFile(modelsFolder, role)) missing.emplace_back(role.file);
  return missing;
}

std::optional<std::filesystem::path> findSharedModels(const std::vector<std::filesystem::path>& startFolders) {
  for (const std::filesystem::path& start : startFolders) {
    std::error_code ec;
    std::filesystem::path folder = std::filesystem::absolute(start, ec);
    if (ec) continue;
    for (int depth = 0; depth < 12 && !folder.empty(); ++depth) {
      const std::filesystem::path candidate = folder / ".." / "shared" / "data" / "models";
      if (std::filesystem::is_directory(candidate, ec)) return std::filesystem::weakly_canonical(candidate, ec);
      if (folder == folder.parent_path()) break;
      folder = folder.parent_path();
    }
  }
  return std::nullopt;
}

}  // namespace hf::synth
