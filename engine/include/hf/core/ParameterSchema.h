#pragma once
// One description per parameter set (training, fusion, annotation, detection): each
// parameter's name, type, unit, range, default, meaning and preset values, with a getter
// and setter on the options struct. Everything that shows, parses, checks or stores
// parameters derives from it: the CLI's --help and option parsing, validation, preset
// files and the forest file's parameter block (io/ParameterJson.h), and the window's
// forms. A parameter set is described once, so these cannot drift apart:
//
//   const ParameterSchema<TrainingParameters>& schema = forest::trainingSchema();
//   TrainingParameters p = schema.preset("fast");
//   schema.setText(p, "featureCount", "500");       // range-checked, error names the field
//   for (const auto& parameter : schema.parameters()) form.addRow(parameter.spec);
//
// Values travel as ParameterValue: integers as int64, reals as double, flags as bool,
// choices and text as string.

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "hf/core/Error.h"

namespace hf {

enum class ParameterType { Integer, Real, Boolean, Choice, Text };

using ParameterValue = std::variant<std::int64_t, double, bool, std::string>;

/// What a user needs to know about one parameter.
struct ParameterSpec {
  std::string name;     ///< the key in files and the CLI option stem, e.g. "featureCount"
  ParameterType type = ParameterType::Real;
  std::string unit;     ///< "m", "px·m", "%", "deg", "" for counts and flags
  double minimum = -std::numeric_limits<double>::infinity();  ///< Integer / Real, inclusive
  double maximum = std::numeric_limits<double>::infinity();   ///< Integer / Real, inclusive
  std::vector<std::string> choices;  ///< Choice: the allowed values
  std::string meaning;  ///< one or two sentences: what it does (the thesis's meaning)
  std::string group;    ///< a heading for forms and --help, e.g. "Sampling"
  /// Integer: held in JSON files as a decimal string (a 64-bit seed survives readers that
  /// keep numbers as doubles); reading takes a string or a number.
  bool integerAsText = false;
};

/// A parameter of the options struct P: its spec and how to read and write it.
template <class P>
struct Parameter {
  ParameterSpec spec;
  std::function<ParameterValue(const P&)> get;
  std::function<void(P&, const ParameterValue&)> set;  ///< called with a checked value of spec.type
};

/// Text of a value as a user would type it (reals in shortest round-trip form).
std::string parameterValueText(const ParameterValue& value);

/// Checks a value against a spec (type, range, choice); returns why not, or "" when fine.
std::string checkParameterValue(const ParameterSpec& spec, const ParameterValue& value);

/// Parses text as a value of the spec's type (booleans: true/false, 1/0, yes/no, on/off,
/// any case); throws hf::Error "<name>: ..." when it is not one or is out of range.
ParameterValue parseParameterValue(const ParameterSpec& spec, std::string_view text);

template <class P>
class ParameterSchema {
 public:
  ParameterSchema(std::string setName, std::vector<Parameter<P>> parameters, P defaults,
                  std::vector<std::pair<std::string, P>> presets = {})
      : setName_(std::move(setName)),
        parameters_(std::move(parameters)),
        defaults_(std::move(defaults)),
        presets_(std::move(presets)) {}

  /// "training parameters", "fusion options", ...: what error messages call the set.
  const std::string& setName() const { return setName_; }
  const std::vector<Parameter<P>>& parameters() const { return parameters_; }
  const P& defaults() const { return defaults_; }
  const std::vector<std::pair<std::string, P>>& presets() const { return presets_; }

  /// The parameter called `name`, or nullptr.
  const Parameter<P>* find(std::string_view name) const {
    for (const Parameter<P>& p : parameters_)
      if (p.spec.name == name) return &p;
    return nullptr;
  }
  /// The preset called `name`; throws hf::Error listing the presets for another name.
  const P& preset(std::string_view name) const {
    std::string known;
    for (const auto& [presetName, values] : presets_) {
      if (presetName == name) return values;
      known += (known.empty() ? "" : ", ") + presetName;
    }
    throw Error(setName_ + ": no preset '" + std::string(name) + "' (presets: " + known + ")");
  }

  /// Sets one parameter after checking the value; throws hf::Error naming it.
  void set(P& values, std::string_view name, const ParameterValue& value) const {
    const Parameter<P>& p = require(name);
    const std::string why = checkParameterValue(p.spec, value);
    if (!why.empty()) throw Error(setName_ + ": " + p.spec.name + " " + why);
    p.set(values, normalised(p.spec, value));
  }
  /// Parses and sets one parameter from text.
  void setText(P& values, std::string_view name, std::string_view text) const {
    const Parameter<P>& p = require(name);
    p.set(values, parseParameterValue(p.spec, text));
  }
  ParameterValue get(const P& values, std::string_view name) const { return require(name).get(values); }

  /// Checks every parameter's value against its spec; throws hf::Error naming the first
  /// one out of range.
  void validate(const P& values) const {
    for (const Parameter<P>& p : parameters_) {
      const std::string why = checkParameterValue(p.spec, p.get(values));
      if (!why.empty()) throw Error(setName_ + ": " + p.spec.name + " " + why);
    }
  }

 private:
  const Parameter<P>& require(std::string_view name) const {
    if (const Parameter<P>* p = find(name)) return *p;
    throw Error(setName_ + ": no parameter '" + std::string(name) + "'");
  }
  // An integer given where a real is wanted (JSON "2" for 2.0) is the real.
  static ParameterValue normalised(const ParameterSpec& spec, const ParameterValue& value) {
    if (spec.type == ParameterType::Real && std::holds_alternative<std::int64_t>(value))
      return double(std::get<std::int64_t>(value));
    return value;
  }

  std::string setName_;
  std::vector<Parameter<P>> parameters_;
  P defaults_;
  std::vector<std::pair<std::string, P>> presets_;
};

}  // namespace hf
