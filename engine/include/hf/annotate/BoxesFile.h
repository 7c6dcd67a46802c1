#pragma once
// boxes.json: every annotated object's box in the world frame of a sequence (the frame
// of its groundtruth.txt), as `hf annotate --boxes` reads it:
//   {"version":1,"origin":"base_centre","boxes":[
//     {"id":1,"class":2,"model":"office","pose":[tx,ty,tz,qx,qy,qz,qw],"size":[sx,sy,sz]}]}
// pose is T_world_object (metres, quaternion scalar last); the object frame has z up
// and its origin at the centre of the box's base, so the box spans
// [-sx/2, sx/2] x [-sy/2, sy/2] x [0, sz] (metres, full edge lengths) in it and its
// centre is at (0, 0, sz/2). "model" is informational and optional.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hf/core/Pose.h"
#include "hf/io/Json.h"

namespace hf::annotate {

struct WorldBox {
  int id = 0;       ///< instance id (mask value), >= 1
  int classId = 0;  ///< >= 1
  std::string model;
  Pose worldFromObject = Pose::Identity();         ///< T_world_object, metres
  Eigen::Vector3f size = Eigen::Vector3f::Zero();  ///< edge lengths, metres
};

/// Throws hf::Error starting with `context` unless the id and class are in 1..65535,
/// the pose is finite and rigid and every edge length is finite and > 0.
void validateWorldBox(const WorldBox& box, const std::string& context);
/// Throws hf::Error starting with `context` for an invalid box or an id used twice.
void validateWorldBoxes(const std::vector<WorldBox>& boxes, const std::string& context);
/// The box's centre in the world frame (metres): T_world_object * (0, 0, sz/2).
Eigen::Vector3f boxCentreWorld(const WorldBox& box);

/// One box object {"id","class","model"?,"pose","size"} (as in boxes.json) from a JSON
/// value; errors name `name` and the field path. The box is validated.
WorldBox parseWorldBox(const io::JsonValue& value, const std::string& name);
/// Writes one box object into `writer` (the boxes.json layout).
void writeWorldBox(io::JsonWriter& writer, const WorldBox& box);

/// JSON text of the boxes (floats shortest round-trip).
std::string boxesToJson(const std::vector<WorldBox>& boxes);
/// Parses boxes.json text; `name` starts every error, which names the field.
std::vector<WorldBox> parseBoxesJson(std::string_view text, const std::string& name);
/// Writes boxes.json atomically.
void writeBoxesFile(const std::filesystem::path& path, const std::vector<WorldBox>& boxes);
/// Reads and parses boxes.json; errors name the file and field.
std::vector<WorldBox> readBoxesFile(const std::filesystem::path& path);

}  // namespace hf::annotate
