#include "hf/detect/DetectionSchema.h"

#include <charconv>

#include "detect/DetectKernels.h"

namespace hf::detect {
namespace {

using P = DetectorOptions;

ParameterSpec spec(std::string name, ParameterType type, std::string unit, double minimum, double maximum,
                   std::string meaning, std::string group) {
  ParameterSpec s;
  s.name = std::move(name);
  s.type = type;
  s.unit = std::move(unit);
  s.minimum = minimum;
  s.maximum = maximum;
  s.meaning = std::move(meaning);
  s.group = std::move(group);
  return s;
}

/// The double whose shortest text is the float's (0.02f reads "0.02", not 0.0199999995...).
double realOf(float value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  double out = 0.0;
  std::from_chars(text, end, out);
  return out;
}

/// An int field; `field(options)` gives a reference to it.
template <class Field>
Parameter<P> integer(ParameterSpec s, Field field) {
  return {std::move(s), [field](const P& o) { return ParameterValue(std::int64_t(field(o))); },
          [field](P& o, const ParameterValue& v) { field(o) = int(std::get<std::int64_t>(v)); }};
}

/// A float field.
template <class Field>
Parameter<P> real(ParameterSpec s, Field field) {
  return {std::move(s), [field](const P& o) { return ParameterValue(realOf(field(o))); },
          [field](P& o, const ParameterValue& v) { field(o) = float(std::get<double>(v)); }};
}

std::vector<Parameter<P>> parameters() {
  using T = ParameterType;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Parameter<P>> list;
  // Forest
  list.push_back(integer(spec("depth", T::Integer, "", 0, 1000,
                              "Tree depth the pixels descend to (root = 1; 0 = the leaves). Stopping early needs trees "
                              "trained with statistics at all depths; beyond the trained depth is refused.",
                              "Forest"),
                         [](auto& o) -> auto& { return o.depth; }));
  list.push_back(integer(spec("stride", T::Integer, "px", 1, 64,
                              "Vote with every stride-th pixel in x and y: stride² times fewer votes, faster and coarser.",
                              "Forest"),
                         [](auto& o) -> auto& { return o.stride; }));
  // Mean shift (thesis §5.2)
  list.push_back(real(spec("threshold", T::Real, "", 0.0, 1.0,
                           "Minimum normalised vote mass (share of the frame's votes) inside a mean-shift window for "
                           "a detection.",
                           "Mean shift"),
                      [](auto& o) -> auto& { return o.meanShift.threshold; }));
  list.push_back(integer(spec("windowRadius", T::Integer, "cells", 0, 64,
                              "Half-size of the flat cubic mean-shift window: (2r+1)³ Hough cells.", "Mean shift"),
                         [](auto& o) -> auto& { return o.meanShift.windowRadius; }));
  list.push_back(integer(spec("startSpacing", T::Integer, "cells", 1, 256,
                              "Mean shift starts on an even grid, every this many cells in x, y and z.", "Mean shift"),
                         [](auto& o) -> auto& { return o.meanShift.startSpacing; }));
  list.push_back(integer(spec("maxIterations", T::Integer, "", 0, 10000,
                              "Mean-shift steps at most per start before it stops where it is.", "Mean shift"),
                         [](auto& o) -> auto& { return o.meanShift.maxIterations; }));
  list.push_back(real(spec("mergeDistance", T::Real, "m", 0.0, 10.0,
                           "Converged centres within this distance of a stronger one are merged into it.",
                           "Mean shift"),
                      [](auto& o) -> auto& { return o.meanShift.mergeDistance; }));
  list.push_back(integer(spec("maxDetections", T::Integer, "", 0, kernels::kMaxRegions,
                              "Detections per frame at most, strongest first.", "Mean shift"),
                         [](auto& o) -> auto& { return o.meanShift.maxDetections; }));
  // Orientation (thesis §5.3, the second pass)
  ParameterSpec orientation = spec("orientation", T::Choice, "", -inf, inf,
                                   "modal: the modal bin of all the region's votes (the thesis); refined: the votes of "
                                   "the region's class, weighted by purity, kernel-density mode refined by mean shift "
                                   "over rotations.",
                                   "Orientation");
  orientation.choices = {"modal", "refined"};
  list.push_back({orientation, [](const P& o) { return ParameterValue(std::string(o.refineOrientation ? "refined" : "modal")); },
                  [](P& o, const ParameterValue& v) { o.refineOrientation = std::get<std::string>(v) == "refined"; }});
  list.push_back(real(spec("orientationKernel", T::Real, "deg", 1.0, 180.0,
                           "The refined orientation's kernel: rotations within this angle of each other count together.",
                           "Orientation"),
                      [](auto& o) -> auto& { return o.orientationKernelDegrees; }));
  // Hough space (thesis §5.2)
  list.push_back(integer(spec("cellsX", T::Integer, "cells", 1, 4096, "Hough cells across the image width.", "Hough space"),
                         [](auto& o) -> auto& { return o.grid.nx; }));
  list.push_back(integer(spec("cellsY", T::Integer, "cells", 1, 4096, "Hough cells across the image height.", "Hough space"),
                         [](auto& o) -> auto& { return o.grid.ny; }));
  list.push_back(integer(spec("cellsZ", T::Integer, "cells", 1, 4096, "Hough cells along the depth, from zNear in zStep steps.",
                              "Hough space"),
                         [](auto& o) -> auto& { return o.grid.nz; }));
  list.push_back(real(spec("zNear", T::Real, "m", 0.01, 100.0, "Depth of the Hough space's near plane.", "Hough space"),
                      [](auto& o) -> auto& { return o.grid.zNear; }));
  list.push_back(real(spec("zStep", T::Real, "m", 0.001, 10.0, "Depth of one Hough cell.", "Hough space"),
                      [](auto& o) -> auto& { return o.grid.zStep; }));
  return list;
}

}  // namespace

const ParameterSchema<DetectorOptions>& detectionSchema() {
  static const ParameterSchema<DetectorOptions> schema("detection options", parameters(), DetectorOptions{});
  return schema;
}

}  // namespace hf::detect
