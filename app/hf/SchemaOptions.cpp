#include "SchemaOptions.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace hf::cli {
namespace {

// Six significant digits: a range bound such as 1/3 reads 0.333333.
std::string numberText(const ParameterSpec& spec, double value) {
  if (spec.type == ParameterType::Integer) return parameterValueText(std::int64_t(value));
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

std::string schemaHelp(const ParameterSpec& spec, const std::string& prefix) {
  std::string help = prefix + spec.meaning;
  std::string bracket = spec.unit;
  if (spec.type == ParameterType::Integer || spec.type == ParameterType::Real) {
    const bool low = std::isfinite(spec.minimum), high = std::isfinite(spec.maximum);
    std::string range;
    if (low && high) range = numberText(spec, spec.minimum) + " to " + numberText(spec, spec.maximum);
    else if (low) range = "at least " + numberText(spec, spec.minimum);
    else if (high) range = "at most " + numberText(spec, spec.maximum);
    if (!range.empty()) bracket += (bracket.empty() ? "" : ", ") + range;
  }
  if (!bracket.empty()) help += " [" + bracket + "]";
  return help;
}

ParameterValue schemaValue(const ParsedArgs& args, const std::string& option, const ParameterSpec& spec) {
  switch (spec.type) {
    case ParameterType::Integer: {
      const std::int64_t lo = std::isfinite(spec.minimum) ? std::int64_t(spec.minimum) : INT64_MIN;
      const std::int64_t hi = std::isfinite(spec.maximum) ? std::int64_t(spec.maximum) : INT64_MAX;
      return args.integer(option, lo, hi);
    }
    case ParameterType::Real: return args.number(option, std::max(spec.minimum, -1e300), std::min(spec.maximum, 1e300));
    default: throw std::logic_error(option + ": parameter " + spec.name + " is not a number");
  }
}

}  // namespace hf::cli
