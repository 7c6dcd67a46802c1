#include "hf/core/ParameterSchema.h"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <system_error>

namespace hf {
namespace {

// A bound of an Integer spec as a whole number; bounds beyond int64 (a converted
// INT64_MAX is 2^63) print as the nearest int64 instead of overflowing the conversion.
std::string integerBoundText(double v) {
  if (v >= 9.2233720368547758e18) return std::to_string(std::numeric_limits<std::int64_t>::max());
  if (v <= -9.2233720368547758e18) return std::to_string(std::numeric_limits<std::int64_t>::min());
  return std::to_string(std::int64_t(v));
}

std::string rangeText(const ParameterSpec& spec) {
  const auto number = [&](double v) {
    return spec.type == ParameterType::Integer ? integerBoundText(v) : parameterValueText(v);
  };
  const bool low = std::isfinite(spec.minimum), high = std::isfinite(spec.maximum);
  if (low && high) return "in [" + number(spec.minimum) + ", " + number(spec.maximum) + "]";
  if (low) return ">= " + number(spec.minimum);
  if (high) return "<= " + number(spec.maximum);
  return "a number";
}

const char* typeName(ParameterType type) {
  switch (type) {
    case ParameterType::Integer: return "a whole number";
    case ParameterType::Real: return "a number";
    case ParameterType::Boolean: return "true or false";
    case ParameterType::Choice: return "one of the choices";
    case ParameterType::Text: return "text";
  }
  return "a value";
}

}  // namespace

std::string parameterValueText(const ParameterValue& value) {
  if (const auto* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const auto* s = std::get_if<std::string>(&value)) return *s;
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, std::get<double>(value));
  return std::string(text, result.ptr);
}

std::string checkParameterValue(const ParameterSpec& spec, const ParameterValue& value) {
  const std::string unit = spec.unit.empty() ? "" : " " + spec.unit;
  switch (spec.type) {
    case ParameterType::Integer: {
      const auto* i = std::get_if<std::int64_t>(&value);
      if (!i) return std::string("must be ") + typeName(spec.type);
      if (double(*i) < spec.minimum || double(*i) > spec.maximum)
        return "must be " + rangeText(spec) + unit + ", got " + std::to_string(*i);
      return {};
    }
    case ParameterType::Real: {
      double v = 0.0;
      if (const auto* d = std::get_if<double>(&value)) v = *d;
      else if (const auto* i = std::get_if<std::int64_t>(&value)) v = double(*i);
      else return std::string("must be ") + typeName(spec.type);
      if (!std::isfinite(v)) return "must be a finite number, got " + parameterValueText(v);
      if (v < spec.minimum || v > spec.maximum)
        return "must be " + rangeText(spec) + unit + ", got " + parameterValueText(v);
      return {};
    }
    case ParameterType::Boolean:
      return std::holds_alternative<bool>(value) ? std::string() : std::string("must be true or false");
    case ParameterType::Choice: {
      const auto* s = std::get_if<std::string>(&value);
      std::string known;
      for (const std::string& c : spec.choices) {
        if (s && *s == c) return {};
        known += (known.empty() ? "" : ", ") + c;
      }
      return "must be one of " + known + (s ? ", got '" + *s + "'" : std::string());
    }
    case ParameterType::Text:
      return std::holds_alternative<std::string>(value) ? std::string() : std::string("must be text");
  }
  return "has an unknown type";
}

ParameterValue parseParameterValue(const ParameterSpec& spec, std::string_view text) {
  ParameterValue value;
  const auto fail = [&](const std::string& why) -> ParameterValue {
    throw Error(spec.name + ": '" + std::string(text) + "' " + why);
  };
  switch (spec.type) {
    case ParameterType::Integer: {
      std::int64_t i = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), i);
      if (error == std::errc::result_out_of_range) return fail("is out of range");
      if (error != std::errc() || end != text.data() + text.size() || text.empty()) return fail("is not a whole number");
      value = i;
      break;
    }
    case ParameterType::Real: {
      double d = 0.0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), d);
      if (error != std::errc() || end != text.data() + text.size() || text.empty()) return fail("is not a number");
      value = d;
      break;
    }
    case ParameterType::Boolean: {
      // As CURFIL's options and hf's command line spell them (`--useCIELab false`).
      std::string lower(text);
      for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
      if (lower == "true" || lower == "1" || lower == "yes" || lower == "on") value = true;
      else if (lower == "false" || lower == "0" || lower == "no" || lower == "off") value = false;
      else return fail("is not true or false");
      break;
    }
    case ParameterType::Choice:
    case ParameterType::Text: value = std::string(text); break;
  }
  const std::string why = checkParameterValue(spec, value);
  if (!why.empty()) throw Error(spec.name + " " + why);
  return value;
}

}  // namespace hf
