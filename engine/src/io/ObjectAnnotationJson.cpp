#include "hf/io/ObjectAnnotationJson.h"

#include <algorithm>
#include <cmath>

#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/Json.h"

namespace hf::io {

void validateObjectAnnotation(const ObjectAnnotation& object, const std::string& context) {
  if (object.id < 0) throw Error(context + ": object id must be >= 0, got " + std::to_string(object.id));
  if (object.classId < 0) throw Error(context + ": object class must be >= 0, got " + std::to_string(object.classId));
  if (!(object.visibleFraction <= 1.0f))
    throw Error(context + ": object visible fraction must be <= 1 (negative: unknown)");
  if (!isFinite(object.cameraFromObject)) throw Error(context + ": object pose has a non-finite value (NaN or inf)");
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(object.size[i]) || !(object.size[i] > 0))
      throw Error(context + ": object box size must be finite and positive, got " + std::to_string(object.size[0]) +
                  " " + std::to_string(object.size[1]) + " " + std::to_string(object.size[2]));
}

std::vector<ObjectAnnotation> parseObjectAnnotations(std::string_view text, const std::string& name) {
  const JsonDocument document = JsonDocument::parse(text, name);
  const JsonValue root = document.root();
  root.requireArray();
  std::vector<ObjectAnnotation> objects;
  objects.reserve(root.size());
  for (std::size_t i = 0; i < root.size(); ++i) {
    const JsonValue entry = root.at(i);
    entry.requireObject();
    entry.requireOnlyKeys({"id", "class", "object_transform", "visib_fract"});
    ObjectAnnotation object;
    object.id = entry.field("id").int32(0, 65535);  // ids are mask values: uint16
    object.classId = entry.field("class").int32(0);
    const JsonValue transform = entry.field("object_transform");
    const std::vector<double> v = transform.numbers(10);
    for (std::size_t k = 0; k < 10; ++k) {
      // Finite doubles can still overflow float.
      if (!std::isfinite(float(v[k]))) transform.at(k).fail("is out of the float range");
    }
    object.cameraFromObject = poseFromTum(float(v[0]), float(v[1]), float(v[2]), float(v[3]), float(v[4]),
                                          float(v[5]), float(v[6]), name + ": field \"" + transform.path() + "\"");
    for (int k = 0; k < 3; ++k) {
      object.size[k] = float(v[7 + k]);
      if (!(object.size[k] > 0))
        transform.at(std::size_t(7 + k)).fail("(box edge length) must be positive, got " + std::to_string(v[7 + k]));
    }
    if (auto fraction = entry.optionalField("visib_fract")) {
      const double f = fraction->number();
      if (!(f >= 0.0 && f <= 1.0)) fraction->fail("must be in [0, 1]");
      object.visibleFraction = float(f);
    }
    objects.push_back(object);
  }
  return objects;
}

std::vector<ObjectAnnotation> readObjectAnnotations(const std::filesystem::path& path) {
  return parseObjectAnnotations(readFileText(path), path.string());
}

std::string objectAnnotationsToJson(const std::vector<ObjectAnnotation>& objects) {
  JsonWriter writer;
  writer.beginArray();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ObjectAnnotation& object = objects[i];
    validateObjectAnnotation(object, "object " + std::to_string(i));
    writer.beginObject();
    writer.field("id", object.id);
    writer.field("class", object.classId);
    writer.key("object_transform");
    writer.beginArray();
    for (float value : poseToTum(object.cameraFromObject)) writer.value(value);
    for (int k = 0; k < 3; ++k) writer.value(object.size[k]);
    writer.endArray();
    if (object.visibleFraction >= 0.0f) writer.field("visib_fract", std::min(object.visibleFraction, 1.0f));
    writer.endObject();
  }
  writer.endArray();
  return writer.text();
}

}  // namespace hf::io
