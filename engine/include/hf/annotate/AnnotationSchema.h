#pragma once
// The settings of an annotation project (volume, poses, masks, frames, tracking) as a
// parameter schema (core/ParameterSchema.h), and the merge of a run's settings into a
// project: what `hf annotate`'s options and a window's run form both go through, so a
// setting means, parses and checks the same everywhere. The boxes and their edits are
// not settings; they stay in AnnotationProject::edits.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hf/annotate/AnnotationProject.h"
#include "hf/annotate/BoxesFile.h"
#include "hf/core/ParameterSchema.h"

namespace hf::annotate {

/// The schema of a project's settings; defaults are AnnotationProject{}'s (the thesis's
/// annotation tool: a 2 m cube of 256 voxels, tracked poses, every frame).
const ParameterSchema<AnnotationProject>& annotationSchema();

/// What a run gives on top of a project file.
struct ProjectOverrides {
  std::optional<std::string> source;  ///< replaces the project's source
  /// Settings given for this run, by annotationSchema() name, applied in this order over
  /// the project's; settings not given keep the project's values (the defaults for a
  /// project without a file).
  std::vector<std::pair<std::string, ParameterValue>> settings;
  std::vector<WorldBox> boxes;  ///< set from frame 0 on (e.g. a boxes.json)
};

/// The project a run uses: `project` with the overrides applied. Its source is made
/// absolute (a project file must find it from anywhere) unless it is "openni", the live
/// sensor, which is also the source when neither gives one. Throws hf::Error naming the
/// setting for an unknown name or a value out of its range.
AnnotationProject mergeProject(AnnotationProject project, const ProjectOverrides& overrides);

}  // namespace hf::annotate
