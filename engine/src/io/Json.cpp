#include "hf/io/Json.h"

#include <rapidjson/error/en.h>

#include <charconv>
#include <cmath>
#include <limits>

#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"

namespace hf::io {
namespace {

std::string childPath(const std::string& parent, std::string_view key) {
  std::string path = parent;
  if (!path.empty()) path.push_back('.');
  path.append(key);
  return path;
}

// Line and column (both from 1) of a byte offset, for parse errors a user can find.
std::pair<std::size_t, std::size_t> lineAndColumn(std::string_view text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

template <class T>
std::string shortest(T number) {
  char text[64];
  const auto result = std::to_chars(text, text + sizeof text, number);
  return std::string(text, result.ptr);
}

}  // namespace

JsonDocument JsonDocument::parse(std::string_view text, std::string name) {
  JsonDocument result;
  result.name_ = std::make_unique<std::string>(std::move(name));
  result.document_ = std::make_unique<rapidjson::Document>();
  // Iterative parsing: deeply nested input must not exhaust the stack. NaN and Infinity
  // (which Python's json module writes) are parsed so that number() can name the field.
  // No kParseFullPrecisionFlag: its big-number path reads out of bounds on long
  // mantissas (found by CameraJsonFuzz/FrameJsonFuzz); the default path is within one
  // ulp of double, which still gives every float back exactly.
  constexpr unsigned kFlags = rapidjson::kParseIterativeFlag | rapidjson::kParseNanAndInfFlag;
  result.document_->Parse<kFlags>(text.data(), text.size());
  if (result.document_->HasParseError()) {
    const auto [line, column] = lineAndColumn(text, result.document_->GetErrorOffset());
    throw Error(*result.name_ + ":" + std::to_string(line) + ":" + std::to_string(column) +
                ": invalid JSON: " + rapidjson::GetParseError_En(result.document_->GetParseError()));
  }
  return result;
}

JsonDocument JsonDocument::readFile(const std::filesystem::path& path) {
  return parse(readFileText(path), path.string());
}

JsonValue JsonDocument::root() const { return JsonValue(*document_, *name_, std::string()); }

std::string JsonValue::typeName() const {
  switch (value_->GetType()) {
    case rapidjson::kNullType: return "null";
    case rapidjson::kFalseType: return "false";
    case rapidjson::kTrueType: return "true";
    case rapidjson::kObjectType: return "object";
    case rapidjson::kArrayType: return "array";
    case rapidjson::kStringType: return "string";
    case rapidjson::kNumberType: return "number";
  }
  return "unknown";
}

void JsonValue::fail(const std::string& why) const {
  if (path_.empty()) throw Error(*source_ + ": top-level value " + why);
  throw Error(*source_ + ": field \"" + path_ + "\" " + why);
}

void JsonValue::requireObject() const {
  if (!value_->IsObject()) fail("must be an object, got " + typeName());
}

void JsonValue::requireArray() const {
  if (!value_->IsArray()) fail("must be an array, got " + typeName());
}

void JsonValue::requireOnlyKeys(std::initializer_list<std::string_view> known) const {
  requireObject();
  for (auto member = value_->MemberBegin(); member != value_->MemberEnd(); ++member) {
    const std::string_view key(member->name.GetString(), member->name.GetStringLength());
    bool found = false;
    for (std::string_view k : known) found = found || k == key;
    if (found) continue;
    std::string list;
    for (std::string_view k : known) {
      if (!list.empty()) list += ", ";
      list += k;
    }
    throw Error(*source_ + ": unknown field \"" + childPath(path_, key) + "\" (expected " +
                (list.empty() ? std::string("no fields") : list) + ")");
  }
}

std::vector<std::string> JsonValue::keys() const {
  requireObject();
  std::vector<std::string> result;
  for (auto member = value_->MemberBegin(); member != value_->MemberEnd(); ++member)
    result.emplace_back(member->name.GetString(), member->name.GetStringLength());
  return result;
}

bool JsonValue::has(std::string_view key) const {
  requireObject();
  return value_->FindMember(rapidjson::Value(rapidjson::StringRef(key.data(), key.size()))) !=
         value_->MemberEnd();
}

std::optional<JsonValue> JsonValue::optionalField(std::string_view key) const {
  requireObject();
  const auto member = value_->FindMember(rapidjson::Value(rapidjson::StringRef(key.data(), key.size())));
  if (member == value_->MemberEnd()) return std::nullopt;
  return JsonValue(member->value, *source_, childPath(path_, key));
}

JsonValue JsonValue::field(std::string_view key) const {
  std::optional<JsonValue> value = optionalField(key);
  if (!value) {
    if (path_.empty()) throw Error(*source_ + ": field \"" + std::string(key) + "\" is missing");
    throw Error(*source_ + ": field \"" + childPath(path_, key) + "\" is missing");
  }
  return *value;
}

std::size_t JsonValue::size() const {
  requireArray();
  return value_->Size();
}

JsonValue JsonValue::at(std::size_t i) const {
  if (i >= size()) fail("has " + std::to_string(size()) + " elements, element " + std::to_string(i) + " was asked for");
  return JsonValue((*value_)[rapidjson::SizeType(i)], *source_, path_ + "[" + std::to_string(i) + "]");
}

double JsonValue::number() const {
  if (!value_->IsNumber()) fail("must be a number, got " + typeName());
  const double number = value_->GetDouble();
  if (!std::isfinite(number)) fail("must be a finite number");
  return number;
}

double JsonValue::positiveNumber() const {
  const double value = number();
  if (!(value > 0)) fail("must be positive, got " + shortest(value));
  return value;
}

std::int64_t JsonValue::integer(std::int64_t lo, std::int64_t hi) const {
  if (!value_->IsNumber()) fail("must be an integer, got " + typeName());
  std::int64_t result = 0;
  if (value_->IsInt64()) {
    result = value_->GetInt64();
  } else if (value_->IsUint64()) {
    fail("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
         std::to_string(value_->GetUint64()));
  } else {
    const double number = value_->GetDouble();
    // 2^63 is exactly representable; anything at or beyond it does not fit int64.
    if (!std::isfinite(number) || number != std::floor(number) || number >= 9.2233720368547758e18 ||
        number < -9.2233720368547758e18)
      fail("must be an integer, got " + shortest(number));
    result = std::int64_t(number);
  }
  if (result < lo || result > hi)
    fail("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
         std::to_string(result));
  return result;
}

std::string JsonValue::string() const {
  if (!value_->IsString()) fail("must be a string, got " + typeName());
  return std::string(value_->GetString(), value_->GetStringLength());
}

bool JsonValue::boolean() const {
  if (!value_->IsBool()) fail("must be true or false, got " + typeName());
  return value_->GetBool();
}

std::vector<double> JsonValue::numbers(std::size_t expectedLength) const {
  if (!value_->IsArray()) fail("must be an array of " + std::to_string(expectedLength) + " numbers, got " + typeName());
  if (value_->Size() != expectedLength)
    fail("must have " + std::to_string(expectedLength) + " numbers, got " + std::to_string(value_->Size()));
  std::vector<double> result(expectedLength);
  for (std::size_t i = 0; i < expectedLength; ++i) result[i] = at(i).number();
  return result;
}

void JsonWriter::value(double number) {
  if (!std::isfinite(number)) throw Error("JSON cannot hold a non-finite number (NaN or inf)");
  const std::string text = shortest(number);
  writer_.RawValue(text.data(), text.size(), rapidjson::kNumberType);
}

void JsonWriter::value(float number) {
  if (!std::isfinite(number)) throw Error("JSON cannot hold a non-finite number (NaN or inf)");
  const std::string text = shortest(number);
  writer_.RawValue(text.data(), text.size(), rapidjson::kNumberType);
}

}  // namespace hf::io
