#include "hf/annotate/AnnotationSchema.h"

#include <filesystem>

#include "hf/core/Error.h"
#include "hf/core/ParameterBindings.h"

namespace hf::annotate {
namespace {

using ProjectParameter = Parameter<AnnotationProject>;

ParameterSpec spec(std::string name, std::string unit, double minimum, double maximum, std::string group,
                   std::string meaning) {
  return parameterSpec(std::move(name), std::move(unit), minimum, maximum, std::move(group), std::move(meaning));
}
template <class Field>
Parameter<AnnotationProject> real(ParameterSpec s, Field field) {
  return realParameter<AnnotationProject>(std::move(s), field);
}
template <class Field>
Parameter<AnnotationProject> integer(ParameterSpec s, Field field) {
  return integerParameter<AnnotationProject>(std::move(s), field);
}
template <class Field>
Parameter<AnnotationProject> boolean(ParameterSpec s, Field field) {
  return booleanParameter<AnnotationProject>(std::move(s), field);
}

std::vector<ProjectParameter> projectParameters() {
  return {
      real(spec("volumeSize", "m", 0.05, 100.0, "Volume",
                "Edge length of the cubic KinectFusion volume (thesis -ms); with ground-truth poses the most: the "
                "volume is fitted to the boxes."),
           [](auto& p) -> auto& { return p.volume.size; }),
      integer(spec("volumeVoxels", "", 16, 1024, "Volume", "Voxels along each edge of the volume (thesis -vs)."),
              [](auto& p) -> auto& { return p.volume.voxels; }),
      boolean(spec("groundTruthPoses", "", 0, 1, "Poses",
                   "Integrate every frame at the source's ground-truth camera pose instead of tracking it."),
              [](auto& p) -> auto& { return p.useGroundTruthPoses; }),
      integer(spec("every", "frames", 1, 1000000, "Poses", "Annotate every n-th frame of the source."),
              [](auto& p) -> auto& { return p.every; }),
      real(spec("photometricWeight", "m^2", 0.0, 1000.0, "Poses",
                "Tracking also aligns the colour images' intensities with this weight (per intensity^2, against "
                "the depth's metres); 0: depth alone, for colour not registered to depth."),
           [](auto& p) -> auto& { return p.tracking.photometricWeight; }),
      real(spec("depthTolerance", "m", 0.0, 10.0, "Masks",
                "Label a pixel only where the live depth agrees with the model within this distance; 0: off."),
           [](auto& p) -> auto& { return p.mask.depthTolerance; }),
      real(spec("floorMargin", "m", 0.0, 1.0, "Masks",
                "Model points this close above a box's base are left to the floor it stands on."),
           [](auto& p) -> auto& { return p.mask.floorMargin; }),
      real(spec("minVisibleFraction", "", 0.0, 1.0, "Masks",
                "Objects with a smaller visible fraction are left out of a frame's objects and mask."),
           [](auto& p) -> auto& { return p.mask.minVisibleFraction; }),
      boolean(spec("labelLivePoints", "", 0, 1, "Masks",
                   "Pixels whose live depth point lies inside a box are labelled too, not only model hits."),
              [](auto& p) -> auto& { return p.mask.labelLivePoints; }),
      boolean(spec("fillGaps", "", 0, 1, "Masks",
                   "Pixels without model or live depth take their labelled neighbours' label."),
              [](auto& p) -> auto& { return p.mask.fillGaps; }),
      integer(spec("gapNeighbours", "", 1, 8, "Masks", "Labelled neighbours (of 8) a gap needs to take their label."),
              [](auto& p) -> auto& { return p.mask.gapNeighbours; }),
      boolean(spec("liveSupport", "", 0, 1, "Masks",
                   "The live depth vetoes model hits it contradicts; off: model hits label pixels regardless."),
              [](auto& p) -> auto& { return p.mask.liveSupport; }),
  };
}

}  // namespace

const ParameterSchema<AnnotationProject>& annotationSchema() {
  static const ParameterSchema<AnnotationProject> schema("annotation settings", projectParameters(), AnnotationProject{});
  return schema;
}

AnnotationProject mergeProject(AnnotationProject project, const ProjectOverrides& overrides) {
  if (overrides.source) project.source = *overrides.source;
  if (project.source.empty()) project.source = "openni";
  if (project.source != "openni") project.source = std::filesystem::absolute(project.source).lexically_normal().string();
  for (const auto& [name, value] : overrides.settings) annotationSchema().set(project, name, value);
  for (const WorldBox& box : overrides.boxes) project.setBox(0, box);
  return project;
}

}  // namespace hf::annotate
