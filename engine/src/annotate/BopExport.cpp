#include "hf/annotate/BopExport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "hf/annotate/BoxesFile.h"
#include "hf/annotate/ObjectPose.h"
#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/DatasetReader.h"
#include "hf/io/Json.h"
#include "hf/io/Png.h"
#include "hf/io/TumTrajectory.h"

namespace hf::annotate {

namespace {

namespace fs = std::filesystem;

std::string sixDigits(std::int64_t n) {
  char text[32];
  std::snprintf(text, sizeof text, "%06lld", static_cast<long long>(n));
  return text;
}

void writeMatrix(io::JsonWriter& w, const Eigen::Matrix3f& r) {
  w.beginArray();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) w.value(double(r(i, j)));
  w.endArray();
}

void writeMillimetres(io::JsonWriter& w, const Eigen::Vector3f& t) {
  w.beginArray();
  for (int i = 0; i < 3; ++i) w.value(double(t[i]) * 1000.0);
  w.endArray();
}

void writeBox(io::JsonWriter& w, const std::array<int, 4>& b) {
  w.beginArray();
  for (int v : b) w.value(v);
  w.endArray();
}

// [x, y, w, h] of the pixels equal to `id`; all -1 when there are none.
std::array<int, 4> maskBox(const Image<std::uint16_t>& mask, int id, std::int64_t& pixels) {
  int x0 = mask.width(), y0 = mask.height(), x1 = -1, y1 = -1;
  pixels = 0;
  for (int y = 0; y < mask.height(); ++y)
    for (int x = 0; x < mask.width(); ++x)
      if (mask(x, y) == id) {
        ++pixels;
        x0 = std::min(x0, x);
        y0 = std::min(y0, y);
        x1 = std::max(x1, x);
        y1 = std::max(y1, y);
      }
  if (pixels == 0) return {-1, -1, -1, -1};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

// Bounding box of the projected 3D box; nullopt when a corner is not in front of the camera.
std::optional<std::array<int, 4>> projectedBox(const io::ObjectAnnotation& object, const Intrinsics& k) {
  const WorldBox box{1, 1, "", object.cameraFromObject, object.size};  // camera frame as the "world"
  float u0 = 1e30f, v0 = 1e30f, u1 = -1e30f, v1 = -1e30f;
  for (const Eigen::Vector3f& c : boxCornersWorld(box)) {
    if (!(c.z() > 1e-3f)) return std::nullopt;
    float u = 0, v = 0;
    k.project(c.x(), c.y(), c.z(), u, v);
    u0 = std::min(u0, u);
    v0 = std::min(v0, v);
    u1 = std::max(u1, u);
    v1 = std::max(v1, v);
  }
  const int x = int(std::floor(u0 + 0.5f)), y = int(std::floor(v0 + 0.5f));
  return std::array<int, 4>{x, y, int(std::floor(u1 + 0.5f)) - x + 1, int(std::floor(v1 + 0.5f)) - y + 1};
}

void writeBopCamera(io::JsonWriter& w, const io::DatasetInfo& info) {
  const Intrinsics& k = info.intrinsics;
  w.beginObject();
  w.field("cx", double(k.cx));
  w.field("cy", double(k.cy));
  w.field("depth_scale", info.depthUnitMetres * 1000.0);
  w.field("fx", double(k.fx));
  w.field("fy", double(k.fy));
  w.field("height", k.height);
  w.field("width", k.width);
  w.endObject();
}

void writeCamK(io::JsonWriter& w, const Intrinsics& k) {
  w.key("cam_K");
  w.beginArray();
  for (double v : {double(k.fx), 0.0, double(k.cx), 0.0, double(k.fy), double(k.cy), 0.0, 0.0, 1.0}) w.value(v);
  w.endArray();
}

}  // namespace

BopExportSummary exportBop(const fs::path& dataset, const fs::path& out, const Progress& progress) {
  const io::DatasetReader reader(dataset);
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_empty(out, ec))
    throw Error("BOP export: " + out.string() + " is not empty; give a new or empty folder");
  fs::create_directories(out, ec);
  if (ec) throw Error("BOP export: cannot create " + out.string() + ": " + ec.message());

  progress.setStage("export-bop");
  {
    io::JsonWriter camera;
    writeBopCamera(camera, reader.info(0));
    io::writeFileAtomic(out / "camera.json", camera.text());
  }
  BopExportSummary summary;
  std::int64_t done = 0;
  for (int s = 0; s < reader.sequenceCount(); ++s) {
    const io::DatasetSequence& sequence = reader.sequences()[std::size_t(s)];
    const fs::path scene = out / sixDigits(s);
    for (const char* sub : {"rgb", "depth", "mask", "mask_visib"}) fs::create_directories(scene / sub);
    std::map<std::int64_t, Pose> cameraPoses;  // frame index -> T_world_camera
    if (fs::exists(sequence.folder / kCameraPosesFileName, ec))
      for (const io::TimedPose& p : io::readTumTrajectory(sequence.folder / kCameraPosesFileName))
        cameraPoses[std::llround(p.timestamp)] = p.pose;

    io::JsonWriter sceneCamera, sceneGt, sceneGtInfo;
    sceneCamera.beginObject();
    sceneGt.beginObject();
    sceneGtInfo.beginObject();
    const Intrinsics& k = sequence.info.intrinsics;
    for (std::size_t f = 0; f < sequence.frameIndices.size(); ++f) {
      progress.throwIfCancelled();
      const std::int64_t global = sequence.firstFrame + std::int64_t(f);
      const std::int64_t im = sequence.frameIndices[f];
      const io::DatasetFramePaths paths = reader.paths(global);
      const io::DatasetFrame frame = reader.read(global);
      const std::string key = std::to_string(im);
      fs::copy_file(paths.color, scene / "rgb" / (sixDigits(im) + ".png"), fs::copy_options::overwrite_existing);
      fs::copy_file(paths.depth, scene / "depth" / (sixDigits(im) + ".png"), fs::copy_options::overwrite_existing);

      sceneCamera.key(key);
      sceneCamera.beginObject();
      writeCamK(sceneCamera, k);
      sceneCamera.field("depth_scale", sequence.info.depthUnitMetres * 1000.0);
      if (auto it = cameraPoses.find(im); it != cameraPoses.end()) {
        const Pose w2c = it->second.inverse(Eigen::Isometry);
        sceneCamera.key("cam_R_w2c");
        writeMatrix(sceneCamera, w2c.linear());
        sceneCamera.key("cam_t_w2c");
        writeMillimetres(sceneCamera, w2c.translation());
      }
      sceneCamera.endObject();

      sceneGt.key(key);
      sceneGt.beginArray();
      sceneGtInfo.key(key);
      sceneGtInfo.beginArray();
      for (std::size_t g = 0; g < frame.objects.size(); ++g) {
        const io::ObjectAnnotation& object = frame.objects[g];
        sceneGt.beginObject();
        sceneGt.key("cam_R_m2c");
        writeMatrix(sceneGt, object.cameraFromObject.linear());
        sceneGt.key("cam_t_m2c");
        writeMillimetres(sceneGt, object.cameraFromObject.translation());
        sceneGt.field("obj_id", object.classId);
        sceneGt.endObject();

        Image<std::uint8_t> visible(k.width, k.height, 0);
        std::int64_t visiblePixels = 0, validPixels = 0;
        const std::array<int, 4> bboxVisib =
            frame.mask.empty() ? std::array<int, 4>{-1, -1, -1, -1} : maskBox(frame.mask, object.id, visiblePixels);
        if (!frame.mask.empty())
          for (std::int64_t i = 0; i < frame.mask.pixelCount(); ++i)
            if (frame.mask.data()[i] == object.id) {
              visible.data()[i] = 255;
              validPixels += frame.depthMm.data()[i] > 0;
            }
        const std::vector<std::uint8_t> png = io::encodePng(visible);
        const std::string name = sixDigits(im) + "_" + sixDigits(std::int64_t(g)) + ".png";
        io::writeFileAtomic(scene / "mask_visib" / name, png);
        io::writeFileAtomic(scene / "mask" / name, png);
        const double fraction = object.visibleFraction > 0.0f ? double(object.visibleFraction) : 1.0;
        const std::int64_t all = visiblePixels == 0 ? 0 : std::max<std::int64_t>(visiblePixels, std::llround(double(visiblePixels) / fraction));
        sceneGtInfo.beginObject();
        sceneGtInfo.key("bbox_obj");
        writeBox(sceneGtInfo, projectedBox(object, k).value_or(bboxVisib));
        sceneGtInfo.key("bbox_visib");
        writeBox(sceneGtInfo, bboxVisib);
        sceneGtInfo.field("px_count_all", std::int64_t(all));
        sceneGtInfo.field("px_count_valid", std::int64_t(validPixels));
        sceneGtInfo.field("px_count_visib", std::int64_t(visiblePixels));
        sceneGtInfo.field("visib_fract", all > 0 ? double(visiblePixels) / double(all) : 0.0);
        sceneGtInfo.endObject();
        ++summary.objects;
      }
      sceneGt.endArray();
      sceneGtInfo.endArray();
      ++summary.images;
      progress.update(double(++done) / double(std::max<std::int64_t>(1, reader.frameCount())));
    }
    sceneCamera.endObject();
    sceneGt.endObject();
    sceneGtInfo.endObject();
    io::writeFileAtomic(scene / "scene_camera.json", sceneCamera.text());
    io::writeFileAtomic(scene / "scene_gt.json", sceneGt.text());
    io::writeFileAtomic(scene / "scene_gt_info.json", sceneGtInfo.text());
    ++summary.scenes;
  }
  const BopExportSummary check = verifyBopExport(out);
  if (check.images != summary.images || check.objects != summary.objects || check.scenes != summary.scenes)
    throw Error("BOP export: reading " + out.string() + " back found " + std::to_string(check.images) + " images and " +
                std::to_string(check.objects) + " objects, " + std::to_string(summary.images) + " and " +
                std::to_string(summary.objects) + " were written");
  return summary;
}

BopExportSummary verifyBopExport(const fs::path& out) {
  BopExportSummary summary;
  const io::JsonDocument cameraDoc = io::JsonDocument::readFile(out / "camera.json");
  cameraDoc.root().requireOnlyKeys({"cx", "cy", "depth_scale", "fx", "fy", "height", "width"});
  std::vector<fs::path> scenes;
  for (const auto& entry : fs::directory_iterator(out))
    if (entry.is_directory()) scenes.push_back(entry.path());
  std::sort(scenes.begin(), scenes.end());
  for (const fs::path& scene : scenes) {
    const io::JsonDocument cameraJson = io::JsonDocument::readFile(scene / "scene_camera.json");
    const io::JsonDocument gtJson = io::JsonDocument::readFile(scene / "scene_gt.json");
    const io::JsonDocument infoJson = io::JsonDocument::readFile(scene / "scene_gt_info.json");
    const io::JsonValue cameras = cameraJson.root(), gts = gtJson.root(), infos = infoJson.root();
    cameras.requireObject();
    gts.requireObject();
    infos.requireObject();
    std::vector<std::string> keys;
    {
      // The image ids: the keys of scene_gt.json, which the other two must share.
      rapidjson::Document d;
      const std::string text = io::readFileText(scene / "scene_gt.json");
      d.Parse(text.c_str());
      for (auto it = d.MemberBegin(); it != d.MemberEnd(); ++it) keys.emplace_back(it->name.GetString());
    }
    for (const std::string& key : keys) {
      const io::JsonValue cam = cameras.field(key);
      cam.field("cam_K").numbers(9);
      cam.field("depth_scale").positiveNumber();
      const std::int64_t im = std::stoll(key);
      const Image<Rgb8> rgb = io::readPngRgb(scene / "rgb" / (sixDigits(im) + ".png"));
      const Image<std::uint16_t> depth = io::readPngGray16(scene / "depth" / (sixDigits(im) + ".png"));
      if (!depth.sameSize(rgb)) throw Error(scene.string() + ": image " + key + ": depth and rgb differ in size");
      const io::JsonValue list = gts.field(key), infoList = infos.field(key);
      list.requireArray();
      infoList.requireArray();
      if (list.size() != infoList.size())
        throw Error((scene / "scene_gt_info.json").string() + ": image " + key + " has " +
                    std::to_string(infoList.size()) + " entries, scene_gt.json " + std::to_string(list.size()));
      for (std::size_t g = 0; g < list.size(); ++g) {
        const io::JsonValue gt = list.at(g);
        gt.requireOnlyKeys({"cam_R_m2c", "cam_t_m2c", "obj_id"});
        const std::vector<double> r = gt.field("cam_R_m2c").numbers(9);
        gt.field("cam_t_m2c").numbers(3);
        gt.field("obj_id").int32(1);
        Eigen::Matrix3d rotation;
        for (int i = 0; i < 9; ++i) rotation(i / 3, i % 3) = r[std::size_t(i)];
        if ((rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-4)
          gt.field("cam_R_m2c").fail("is not a rotation");
        const io::JsonValue info = infoList.at(g);
        const std::string name = sixDigits(im) + "_" + sixDigits(std::int64_t(g)) + ".png";
        const Image<std::uint8_t> visib = io::readPngGray8(scene / "mask_visib" / name);
        const Image<std::uint8_t> full = io::readPngGray8(scene / "mask" / name);
        if (!visib.sameSize(rgb) || !full.sameSize(rgb))
          throw Error((scene / "mask_visib" / name).string() + ": not the size of the image");
        std::int64_t count = 0;
        for (std::int64_t i = 0; i < visib.pixelCount(); ++i) count += visib.data()[i] != 0;
        if (count != info.field("px_count_visib").integer(0))
          info.field("px_count_visib").fail("is " + std::to_string(info.field("px_count_visib").integer()) + " but " +
                                            name + " has " + std::to_string(count) + " pixels");
        const double fraction = info.field("visib_fract").number();
        if (!(fraction >= 0.0 && fraction <= 1.0)) info.field("visib_fract").fail("must be in [0, 1]");
        info.field("bbox_obj").numbers(4);
        info.field("bbox_visib").numbers(4);
        if (info.field("px_count_all").integer(0) < count) info.field("px_count_all").fail("is below px_count_visib");
        info.field("px_count_valid").integer(0, count);
        ++summary.objects;
      }
      ++summary.images;
    }
    ++summary.scenes;
  }
  return summary;
}

}  // namespace hf::annotate
