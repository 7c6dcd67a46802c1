#pragma once
// Thin helpers over rapidjson for the engine's small, closed file formats. A
// JsonDocument remembers its source name; a JsonValue remembers its field path, so
// every error reads like `camera.json: field "fx" must be a number, got string`.
// JsonWriter produces compact JSON text.

#include <rapidjson/document.h>
#include <rapidjson/stringbuffer.h>
#include <rapidjson/writer.h>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hf::io {

class JsonValue;

/// A parsed JSON text. Moving it keeps the JsonValues taken from it valid.
class JsonDocument {
 public:
  /// Parses `text`; a syntax error throws hf::Error "<name>:<line>:<column>: invalid
  /// JSON: <rapidjson's reason>".
  static JsonDocument parse(std::string_view text, std::string name);
  /// Reads and parses a file; the error names the file.
  static JsonDocument readFile(const std::filesystem::path& path);

  /// The top-level value, with an empty field path.
  JsonValue root() const;
  /// The name errors start with (the file path, or what parse() was given).
  const std::string& name() const { return *name_; }

 private:
  JsonDocument() = default;
  std::unique_ptr<rapidjson::Document> document_;
  std::unique_ptr<std::string> name_;
};

/// A value inside a JsonDocument (which must outlive it), with its field path.
class JsonValue {
 public:
  /// `value` and `source` must outlive this; `path` is its field path.
  JsonValue(const rapidjson::Value& value, const std::string& source, std::string path)
      : value_(&value), source_(&source), path_(std::move(path)) {}

  /// The field path, e.g. `fx` or `[0].object_transform[3]`; empty for the root.
  const std::string& path() const { return path_; }
  /// "object", "array", "string", "number", "true", "false" or "null".
  std::string typeName() const;
  /// Throws hf::Error "<source>: field "<path>" <why>" (or "<source>: <why>" at the root).
  [[noreturn]] void fail(const std::string& why) const;

  /// Type tests that never throw.
  bool isObject() const { return value_->IsObject(); }
  bool isArray() const { return value_->IsArray(); }
  bool isNumber() const { return value_->IsNumber(); }
  bool isString() const { return value_->IsString(); }

  /// Throws unless this is an object / array.
  void requireObject() const;
  void requireArray() const;
  /// Throws for a key of this object that is not in `known`, naming it and the known keys.
  void requireOnlyKeys(std::initializer_list<std::string_view> known) const;

  /// The keys of this object, in file order.
  std::vector<std::string> keys() const;
  /// True when this object has the key.
  bool has(std::string_view key) const;
  /// A required field of this object.
  JsonValue field(std::string_view key) const;
  /// An optional field of this object.
  std::optional<JsonValue> optionalField(std::string_view key) const;

  /// Number of elements of this array.
  std::size_t size() const;
  /// Element `i` of this array.
  JsonValue at(std::size_t i) const;

  /// Any number (JSON has no NaN or inf, but rapidjson's overflow gives inf: rejected).
  double number() const;
  /// A number that must be finite and > 0.
  double positiveNumber() const;
  /// An integer in [lo, hi]; 2.0 is accepted as 2, 2.5 is an error.
  std::int64_t integer(std::int64_t lo = INT64_MIN, std::int64_t hi = INT64_MAX) const;
  /// An int in [lo, hi].
  int int32(int lo = INT32_MIN, int hi = INT32_MAX) const { return int(integer(lo, hi)); }
  /// A string; throws for any other type.
  std::string string() const;
  /// true or false; throws for any other type.
  bool boolean() const;
  /// An array of exactly `expectedLength` finite numbers.
  std::vector<double> numbers(std::size_t expectedLength) const;

 private:
  const rapidjson::Value* value_;
  const std::string* source_;
  std::string path_;
};

/// Compact JSON text, built in order: `w.beginObject(); w.key("fx"); w.value(525.0); ...`.
/// Floats are written in their shortest round-trip form.
class JsonWriter {
 public:
  JsonWriter() : writer_(buffer_) {}
  /// Opens / closes an object or an array.
  void beginObject() { writer_.StartObject(); }
  void endObject() { writer_.EndObject(); }
  void beginArray() { writer_.StartArray(); }
  void endArray() { writer_.EndArray(); }
  /// The key of the next object member.
  void key(std::string_view name) { writer_.Key(name.data(), rapidjson::SizeType(name.size())); }
  /// A string value (escaped as JSON needs).
  void value(std::string_view text) { writer_.String(text.data(), rapidjson::SizeType(text.size())); }
  void value(const char* text) { value(std::string_view(text)); }
  /// true / false.
  void value(bool flag) { writer_.Bool(flag); }
  /// An integer, written exactly.
  void value(int number) { writer_.Int(number); }
  void value(std::int64_t number) { writer_.Int64(number); }
  /// A finite number in its shortest round-trip text; throws hf::Error for NaN or inf
  /// (JSON cannot hold them).
  void value(double number);
  void value(float number);
  /// null.
  void valueNull() { writer_.Null(); }
  /// An object member: the key, then its value.
  template <class T>
  void field(std::string_view name, const T& v) {
    key(name);
    value(v);
  }
  /// The text so far; complete once every object and array is closed.
  std::string text() const { return std::string(buffer_.GetString(), buffer_.GetSize()); }

 private:
  rapidjson::StringBuffer buffer_;
  rapidjson::Writer<rapidjson::StringBuffer> writer_;
};

}  // namespace hf::io
