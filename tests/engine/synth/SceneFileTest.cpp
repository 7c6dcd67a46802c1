// Scene files: round trips and errors that name the file and the field.

#include <gtest/gtest.h>

#include <fstream>

#include "TestSupport.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SceneFile.h"

namespace hf::synth {
namespace {

const char* kMinimal = R"({
  "version": 1, "seed": 3,
  "models": [{"name": "chair", "procedural": "dining-chair"}],
  "scenes": [{
    "name": "room",
    "room": {"size_m": [5, 5, 2.6], "floor": {"texture": "planks", "colour": [0.5, 0.4, 0.3]}},
    "objects": [{"id": 1, "class": 1, "model": "chair", "position": [0, 0], "yaw_deg": 30}],
    "sequences": [{"name": "a", "frames": 2,
                   "trajectory": {"type": "orbit", "target": [0, 0, 0.4], "azimuth_deg": [0, 30],
                                  "distance_m": 2, "height_m": 1.3}}]
  }]
})";

std::string errorOf(const std::string& text, const std::filesystem::path& folder = ".") {
  try {
    parseSceneJson(text, "bad.json", folder);
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(SceneFile, ParsesAMinimalSceneWithDefaults) {
  const SceneSet set = parseSceneJson(kMinimal, "minimal.json", ".");
  ASSERT_EQ(set.scenes.size(), 1u);
  EXPECT_EQ(set.seed, 3u);
  EXPECT_EQ(set.camera, Intrinsics::kinectV1());
  EXPECT_EQ(set.scenes[0].objects[0].placement.yawDegrees, 30.0f);
  EXPECT_EQ(set.frameCount(), 2);
  EXPECT_TRUE(set.noise.axial.enabled);
}

TEST(SceneFile, WritingAndParsingGivesTheSameSceneBack) {
  for (const std::string& preset : presetNames()) {
    const SceneSet set = makePreset(preset, PresetOptions{});
    const std::string text = sceneToJson(set);
    const SceneSet again = parseSceneJson(text, preset + ".json", ".");
    EXPECT_EQ(sceneToJson(again), text) << preset;
  }
}

TEST(SceneFile, MissingMeshFileNamesTheFileAndTheField) {
  const std::string text = replaced(kMinimal, R"("procedural": "dining-chair")", R"("file": "no/such/chair.obj")");
  const std::string error = errorOf(text);
  EXPECT_NE(error.find("bad.json"), std::string::npos) << error;
  EXPECT_NE(error.find("models[0].file"), std::string::npos) << error;
  EXPECT_NE(error.find("chair.obj"), std::string::npos) << error;
}

TEST(SceneFile, UnknownKeyNamesTheFileAndTheField) {
  const std::string error = errorOf(replaced(kMinimal, R"("yaw_deg": 30)", R"("yaw_deg": 30, "colour": [1, 0, 0])"));
  EXPECT_NE(error.find("bad.json"), std::string::npos) << error;
  EXPECT_NE(error.find("scenes[0].objects[0].colour"), std::string::npos) << error;
}

TEST(SceneFile, WrongTypeNamesTheFileAndTheField) {
  const std::string error = errorOf(replaced(kMinimal, R"("frames": 2)", R"("frames": "two")"));
  EXPECT_NE(error.find("bad.json"), std::string::npos) << error;
  EXPECT_NE(error.find("scenes[0].sequences[0].frames"), std::string::npos) << error;
  const std::string colour = errorOf(replaced(kMinimal, R"("colour": [0.5, 0.4, 0.3])", R"("colour": "red")"));
  EXPECT_NE(colour.find("scenes[0].room.floor.colour"), std::string::npos) << colour;
}

TEST(SceneFile, NanPoseNamesTheFileAndTheField) {
  const std::string text = replaced(kMinimal, R"("position": [0, 0], "yaw_deg": 30)", R"("pose": [0, 0, 0, NaN, 0, 0, 1])");
  const std::string error = errorOf(text);
  EXPECT_NE(error.find("bad.json"), std::string::npos) << error;
  EXPECT_NE(error.find("scenes[0].objects[0].pose[3]"), std::string::npos) << error;
  const std::string zero = errorOf(replaced(kMinimal, R"("position": [0, 0], "yaw_deg": 30)", R"("pose": [0, 0, 0, 0, 0, 0, 0])"));
  EXPECT_NE(zero.find("scenes[0].objects[0].pose"), std::string::npos) << zero;
}

TEST(SceneFile, UnknownModelReferenceNamesTheFieldAndTheKnownModels) {
  const std::string error = errorOf(replaced(kMinimal, R"("model": "chair")", R"("model": "sofa")"));
  EXPECT_NE(error.find("scenes[0].objects[0].model"), std::string::npos) << error;
  EXPECT_NE(error.find("dining-chair"), std::string::npos) << error;
}

TEST(SceneFile, RepeatedInstanceIdIsAnError) {
  const std::string text = replaced(kMinimal, R"("yaw_deg": 30}])",
                                    R"("yaw_deg": 30}, {"id": 1, "class": 2, "model": "chair", "position": [1, 1]}])");
  EXPECT_NE(errorOf(text).find("scenes[0].objects[1].id"), std::string::npos) << errorOf(text);
}

TEST(SceneFile, ModelPathsAreRelativeToTheModelsFolder) {
  const auto folder = test::freshTempDir("models");
  std::ofstream(folder / "cube.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::string text = replaced(replaced(kMinimal, R"("procedural": "dining-chair")", R"("file": "cube.obj")"),
                                    R"("version": 1,)", R"("version": 1, "models_dir": ")" + folder.string() + R"(",)");
  const SceneSet set = parseSceneJson(text, "ok.json", ".");
  EXPECT_EQ(set.models.at("chair").file, folder / "cube.obj");
  EXPECT_EQ(set.models.at("chair").frame.up, UpAxis::Z);
}

}  // namespace
}  // namespace hf::synth
