#include "ui/engine/SourceOpening.h"

#include "hf/annotate/BoxesFile.h"
#include "hf/session/Sources.h"

namespace hf::ui {

std::unique_ptr<io::FrameSource> openSourceAt(const std::string& location, const PresetSize& preset) {
  session::SourceOptions options;
  options.frames = preset.frames;
  options.width = preset.width;
  options.height = preset.height;
  return session::openSource(location, options);
}

annotate::AnnotationProject projectForRequest(const OpenRequest& request) {
  annotate::AnnotationProject project;
  if (!request.projectPath.isEmpty()) project = annotate::readProjectFile(request.projectPath.toStdString());
  if (!request.location.isEmpty()) project.source = request.location.toStdString();
  HF_REQUIRE(!project.source.empty(), "no source to open: the project names none");
  if (request.intrinsics) project.intrinsics = request.intrinsics;
  if (request.groundTruthPoses) project.useGroundTruthPoses = true;
  if (!request.boxesPath.isEmpty()) {
    for (const annotate::WorldBox& box : annotate::readBoxesFile(request.boxesPath.toStdString()))
      project.setBox(0, box);
  }
  return project;
}

QString depthStorageDescription(io::SourceKind kind) {
  switch (kind) {
    case io::SourceKind::Tum:
      return QStringLiteral("16-bit PNG, 1/5000 m per unit (TUM RGB-D)");
    case io::SourceKind::SevenScenes:
      return QStringLiteral("16-bit PNG, millimetres, 65535 = none (7-Scenes)");
    case io::SourceKind::Dataset:
      return QStringLiteral("16-bit PNG, millimetres (dataset folder)");
    case io::SourceKind::Oni:
      return QStringLiteral("OpenNI2 recording, millimetres");
    case io::SourceKind::OpenNIDevice:
      return QStringLiteral("OpenNI2 device, millimetres");
    case io::SourceKind::Synthetic:
      return QStringLiteral("rendered in metres (synthetic)");
  }
  return QStringLiteral("unknown");
}

}  // namespace hf::ui
