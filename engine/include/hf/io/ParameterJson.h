#pragma once
// Any parameter set as JSON, through its schema (core/ParameterSchema.h): one object
// member per parameter, named and ordered as the schema lists them. Preset files
// (resources/presets/*.json) and the forest file's parameter block are such objects:
//
//   {"_source": "thesis Table 7.2", "trees": 3, "featureCount": 250, ..., "randomSeed": "4711"}
//
// Values are JSON integers, numbers, true/false or strings by the parameter's type (an
// Integer spec with integerAsText is a decimal string; reading takes either). Reading
// starts from a base value, so an object may hold only some parameters (unless every one
// is required); keys starting with "_" are comments and ignored; any other unknown key is
// refused, naming it and the known ones. Every value is checked against its spec, and an
// error names the file and the field.

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hf/core/ParameterSchema.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/Json.h"

namespace hf::io {

/// What reading does with a parameter the object does not hold.
enum class MissingParameters {
  KeepBase,  ///< it keeps the base value (preset files)
  Refuse,    ///< an error naming it (files that always hold every parameter)
};

/// Comment members written first, e.g. {{"_source", "thesis Table 7.2"}}.
using ParameterComments = std::vector<std::pair<std::string, std::string>>;

namespace detail {
/// The specs and current values of a schema's parameters, in order.
template <class P>
std::pair<std::vector<const ParameterSpec*>, std::vector<ParameterValue>> specsAndValues(
    const ParameterSchema<P>& schema, const P& values) {
  std::pair<std::vector<const ParameterSpec*>, std::vector<ParameterValue>> result;
  for (const Parameter<P>& p : schema.parameters()) {
    result.first.push_back(&p.spec);
    result.second.push_back(p.get(values));
  }
  return result;
}
template <class P>
std::vector<const ParameterSpec*> specsOf(const ParameterSchema<P>& schema) {
  std::vector<const ParameterSpec*> specs;
  for (const Parameter<P>& p : schema.parameters()) specs.push_back(&p.spec);
  return specs;
}
/// Writes the object {name: value, ...} as the writer's next value.
void writeParameterObject(JsonWriter& w, const std::vector<const ParameterSpec*>& specs,
                          const std::vector<ParameterValue>& values);
/// The object as indented text, one member a line, comments first.
std::string parameterObjectText(const std::vector<const ParameterSpec*>& specs,
                                const std::vector<ParameterValue>& values, const ParameterComments& comments);
/// (index into specs, checked value of the spec's type) of each parameter the object holds.
std::vector<std::pair<std::size_t, ParameterValue>> readParameterObject(const JsonValue& object,
                                                                        const std::vector<const ParameterSpec*>& specs,
                                                                        const std::string& setName,
                                                                        MissingParameters missing);
}  // namespace detail

/// Writes every parameter of `values` as a JSON object, the writer's next value (compact).
template <class P>
void writeParameters(JsonWriter& w, const ParameterSchema<P>& schema, const P& values) {
  const auto [specs, current] = detail::specsAndValues(schema, values);
  detail::writeParameterObject(w, specs, current);
}

/// Every parameter of `values` as indented JSON text (a preset file), comments first.
template <class P>
std::string parametersToJson(const ParameterSchema<P>& schema, const P& values,
                             const ParameterComments& comments = {}) {
  const auto [specs, current] = detail::specsAndValues(schema, values);
  return detail::parameterObjectText(specs, current, comments);
}

/// `base` with the parameters the JSON object holds; throws hf::Error naming the field
/// for an unknown key, a wrong type or a value out of range.
template <class P>
P readParameters(const JsonValue& object, const ParameterSchema<P>& schema, P base,
                 MissingParameters missing = MissingParameters::KeepBase) {
  for (const auto& [index, value] :
       detail::readParameterObject(object, detail::specsOf(schema), schema.setName(), missing))
    schema.parameters()[index].set(base, value);
  return base;
}

/// `base` with the parameters of the JSON text; errors start with `name`.
template <class P>
P parametersFromJson(std::string_view text, const std::string& name, const ParameterSchema<P>& schema, P base,
                     MissingParameters missing = MissingParameters::KeepBase) {
  const JsonDocument document = JsonDocument::parse(text, name);
  return readParameters(document.root(), schema, std::move(base), missing);
}

/// `base` with the parameters of a JSON file (a preset file); errors name the file.
template <class P>
P readParameterFile(const std::filesystem::path& path, const ParameterSchema<P>& schema, P base,
                    MissingParameters missing = MissingParameters::KeepBase) {
  const JsonDocument document = JsonDocument::readFile(path);
  return readParameters(document.root(), schema, std::move(base), missing);
}

/// Writes parametersToJson() to `path` atomically.
template <class P>
void writeParameterFile(const std::filesystem::path& path, const ParameterSchema<P>& schema, const P& values,
                        const ParameterComments& comments = {}) {
  writeFileAtomic(path, parametersToJson(schema, values, comments));
}

}  // namespace hf::io
