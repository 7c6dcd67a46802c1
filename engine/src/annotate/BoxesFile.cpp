#include "hf/annotate/BoxesFile.h"

#include <cmath>
#include <set>

#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"

namespace hf::annotate {

void validateWorldBox(const WorldBox& box, const std::string& context) {
  const std::string what = context + ": box " + std::to_string(box.id);
  if (box.id < 1 || box.id > 65535) throw Error(what + ": id must be in 1..65535");
  if (box.classId < 1 || box.classId > 65535)
    throw Error(what + ": class must be in 1..65535, got " + std::to_string(box.classId));
  if (!isFinite(box.worldFromObject)) throw Error(what + ": pose is not finite");
  const Eigen::Matrix3f r = box.worldFromObject.linear();
  if (!((r.transpose() * r - Eigen::Matrix3f::Identity()).cwiseAbs().maxCoeff() < 1e-3f) || !(r.determinant() > 0.0f))
    throw Error(what + ": pose rotation is not a rotation");
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(box.size[k]) || !(box.size[k] > 0.0f))
      throw Error(what + ": size[" + std::to_string(k) + "] must be finite and > 0, got " + std::to_string(box.size[k]));
}

void validateWorldBoxes(const std::vector<WorldBox>& boxes, const std::string& context) {
  std::set<int> ids;
  for (const WorldBox& box : boxes) {
    validateWorldBox(box, context);
    if (!ids.insert(box.id).second) throw Error(context + ": the id " + std::to_string(box.id) + " is used twice");
  }
}

Eigen::Vector3f boxCentreWorld(const WorldBox& box) {
  return box.worldFromObject * Eigen::Vector3f(0.0f, 0.0f, 0.5f * box.size.z());
}

WorldBox parseWorldBox(const io::JsonValue& b, const std::string& name) {
  b.requireOnlyKeys({"id", "class", "model", "pose", "size"});
  WorldBox box;
  box.id = b.field("id").int32(1, 65535);
  box.classId = b.field("class").int32(1, 65535);
  if (auto model = b.optionalField("model")) box.model = model->string();
  const std::vector<double> pose = b.field("pose").numbers(7);
  box.worldFromObject = poseFromTum(float(pose[0]), float(pose[1]), float(pose[2]), float(pose[3]), float(pose[4]),
                                    float(pose[5]), float(pose[6]), name + ": field \"" + b.field("pose").path() + "\"");
  const std::vector<double> size = b.field("size").numbers(3);
  for (int k = 0; k < 3; ++k) {
    if (!(size[std::size_t(k)] > 0.0)) b.field("size").at(std::size_t(k)).fail("must be > 0");
    box.size[k] = float(size[std::size_t(k)]);
    if (!(box.size[k] > 0.0f) || !std::isfinite(box.size[k])) b.field("size").at(std::size_t(k)).fail("is out of range");
  }
  return box;
}

void writeWorldBox(io::JsonWriter& w, const WorldBox& box) {
  w.beginObject();
  w.field("id", box.id);
  w.field("class", box.classId);
  if (!box.model.empty()) w.field("model", box.model);
  w.key("pose");
  w.beginArray();
  for (float v : poseToTum(box.worldFromObject)) w.value(v);
  w.endArray();
  w.key("size");
  w.beginArray();
  for (int k = 0; k < 3; ++k) w.value(box.size[k]);
  w.endArray();
  w.endObject();
}

std::string boxesToJson(const std::vector<WorldBox>& boxes) {
  io::JsonWriter w;
  w.beginObject();
  w.field("version", 1);
  w.field("origin", "base_centre");
  w.key("boxes");
  w.beginArray();
  for (const WorldBox& box : boxes) writeWorldBox(w, box);
  w.endArray();
  w.endObject();
  return w.text();
}

std::vector<WorldBox> parseBoxesJson(std::string_view text, const std::string& name) {
  const io::JsonDocument document = io::JsonDocument::parse(text, name);
  const io::JsonValue root = document.root();
  root.requireObject();
  root.requireOnlyKeys({"version", "origin", "boxes"});
  if (root.field("version").int32() != 1) root.field("version").fail("must be 1");
  if (root.field("origin").string() != "base_centre") root.field("origin").fail("must be \"base_centre\"");
  const io::JsonValue list = root.field("boxes");
  list.requireArray();
  std::vector<WorldBox> boxes;
  std::set<int> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const io::JsonValue b = list.at(i);
    WorldBox box = parseWorldBox(b, name);
    if (!ids.insert(box.id).second) b.field("id").fail("repeats the id " + std::to_string(box.id));
    boxes.push_back(std::move(box));
  }
  return boxes;
}

void writeBoxesFile(const std::filesystem::path& path, const std::vector<WorldBox>& boxes) {
  validateWorldBoxes(boxes, path.string());
  io::writeFileAtomic(path, boxesToJson(boxes));
}

std::vector<WorldBox> readBoxesFile(const std::filesystem::path& path) {
  return parseBoxesJson(io::readFileText(path), path.string());
}

}  // namespace hf::annotate
