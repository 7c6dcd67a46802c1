#pragma once
// The detection options `hf detect` and `hf predict` share, declared and read from the
// detection schema (hf/detect/DetectionSchema.h): help, default and range come from it;
// only the flag and its value's name are the CLI's.

#include <string>

#include "ArgParser.h"
#include "hf/detect/Detector.h"

namespace hf::cli {

/// Declares the option for schema parameter `parameter` ("depth", "stride", "threshold",
/// "orientation", "orientationKernel"): its flag, value name, the schema's meaning and
/// default.
void declareDetectionOption(ArgParser& parser, const std::string& parameter);
/// Sets `parameter` in `options` from its flag (or the schema's default); throws
/// UsageError naming the flag for a value out of the schema's range.
void readDetectionOption(const ParsedArgs& args, const std::string& parameter, detect::DetectorOptions& options);

/// --orientation HOW (modal | refined) and --orientation-kernel DEG.
void declareOrientationOptions(ArgParser& parser);
/// Their values into `options`; throws UsageError for an unknown HOW or a kernel outside [1, 180].
void readOrientationOptions(const ParsedArgs& args, detect::DetectorOptions& options);

}  // namespace hf::cli
