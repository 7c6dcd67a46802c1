#pragma once
// The window's one way into the engine's frame sources, and the table of how each kind
// stores depth (the engine hands every source's depth over in metres; the raw unit is
// shown so a person can tell a wrong depth scale).

#include <QString>
#include <memory>
#include <string>

#include "hf/annotate/AnnotationProject.h"
#include "hf/io/FrameSource.h"
#include "ui/engine/EngineTypes.h"

namespace hf::ui {

/// How a synthetic preset is rendered: frames per sequence and image size (0: the preset's).
struct PresetSize {
  int frames = 0;
  int width = 0, height = 0;
};

/// Opens a source by location (session::openSource): a TUM, 7-Scenes or dataset folder,
/// an .oni file, "openni[:uri]", "synth:<preset>[/<sequence>]" or a scene file
/// "<scene>.json[/<sequence>]". Throws hf::Error naming the location.
std::unique_ptr<io::FrameSource> openSourceAt(const std::string& location, const PresetSize& preset = {});

/// The project a request opens: its project file (or a new one), with the request's
/// source, intrinsics, pose choice and boxes (holding from frame 0). Throws hf::Error
/// naming the file for an unreadable project or boxes file.
annotate::AnnotationProject projectForRequest(const OpenRequest& request);

/// One line on how a source kind stores depth, e.g. "16-bit PNG, 1/5000 m per unit".
QString depthStorageDescription(io::SourceKind kind);

}  // namespace hf::ui
