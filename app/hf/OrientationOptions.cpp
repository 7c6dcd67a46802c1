#include "OrientationOptions.h"

#include <string>

namespace hf::cli {

void declareOrientationOptions(ArgParser& parser) {
  parser
      .option({"--orientation"}, "HOW",
              "modal (the modal bin of all votes, as the thesis) or refined (class-weighted votes, kernel-density "
              "mode and mean shift over rotations)",
              "refined")
      .option({"--orientation-kernel"}, "DEG", "the refined orientation's kernel: rotations within DEG degrees count",
              "45");
}

void readOrientationOptions(const ParsedArgs& args, detect::DetectorOptions& options) {
  const std::string how = args.value("--orientation");
  if (how != "refined" && how != "modal")
    throw UsageError("--orientation: '" + how + "' is neither modal nor refined");
  options.refineOrientation = how == "refined";
  options.orientationKernelDegrees = float(args.number("--orientation-kernel", 1.0, 180.0));
}

}  // namespace hf::cli
