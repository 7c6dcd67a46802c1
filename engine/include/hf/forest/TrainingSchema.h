#pragma once
// The schema of TrainingParameters (core/ParameterSchema.h): every field by its
// curfil_train option name (thesis Appendix B), with its unit, range, default, the
// thesis's meaning and the presets "fast" (thesis Table 7.2) and "standard" (Table 7.1).
// Validation, the presets, the forest file's parameter block, resources/presets/*.json,
// `hf train`'s options and help, and the window's training form all derive from it.
//
//   const auto& schema = forest::trainingSchema();
//   forest::TrainingParameters p = schema.preset("fast");
//   schema.setText(p, "featureCount", "500");
//
// Parameters are listed in the order the forest file writes them.

#include "hf/core/ParameterSchema.h"
#include "hf/forest/TrainingParameters.h"

namespace hf::forest {

/// The training parameters' schema (built once, shared, immutable).
const ParameterSchema<TrainingParameters>& trainingSchema();

}  // namespace hf::forest
