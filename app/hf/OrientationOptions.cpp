#include "OrientationOptions.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "SchemaOptions.h"
#include "hf/core/Error.h"
#include "hf/detect/DetectionSchema.h"

namespace hf::cli {
namespace {

struct DetectionFlag {
  const char* parameter;  ///< the schema's name
  const char* flag;
  const char* valueName;
};

constexpr DetectionFlag kFlags[] = {
    {"depth", "--depth", "D"},
    {"stride", "--stride", "S"},
    {"threshold", "--threshold", "T"},
    {"orientation", "--orientation", "HOW"},
    {"orientationKernel", "--orientation-kernel", "DEG"},
};

const DetectionFlag& flagOf(const std::string& parameter) {
  for (const DetectionFlag& f : kFlags)
    if (parameter == f.parameter) return f;
  throw std::logic_error("no command-line flag for the detection parameter '" + parameter + "'");
}

}  // namespace

void declareDetectionOption(ArgParser& parser, const std::string& parameter) {
  const DetectionFlag& f = flagOf(parameter);
  const auto& schema = detect::detectionSchema();
  const Parameter<detect::DetectorOptions>* p = schema.find(parameter);
  if (!p) throw std::logic_error("the detection schema has no parameter '" + parameter + "'");
  parser.option({f.flag}, f.valueName, schemaHelp(p->spec), schemaDefaultText(schema, parameter));
}

void readDetectionOption(const ParsedArgs& args, const std::string& parameter, detect::DetectorOptions& options) {
  const DetectionFlag& f = flagOf(parameter);
  const auto& schema = detect::detectionSchema();
  const Parameter<detect::DetectorOptions>* p = schema.find(parameter);
  if (!p) throw std::logic_error("the detection schema has no parameter '" + parameter + "'");
  if (p->spec.type != ParameterType::Choice) {
    setFromOption(schema, options, parameter, args, f.flag);
    return;
  }
  const std::string value = args.value(f.flag);
  const std::vector<std::string>& choices = p->spec.choices;
  if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
    std::string known;
    for (std::size_t i = 0; i < choices.size(); ++i)
      known += (i == 0 ? "" : i + 1 == choices.size() ? " nor " : ", ") + choices[i];
    throw UsageError(std::string(f.flag) + ": '" + value + "' is neither " + known);
  }
  schema.set(options, parameter, value);
}

void declareOrientationOptions(ArgParser& parser) {
  declareDetectionOption(parser, "orientation");
  declareDetectionOption(parser, "orientationKernel");
}

void readOrientationOptions(const ParsedArgs& args, detect::DetectorOptions& options) {
  readDetectionOption(args, "orientation", options);
  readDetectionOption(args, "orientationKernel", options);
}

}  // namespace hf::cli
