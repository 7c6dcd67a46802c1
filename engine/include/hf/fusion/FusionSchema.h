#pragma once
// The parameter schema of FusionOptions (core/ParameterSchema.h): the settings a user
// may change, each with its unit, range and meaning, for `hf fuse`'s options, the
// window's fusion form and any file that stores them. The ranges are what the engine
// accepts (FusionOptions::validate() still checks the relations between fields, such as
// minDepth < maxDepth). Settings not listed (bilateral filter, failure limits beyond the
// ones below, photometric levels) are engine tuning and keep their defaults.

#include "hf/core/ParameterSchema.h"
#include "hf/fusion/FusionOptions.h"

namespace hf::fusion {

/// The schema of FusionOptions; defaults are FusionOptions{}'s. Reals travel in the
/// unit the spec names: icpAngleThreshold in degrees (stored in radians), the rest as
/// stored (metres).
const ParameterSchema<FusionOptions>& fusionSchema();

}  // namespace hf::fusion
