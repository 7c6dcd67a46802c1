// The whole generator on the tiny preset: outputs readable by the io readers, ground
// truth consistent with the images, and byte-identical output for any thread count.

#include <gtest/gtest.h>
#include <omp.h>

#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "TestSupport.h"
#include "hf/io/DatasetReader.h"
#include "hf/io/DepthConversion.h"
#include "hf/io/ObjectAnnotationJson.h"
#include "hf/io/Png.h"
#include "hf/io/TumSequence.h"
#include "hf/synth/BoxesFile.h"
#include "hf/synth/FrameSynthesizer.h"
#include "hf/synth/MeshLoader.h"
#include "hf/synth/Trajectory.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SceneFile.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::synth {
namespace {

SynthSummary generate(const SceneSet& set, const std::filesystem::path& out, int writerThreads = 1) {
  SynthOutputOptions options;
  options.writerThreads = writerThreads;
  return writeSyntheticDataset(set, out, options, Progress());
}

std::string fileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Relative path -> bytes of every file under a folder.
std::map<std::string, std::string> folderBytes(const std::filesystem::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder))
    if (entry.is_regular_file()) files[std::filesystem::relative(entry.path(), folder).string()] = fileBytes(entry.path());
  return files;
}

TEST(SyntheticSequenceWriter, TinyPresetWritesTumSequencesDatasetsBoxesAndScene) {
  const auto out = test::freshTempDir("tiny");
  const SceneSet set = makePreset("tiny", PresetOptions{});
  const SynthSummary summary = generate(set, out);
  EXPECT_EQ(summary.frames, 6);
  EXPECT_EQ(summary.sequences, 2u);
  for (const char* name : {"tiny-orbit", "tiny-walk"}) {
    const io::TumSequence tum = io::TumSequence::open(out / "tum" / name);
    EXPECT_EQ(tum.frames().size(), 3u);
    EXPECT_TRUE(tum.hasGroundTruth());
    EXPECT_EQ(tum.intrinsics(), set.camera);
    const std::vector<WorldBox> boxes = readBoxesFile(out / "tum" / name / "boxes.json");
    ASSERT_EQ(boxes.size(), 2u);
    EXPECT_EQ(boxes[0].id, 1);
    EXPECT_EQ(boxes[1].classId, 2);
  }
  EXPECT_TRUE(io::DatasetReader::isDataset(out / "dataset"));
  const std::vector<io::ObjectAnnotation> objects = io::readObjectAnnotations(out / "dataset" / "tiny-orbit" / "frame-000001.json");
  EXPECT_FALSE(objects.empty());
  EXPECT_NO_THROW(readSceneFile(out / "scene.json"));
}

TEST(SyntheticSequenceWriter, RefusesAFolderThatIsNotEmpty) {
  const auto out = test::freshTempDir("busy");
  std::ofstream(out / "something") << "x";
  EXPECT_THROW(generate(makePreset("tiny", PresetOptions{}), out), Error);
}

TEST(SyntheticSequenceWriter, OutputIsByteIdenticalForOneAndTwoThreads) {
  const SceneSet set = makePreset("tiny", PresetOptions{});
  const auto one = test::freshTempDir("one"), two = test::freshTempDir("two"), again = test::freshTempDir("again");
  omp_set_num_threads(1);
  generate(set, one, 1);
  omp_set_num_threads(2);
  generate(set, two, 2);
  // The scene file it wrote reproduces the run.
  generate(readSceneFile(one / "scene.json"), again, 2);
  const auto a = folderBytes(one), b = folderBytes(two), c = folderBytes(again);
  ASSERT_GT(a.size(), 20u);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [path, bytes] : a) {
    ASSERT_TRUE(b.count(path)) << path;
    EXPECT_TRUE(bytes == b.at(path)) << path << " differs between 1 and 2 threads";
    EXPECT_TRUE(bytes == c.at(path)) << path << " differs when run from scene.json";
  }
}

TEST(SyntheticSequenceWriter, DifferentSeedsGiveDifferentNoise) {
  PresetOptions options;
  options.seed = 2;
  const auto a = test::freshTempDir("a"), b = test::freshTempDir("b");
  generate(makePreset("tiny", PresetOptions{}), a);
  generate(makePreset("tiny", options), b);
  EXPECT_NE(fileBytes(a / "tum/tiny-orbit/depth/0.000000.png"), fileBytes(b / "tum/tiny-orbit/depth/0.000000.png"));
}

// Ground-truth consistency on rendered frames of the tiny scene plus a solid box object.
class GroundTruth : public ::testing::Test {
 protected:
  void SetUp() override {
    set = makePreset("tiny", PresetOptions{});
    set.camera = Intrinsics::kinectV1().resized(160, 120);
    ObjectSpec box;
    box.id = 3;
    box.classId = 4;
    box.model = "cardboard-box";
    box.placement.position = {0.8f, -0.5f};
    box.placement.yawDegrees = 25.0f;
    set.scenes[0].objects.push_back(box);
    models = std::make_unique<ModelLibrary>(set);
    built = std::make_unique<BuiltScene>(buildScene(set, set.scenes[0], *models));
    OrbitTrajectory orbit;
    orbit.target = {0.2f, -0.2f, 0.3f};
    orbit.azimuthDegrees = {-60.0f, 60.0f};
    orbit.distanceMetres = {2.0f, 1.6f};
    orbit.heightMetres = {1.4f};
    poses = generateTrajectory(orbit, 5, 2.0, 9);
  }
  SceneSet set;
  std::unique_ptr<ModelLibrary> models;
  std::unique_ptr<BuiltScene> built;
  std::vector<Pose> poses;
};

TEST_F(GroundTruth, ProjectedOriginOfASolidObjectLandsOnItsMask) {
  const KinectNoiseModel noise(set.noise, 1);
  SyntheticFrame frame;
  int inViewFrames = 0;
  for (std::size_t f = 0; f < poses.size(); ++f) {
    synthesizeFrame(*built, set.camera, noise, poses[f], std::int64_t(f), 0.0, frame);
    for (const io::ObjectAnnotation& object : frame.visibleObjects) {
      if (object.id != 3) continue;
      // Only where the whole box is in view: a cut-off mask need not cover the origin.
      bool inView = true;
      for (const Eigen::Vector3f& corner : boxCorners(object.size)) {
        const Eigen::Vector3f c = object.cameraFromObject * corner;
        float u, v;
        set.camera.project(c.x(), c.y(), c.z(), u, v);
        inView &= set.camera.inImage(u, v);
      }
      if (!inView) continue;
      ++inViewFrames;
      for (const Eigen::Vector3f& point : {Eigen::Vector3f(0, 0, 0), boxCentreInObject(object.size)}) {
        const Eigen::Vector3f p = object.cameraFromObject * point;
        float u, v;
        set.camera.project(p.x(), p.y(), p.z(), u, v);
        bool onMask = false;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int x = int(std::lround(u)) + dx, y = int(std::lround(v)) + dy;
            onMask |= frame.truth.instanceId.view().contains(x, y) && frame.truth.instanceId(x, y) == 3;
          }
        EXPECT_TRUE(onMask) << "frame " << f << " point (" << point.transpose() << ") at " << u << "," << v;
      }
    }
  }
  EXPECT_GE(inViewFrames, 2);
}

TEST_F(GroundTruth, MaskPixelsLieInsideTheirObjectsBoxAndItsProjectedCorners) {
  const KinectNoiseModel noise(set.noise, 1);
  SyntheticFrame frame;
  int checked = 0;
  for (std::size_t f = 0; f < poses.size(); ++f) {
    synthesizeFrame(*built, set.camera, noise, poses[f], std::int64_t(f), 0.0, frame);
    for (const io::ObjectAnnotation& object : frame.visibleObjects) {
      // The projected box corners bound the mask.
      float uMin = 1e9f, uMax = -1e9f, vMin = 1e9f, vMax = -1e9f;
      for (const Eigen::Vector3f& corner : boxCorners(object.size)) {
        const Eigen::Vector3f p = object.cameraFromObject * corner;
        ASSERT_GT(p.z(), 0.0f);
        float u, v;
        set.camera.project(p.x(), p.y(), p.z(), u, v);
        uMin = std::min(uMin, u), uMax = std::max(uMax, u), vMin = std::min(vMin, v), vMax = std::max(vMax, v);
      }
      const Pose objectFromCamera = object.cameraFromObject.inverse();
      int pixels = 0;
      for (int y = 0; y < set.camera.height; ++y)
        for (int x = 0; x < set.camera.width; ++x) {
          if (frame.truth.instanceId(x, y) != object.id) continue;
          ++pixels;
          EXPECT_GE(float(x), uMin - 1.0f);
          EXPECT_LE(float(x), uMax + 1.0f);
          EXPECT_GE(float(y), vMin - 1.0f);
          EXPECT_LE(float(y), vMax + 1.0f);
          // Back-projected with the true depth, the pixel is on the object, inside its box.
          const float z = frame.truth.depth(x, y);
          float px, py;
          set.camera.backProject(float(x), float(y), z, px, py);
          const Eigen::Vector3f q = objectFromCamera * Eigen::Vector3f(px, py, z);
          const float tolerance = 2e-3f;
          ASSERT_LE(std::abs(q.x()), 0.5f * object.size.x() + tolerance) << "object " << object.id;
          ASSERT_LE(std::abs(q.y()), 0.5f * object.size.y() + tolerance) << "object " << object.id;
          ASSERT_GE(q.z(), -tolerance);
          ASSERT_LE(q.z(), object.size.z() + tolerance);
        }
      EXPECT_GT(pixels, 0);
      ++checked;
    }
  }
  EXPECT_GT(checked, 8);
}

TEST_F(GroundTruth, VisibleObjectsAreExactlyThoseWithMaskPixels) {
  const KinectNoiseModel noise(set.noise, 1);
  SyntheticFrame frame;
  synthesizeFrame(*built, set.camera, noise, poses[2], 2, 0.0, frame);
  std::set<int> inMask;
  for (std::int64_t i = 0; i < frame.truth.instanceId.pixelCount(); ++i)
    if (frame.truth.instanceId.data()[i]) inMask.insert(frame.truth.instanceId.data()[i]);
  std::set<int> listed;
  for (const auto& object : frame.visibleObjects) listed.insert(object.id);
  EXPECT_EQ(inMask, listed);
}

TEST(ThesisProtocol, NearVideosStayWithin1To2MetresAndFarOnesWithin2To3) {
  const Eigen::Vector3f target(0.0f, 0.0f, 0.45f);
  const std::vector<ProtocolVideo> videos = thesisProtocol(target, 10.0f, 4);
  ASSERT_EQ(videos.size(), 8u);
  for (std::size_t i = 0; i < videos.size(); ++i) {
    const bool far = videos[i].name.find("far") != std::string::npos;
    const int quadrant = int(i / 2);
    for (const Pose& pose : generateTrajectory(videos[i].orbit, 40, 10.0, 5)) {
      const Eigen::Vector3f offset = pose.translation() - target;
      const float distance = offset.norm();
      EXPECT_GE(distance, far ? 2.0f : 1.0f) << videos[i].name;
      EXPECT_LE(distance, far ? 3.0f : 2.0f) << videos[i].name;
      float azimuth = std::atan2(offset.y(), offset.x()) * 57.29578f - 10.0f - 90.0f * float(quadrant);
      while (azimuth < -180.0f) azimuth += 360.0f;
      EXPECT_GE(azimuth, -2.0f) << videos[i].name;
      EXPECT_LE(azimuth, 92.0f) << videos[i].name;
    }
  }
}

TEST(MeshFiles, SharedChairModelsLoadInMetresWithTheirBaseOnTheFloor) {
  if (!meshFilesSupported()) GTEST_SKIP() << "built without Assimp";
  HF_REQUIRE_SHARED_DATA(models, "models");
  const SceneSet set = makePreset("chairs-train", PresetOptions{1, 0, 0, 1, models});
  ModelLibrary library(set);
  // Sizes of ../shared/data/README.txt files, z up.
  const Model& dining = library.get("chair-dining");
  EXPECT_NEAR(dining.size.z(), 0.791f, 0.01f);
  const Model& upholstered = library.get("chair-upholstered");
  EXPECT_NEAR(upholstered.size.z(), 0.686f, 0.01f);  // glTF Y-up became z-up
  const Eigen::AlignedBox3f box = upholstered.mesh.bounds();
  EXPECT_NEAR(box.min().z(), 0.0f, 1e-5f);
  EXPECT_NEAR(box.center().x(), 0.0f, 1e-4f);
  EXPECT_NEAR(box.center().y(), 0.0f, 1e-4f);
}

}  // namespace
}  // namespace hf::synth
