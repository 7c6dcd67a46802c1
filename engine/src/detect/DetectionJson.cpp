#include "hf/detect/DetectionJson.h"

#include "hf/io/Json.h"

namespace hf::detect {

std::string detectionsToJson(std::int64_t frameIndex, double timestamp, const FrameDetections& found) {
  io::JsonWriter w;
  w.beginObject();
  w.field("frame", frameIndex);
  w.field("timestamp", timestamp);
  w.field("valid_pixels", found.validPixels);
  w.field("votes", found.totalVotes);
  w.key("detections");
  w.beginArray();
  for (const Detection& d : found.detections) {
    w.beginObject();
    w.field("class", d.classId);
    w.field("score", d.score);
    w.key("centre");
    w.beginArray();
    for (int i = 0; i < 3; ++i) w.value(d.centre[i]);
    w.endArray();
    w.key("orientation");  // qx qy qz qw
    w.beginArray();
    w.value(d.orientation.x());
    w.value(d.orientation.y());
    w.value(d.orientation.z());
    w.value(d.orientation.w());
    w.endArray();
    w.key("size");
    w.beginArray();
    for (int i = 0; i < 3; ++i) w.value(d.size[i]);
    w.endArray();
    w.endObject();
  }
  w.endArray();
  w.endObject();
  return w.text();
}

}  // namespace hf::detect
