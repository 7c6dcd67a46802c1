// BOP export of a small dataset folder: file layout and names, units (mm), row-major
// rotations, obj_id = class, masks and pixel counts, camera poses, reading back.

#include "hf/annotate/BopExport.h"

#include <gtest/gtest.h>

#include "AnnotateTestScene.h"
#include "TestSupport.h"
#include "hf/annotate/ObjectPose.h"
#include "hf/core/Error.h"
#include "hf/io/DatasetWriter.h"
#include "hf/io/DepthConversion.h"
#include "hf/io/Json.h"
#include "hf/io/Png.h"
#include "hf/io/TumTrajectory.h"

namespace hf::annotate {
namespace {

// Two frames of the tiny scene with exact masks and annotations, and camera-poses.txt.
std::filesystem::path makeDataset(const std::string& name) {
  const auto folder = hf::test::freshTempDir(name);
  const test::TinyScene scene(80, 60);
  io::TumTrajectory poses;
  {
    io::DatasetWriter::Options options;
    options.threads = 1;
    io::DatasetWriter writer(folder, io::DatasetInfo{scene.camera(), 0.001}, options);
    for (int i = 0; i < 2; ++i) {
      const Pose pose = test::TinyScene::viewFrom(10.0f + 40.0f * float(i));
      const synth::RenderResult truth = scene.render(pose);
      io::DatasetFrame frame;
      frame.color = Image<Rgb8>(80, 60, Rgb8{100, 120, 140});
      frame.depthMm = io::depthImageToMillimetres(truth.depth);
      frame.mask = truth.instanceId;
      for (const WorldBox& box : scene.boxes) {
        io::ObjectAnnotation a = annotateObject(box, pose);
        a.visibleFraction = 0.5f;
        frame.objects.push_back(a);
      }
      const std::int64_t index = writer.write(std::move(frame));
      poses.push_back(io::TimedPose{double(index), pose});
    }
    writer.close();
  }
  io::writeTumTrajectory(folder / kCameraPosesFileName, poses);
  return folder;
}

TEST(BopExport, WritesTheBopLayoutAndReadsItBack) {
  const auto dataset = makeDataset("dataset");
  const auto out = hf::test::freshTempDir("bop");
  const BopExportSummary summary = exportBop(dataset, out);
  EXPECT_EQ(summary.scenes, 1);
  EXPECT_EQ(summary.images, 2);
  EXPECT_EQ(summary.objects, 4);
  for (const char* file : {"camera.json", "000000/scene_camera.json", "000000/scene_gt.json", "000000/scene_gt_info.json",
                           "000000/rgb/000000.png", "000000/depth/000001.png", "000000/mask/000001_000001.png",
                           "000000/mask_visib/000000_000000.png"})
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;

  const test::TinyScene scene(80, 60);
  const Pose pose = test::TinyScene::viewFrom(10.0f);
  const io::ObjectAnnotation expected = annotateObject(scene.boxes[0], pose);
  const io::JsonDocument gt = io::JsonDocument::readFile(out / "000000" / "scene_gt.json");
  const io::JsonValue first = gt.root().field("0").at(0);
  EXPECT_EQ(first.field("obj_id").int32(), scene.boxes[0].classId);
  const std::vector<double> t = first.field("cam_t_m2c").numbers(3);
  const std::vector<double> r = first.field("cam_R_m2c").numbers(9);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(t[std::size_t(i)], expected.cameraFromObject.translation()[i] * 1000.0, 0.01);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(r[std::size_t(3 * i + j)], expected.cameraFromObject.linear()(i, j), 1e-6);
  }
  const io::JsonDocument cameras = io::JsonDocument::readFile(out / "000000" / "scene_camera.json");
  const io::JsonValue cam = cameras.root().field("0");
  EXPECT_EQ(cam.field("depth_scale").number(), 1.0);
  EXPECT_EQ(cam.field("cam_K").numbers(9)[0], double(scene.camera().fx));
  const std::vector<double> tw2c = cam.field("cam_t_w2c").numbers(3);
  const Eigen::Vector3f w2c = pose.inverse().translation() * 1000.0f;
  EXPECT_NEAR(tw2c[2], w2c.z(), 0.01);

  const io::JsonDocument info = io::JsonDocument::readFile(out / "000000" / "scene_gt_info.json");
  const io::JsonValue firstInfo = info.root().field("0").at(0);
  const Image<std::uint8_t> visib = io::readPngGray8(out / "000000" / "mask_visib" / "000000_000000.png");
  std::int64_t pixels = 0;
  for (std::int64_t i = 0; i < visib.pixelCount(); ++i) pixels += visib.data()[i] == 255;
  EXPECT_GT(pixels, 0);
  EXPECT_EQ(firstInfo.field("px_count_visib").integer(), pixels);
  EXPECT_NEAR(double(firstInfo.field("px_count_all").integer()), 2.0 * double(pixels), 1.0);
  EXPECT_NEAR(firstInfo.field("visib_fract").number(), 0.5, 0.01);
  EXPECT_EQ(io::readPngGray16(out / "000000" / "depth" / "000000.png"),
            io::readPngGray16(dataset / "frame-000000.depth.png"));
  EXPECT_EQ(verifyBopExport(out).objects, 4);
}

TEST(BopExport, RefusesAFolderThatIsNotEmptyAndNamesBrokenExports) {
  const auto dataset = makeDataset("dataset");
  const auto out = hf::test::freshTempDir("bop");
  exportBop(dataset, out);
  EXPECT_THROW(exportBop(dataset, out), Error);
  std::filesystem::remove(out / "000000" / "mask_visib" / "000001_000001.png");
  try {
    verifyBopExport(out);
    FAIL() << "a missing mask must be found";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("000001_000001.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hf::annotate
