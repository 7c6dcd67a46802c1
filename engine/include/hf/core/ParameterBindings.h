#pragma once
// Helpers that bind a ParameterSpec to a member of an options struct P, for the schemas
// (ParameterSchema.h). `field` is a generic lambda returning a reference to the member,
// for const and non-const P alike:
//
//   realParameter<FusionOptions>(parameterSpec("volumeSize", "m", 0.01, 100, "Volume", "..."),
//                                [](auto& o) -> auto& { return o.volumeSize; })

#include <charconv>
#include <cstdint>
#include <string>
#include <utility>

#include "hf/core/ParameterSchema.h"

namespace hf {

/// The double that prints as the float's shortest decimal (0.1f gives 0.1, not
/// 0.10000000149), so that a value comes back as it was typed.
inline double floatAsDecimal(float value) {
  char text[32];
  const auto written = std::to_chars(text, text + sizeof text, value);
  double result = 0.0;
  std::from_chars(text, written.ptr, result);
  return result;
}

/// A spec of a number (the type is set by the binding below).
inline ParameterSpec parameterSpec(std::string name, std::string unit, double minimum, double maximum,
                                   std::string group, std::string meaning) {
  ParameterSpec s;
  s.name = std::move(name);
  s.unit = std::move(unit);
  s.minimum = minimum;
  s.maximum = maximum;
  s.group = std::move(group);
  s.meaning = std::move(meaning);
  return s;
}

/// A float member as a Real parameter.
template <class P, class Field>
Parameter<P> realParameter(ParameterSpec s, Field field) {
  s.type = ParameterType::Real;
  return {std::move(s), [field](const P& o) -> ParameterValue { return floatAsDecimal(field(o)); },
          [field](P& o, const ParameterValue& v) { field(o) = float(std::get<double>(v)); }};
}

/// An int member as an Integer parameter.
template <class P, class Field>
Parameter<P> integerParameter(ParameterSpec s, Field field) {
  s.type = ParameterType::Integer;
  return {std::move(s), [field](const P& o) -> ParameterValue { return std::int64_t(field(o)); },
          [field](P& o, const ParameterValue& v) { field(o) = int(std::get<std::int64_t>(v)); }};
}

/// A bool member as a Boolean parameter.
template <class P, class Field>
Parameter<P> booleanParameter(ParameterSpec s, Field field) {
  s.type = ParameterType::Boolean;
  return {std::move(s), [field](const P& o) -> ParameterValue { return bool(field(o)); },
          [field](P& o, const ParameterValue& v) { field(o) = std::get<bool>(v); }};
}

}  // namespace hf
