#pragma once
// The orientation options `hf detect` and `hf predict` share.

#include "ArgParser.h"
#include "hf/detect/Detector.h"

namespace hf::cli {

/// --orientation HOW (modal | refined) and --orientation-kernel DEG.
void declareOrientationOptions(ArgParser& parser);
/// Their values into `options`; throws UsageError for an unknown HOW or a kernel outside [1, 180].
void readOrientationOptions(const ParsedArgs& args, detect::DetectorOptions& options);

}  // namespace hf::cli
