#pragma once
// camera.json of a dataset folder:
// {"fx":525,"fy":525,"cx":319.5,"cy":239.5,"width":640,"height":480,"depth_unit_m":0.001}
// Focal lengths and principal point in pixels, size in pixels, depth_unit_m in metres
// per depth-PNG unit (optional, default 0.001). Unknown keys are errors.

#include <filesystem>
#include <string>
#include <string_view>

#include "hf/io/DatasetFrame.h"
#include "hf/io/Json.h"

namespace hf::io {

/// Parses camera.json text; `name` starts every error. The result is validated.
DatasetInfo parseCameraJson(std::string_view text, const std::string& name);
/// Reads and validates a camera.json file.
DatasetInfo readCameraFile(const std::filesystem::path& path);
/// Compact JSON text of `info` (floats written shortest round-trip).
std::string cameraJson(const DatasetInfo& info);
/// The members fx, fy, cx, cy, width, height of `k` into the open object of `writer`
/// (the camera.json layout, shared by every file that states intrinsics).
void writeIntrinsicsFields(JsonWriter& writer, const Intrinsics& k);
/// Writes camera.json atomically; throws hf::Error naming the file.
void writeCameraFile(const std::filesystem::path& path, const DatasetInfo& info);

}  // namespace hf::io
