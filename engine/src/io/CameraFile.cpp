#include "hf/io/CameraFile.h"

#include <cmath>

#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/Json.h"

namespace hf::io {
namespace {

float floatField(const JsonValue& object, std::string_view key) {
  const JsonValue value = object.field(key);
  const double number = value.number();
  if (!std::isfinite(float(number))) value.fail("is out of the float range");
  return float(number);
}

}  // namespace

DatasetInfo parseCameraJson(std::string_view text, const std::string& name) {
  const JsonDocument document = JsonDocument::parse(text, name);
  const JsonValue root = document.root();
  root.requireObject();
  root.requireOnlyKeys({"fx", "fy", "cx", "cy", "width", "height", "depth_unit_m"});
  DatasetInfo info;
  info.intrinsics.fx = floatField(root, "fx");
  info.intrinsics.fy = floatField(root, "fy");
  info.intrinsics.cx = floatField(root, "cx");
  info.intrinsics.cy = floatField(root, "cy");
  info.intrinsics.width = root.field("width").int32(1, 16384);
  info.intrinsics.height = root.field("height").int32(1, 16384);
  if (const auto unit = root.optionalField("depth_unit_m")) info.depthUnitMetres = unit->positiveNumber();
  info.intrinsics.validate(name);
  return info;
}

DatasetInfo readCameraFile(const std::filesystem::path& path) {
  return parseCameraJson(readFileText(path), path.string());
}

void writeIntrinsicsFields(JsonWriter& writer, const Intrinsics& k) {
  writer.field("fx", k.fx);
  writer.field("fy", k.fy);
  writer.field("cx", k.cx);
  writer.field("cy", k.cy);
  writer.field("width", k.width);
  writer.field("height", k.height);
}

std::string cameraJson(const DatasetInfo& info) {
  info.intrinsics.validate("camera.json");
  HF_REQUIRE(std::isfinite(info.depthUnitMetres) && info.depthUnitMetres > 0,
             "camera.json: depth unit must be positive, got " + std::to_string(info.depthUnitMetres));
  JsonWriter writer;
  writer.beginObject();
  writeIntrinsicsFields(writer, info.intrinsics);
  writer.field("depth_unit_m", info.depthUnitMetres);
  writer.endObject();
  return writer.text();
}

void writeCameraFile(const std::filesystem::path& path, const DatasetInfo& info) {
  writeFileAtomic(path, cameraJson(info));
}

}  // namespace hf::io
