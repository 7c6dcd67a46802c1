#pragma once
// The detection parameter set (DetectorOptions) described once (core/ParameterSchema.h):
// name, type, unit, range, default and meaning of each parameter a user sets, for the
// CLI's options and help, validation and the window's detection form.
//
//   detect::DetectorOptions o = detect::detectionSchema().defaults();
//   detect::detectionSchema().setText(o, "threshold", "0.05");
//
// Names: depth, stride, threshold, windowRadius, startSpacing, maxIterations,
// mergeDistance, maxDetections, orientation (modal | refined), orientationKernel,
// cellsX, cellsY, cellsZ, zNear, zStep. Box sizes per class come from a dataset
// (classBoxSizesFromDataset), not from the schema. The schema checks each value's own
// range; the Detector also checks it against the trees (a depth beyond the trained one).

#include "hf/core/ParameterSchema.h"
#include "hf/detect/Detector.h"

namespace hf::detect {

/// The schema of DetectorOptions; its defaults are DetectorOptions{}.
const ParameterSchema<DetectorOptions>& detectionSchema();

}  // namespace hf::detect
