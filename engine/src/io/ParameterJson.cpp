#include "hf/io/ParameterJson.h"

#include <algorithm>

#include "hf/core/Error.h"

namespace hf::io::detail {

namespace {

void writeValue(JsonWriter& w, const ParameterSpec& spec, const ParameterValue& value) {
  if (const auto* i = std::get_if<std::int64_t>(&value)) {
    if (spec.integerAsText) w.value(std::to_string(*i));
    else w.value(*i);
  } else if (const auto* d = std::get_if<double>(&value)) {
    w.value(*d);
  } else if (const auto* b = std::get_if<bool>(&value)) {
    w.value(*b);
  } else {
    w.value(std::get<std::string>(value));
  }
}

/// The member's value as the spec's type (not yet range-checked).
ParameterValue readValue(const JsonValue& member, const ParameterSpec& spec) {
  switch (spec.type) {
    case ParameterType::Integer:
      if (spec.integerAsText && member.isString()) {
        try {
          return parseParameterValue(spec, member.string());
        } catch (const Error&) {
          member.fail("must be a whole number (a number or a decimal string), got '" + member.string() + "'");
        }
      }
      return member.integer();
    case ParameterType::Real: return member.number();
    case ParameterType::Boolean: return member.boolean();
    case ParameterType::Choice:
    case ParameterType::Text: return member.string();
  }
  member.fail("has a type this build does not know");
}

std::string knownNames(const std::vector<const ParameterSpec*>& specs) {
  std::string known;
  for (const ParameterSpec* spec : specs) known += (known.empty() ? "" : ", ") + spec->name;
  return known;
}

}  // namespace

void writeParameterObject(JsonWriter& w, const std::vector<const ParameterSpec*>& specs,
                          const std::vector<ParameterValue>& values) {
  w.beginObject();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    w.key(specs[i]->name);
    writeValue(w, *specs[i], values[i]);
  }
  w.endObject();
}

std::string parameterObjectText(const std::vector<const ParameterSpec*>& specs,
                                const std::vector<ParameterValue>& values, const ParameterComments& comments) {
  // Each member is written by its own JsonWriter (escaping and number text as the
  // compact form), one a line, for files people read and edit.
  const auto member = [](std::string_view key, const auto& write) {
    JsonWriter k;
    k.value(key);
    JsonWriter v;
    write(v);
    return "  " + k.text() + ": " + v.text();
  };
  std::vector<std::string> lines;
  for (const auto& [key, text] : comments)
    lines.push_back(member(key, [&](JsonWriter& w) { w.value(text); }));
  for (std::size_t i = 0; i < specs.size(); ++i)
    lines.push_back(member(specs[i]->name, [&](JsonWriter& w) { writeValue(w, *specs[i], values[i]); }));
  std::string text = "{\n";
  for (std::size_t i = 0; i < lines.size(); ++i) text += lines[i] + (i + 1 < lines.size() ? ",\n" : "\n");
  return text + "}\n";
}

std::vector<std::pair<std::size_t, ParameterValue>> readParameterObject(const JsonValue& object,
                                                                        const std::vector<const ParameterSpec*>& specs,
                                                                        const std::string& setName,
                                                                        MissingParameters missing) {
  object.requireObject();
  std::vector<std::pair<std::size_t, ParameterValue>> result;
  std::vector<bool> seen(specs.size(), false);
  for (const std::string& key : object.keys()) {
    if (!key.empty() && key[0] == '_') continue;  // a comment
    const auto it = std::find_if(specs.begin(), specs.end(), [&](const ParameterSpec* s) { return s->name == key; });
    const JsonValue member = object.field(key);
    if (it == specs.end())
      member.fail("is not one of the " + setName + " (known: " + knownNames(specs) + "; keys starting with _ are "
                  "comments)");
    const std::size_t index = std::size_t(it - specs.begin());
    ParameterValue value = readValue(member, **it);
    if ((*it)->type == ParameterType::Real && std::holds_alternative<std::int64_t>(value))
      value = double(std::get<std::int64_t>(value));
    const std::string why = checkParameterValue(**it, value);
    if (!why.empty()) member.fail(why);
    seen[index] = true;
    result.emplace_back(index, std::move(value));
  }
  if (missing == MissingParameters::Refuse)
    for (std::size_t i = 0; i < specs.size(); ++i)
      if (!seen[i]) object.field(specs[i]->name);  // throws: the field is missing
  return result;
}

}  // namespace hf::io::detail
