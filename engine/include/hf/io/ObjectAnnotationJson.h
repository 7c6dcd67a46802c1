#pragma once
// The per-frame object list, frame-NNNNNN.json: a JSON array of
// {"id":int,"class":int,"object_transform":[tx,ty,tz,qx,qy,qz,qw,sx,sy,sz]} where the
// transform is T_camera_object (metres, quaternion scalar last) and s* are the full box
// edge lengths in metres; an optional "visib_fract" in [0, 1] is the visible fraction
// (docs/annotate.md). The format is closed: unknown keys are errors.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hf/io/DatasetFrame.h"

namespace hf::io {

/// Parses a frame's object list from JSON text; `name` (the file) starts every error.
std::vector<ObjectAnnotation> parseObjectAnnotations(std::string_view text, const std::string& name);
/// Reads and parses frame-NNNNNN.json; errors name the file and the field.
std::vector<ObjectAnnotation> readObjectAnnotations(const std::filesystem::path& path);
/// Compact JSON text of an object list (floats written shortest round-trip, so
/// writing and parsing gives the same floats back).
std::string objectAnnotationsToJson(const std::vector<ObjectAnnotation>& objects);
/// Throws hf::Error naming `context` unless ids and classes are >= 0, the pose finite
/// and every box edge finite and positive.
void validateObjectAnnotation(const ObjectAnnotation& object, const std::string& context);

}  // namespace hf::io
