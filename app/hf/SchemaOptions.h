#pragma once
// Options of a verb that set parameters of an engine schema (core/ParameterSchema.h):
// the help text, the default and the range come from the parameter, so that `hf` and a
// window describe, parse and check a setting the same way. The verb keeps its own option
// names (the thesis's -ms, -vs, ...) and maps each to a parameter.

#include <string>

#include "ArgParser.h"
#include "hf/core/ParameterSchema.h"

namespace hf::cli {

/// The help of an option that sets `spec`: its meaning, then unit and range in brackets
/// ("... [m, 0.01 to 100]"). `prefix` goes first (e.g. "Off: " for a --no-... flag).
std::string schemaHelp(const ParameterSpec& spec, const std::string& prefix = {});

/// The option's value (given, else its default) as a value of the parameter's type,
/// checked against the parameter's range; UsageError naming the option otherwise.
/// Integer and Real parameters only (Boolean ones are flags the verb maps itself).
ParameterValue schemaValue(const ParsedArgs& args, const std::string& option, const ParameterSpec& spec);

/// Sets the parameter called `name` of `values` from the option (schemaValue), and
/// returns the value set.
template <class P>
ParameterValue setFromOption(const ParameterSchema<P>& schema, P& values, const std::string& name,
                             const ParsedArgs& args, const std::string& option) {
  const Parameter<P>* parameter = schema.find(name);
  if (!parameter) throw std::logic_error(option + " maps to no parameter '" + name + "' of the " + schema.setName());
  ParameterValue value = schemaValue(args, option, parameter->spec);
  schema.set(values, name, value);
  return value;
}

/// The default of parameter `name` as an option shows it ("2", "0.01").
template <class P>
std::string schemaDefaultText(const ParameterSchema<P>& schema, const std::string& name) {
  return parameterValueText(schema.get(schema.defaults(), name));
}

}  // namespace hf::cli
