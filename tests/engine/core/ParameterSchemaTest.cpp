// ParameterSchema: checked setting by name from values and from text, validation,
// presets, and error messages that name the parameter.

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

#include "hf/core/ParameterSchema.h"

namespace hf {
namespace {

struct Toy {
  int count = 3;
  double ratio = 0.5;
  bool on = false;
  std::string mode = "fast";
  std::string label = "x";
  std::int64_t seed = 7;
  friend bool operator==(const Toy&, const Toy&) = default;
};

ParameterSpec spec(const char* name, ParameterType type, double lo, double hi, const char* unit = "") {
  ParameterSpec s;
  s.name = name;
  s.type = type;
  s.minimum = lo;
  s.maximum = hi;
  s.unit = unit;
  return s;
}

ParameterSchema<Toy> toySchema() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  ParameterSpec mode = spec("mode", ParameterType::Choice, -inf, inf);
  mode.choices = {"fast", "slow"};
  std::vector<Parameter<Toy>> parameters{
      {spec("count", ParameterType::Integer, 1, 10), [](const Toy& t) { return ParameterValue(std::int64_t(t.count)); },
       [](Toy& t, const ParameterValue& v) { t.count = int(std::get<std::int64_t>(v)); }},
      {spec("ratio", ParameterType::Real, 0, 1, "m"), [](const Toy& t) { return ParameterValue(t.ratio); },
       [](Toy& t, const ParameterValue& v) { t.ratio = std::get<double>(v); }},
      {spec("on", ParameterType::Boolean, -inf, inf), [](const Toy& t) { return ParameterValue(t.on); },
       [](Toy& t, const ParameterValue& v) { t.on = std::get<bool>(v); }},
      {mode, [](const Toy& t) { return ParameterValue(t.mode); },
       [](Toy& t, const ParameterValue& v) { t.mode = std::get<std::string>(v); }},
      {spec("label", ParameterType::Text, -inf, inf), [](const Toy& t) { return ParameterValue(t.label); },
       [](Toy& t, const ParameterValue& v) { t.label = std::get<std::string>(v); }},
      {spec("seed", ParameterType::Integer, 0, double(std::numeric_limits<std::int64_t>::max())),
       [](const Toy& t) { return ParameterValue(t.seed); },
       [](Toy& t, const ParameterValue& v) { t.seed = std::get<std::int64_t>(v); }},
  };
  Toy big;
  big.count = 10;
  return ParameterSchema<Toy>("toy options", std::move(parameters), Toy{}, {{"big", big}});
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ParameterSchema, SetChecksTheRangeAndTheMessageNamesSetAndParameter) {
  const auto schema = toySchema();
  Toy t;
  schema.set(t, "count", std::int64_t(4));
  EXPECT_EQ(t.count, 4);
  EXPECT_EQ(errorOf([&] { schema.set(t, "count", std::int64_t(11)); }),
            "toy options: count must be in [1, 10], got 11");
  EXPECT_EQ(errorOf([&] { schema.set(t, "ratio", 1.5); }), "toy options: ratio must be in [0, 1] m, got 1.5");
  EXPECT_EQ(errorOf([&] { schema.set(t, "mode", std::string("quick")); }),
            "toy options: mode must be one of fast, slow, got 'quick'");
  EXPECT_EQ(errorOf([&] { schema.set(t, "on", std::int64_t(1)); }), "toy options: on must be true or false");
  EXPECT_EQ(t.count, 4);  // a refused value changes nothing
}

TEST(ParameterSchema, AnIntegerGivenForARealIsTheReal) {
  const auto schema = toySchema();
  Toy t;
  schema.set(t, "ratio", std::int64_t(1));
  EXPECT_EQ(t.ratio, 1.0);
}

TEST(ParameterSchema, SetTextParsesEveryType) {
  const auto schema = toySchema();
  Toy t;
  schema.setText(t, "count", "9");
  schema.setText(t, "ratio", "0.25");
  schema.setText(t, "mode", "slow");
  schema.setText(t, "label", "a b");
  schema.setText(t, "seed", "9223372036854775807");
  EXPECT_EQ(t.count, 9);
  EXPECT_EQ(t.ratio, 0.25);
  EXPECT_EQ(t.mode, "slow");
  EXPECT_EQ(t.label, "a b");
  EXPECT_EQ(t.seed, std::numeric_limits<std::int64_t>::max());
  // Booleans as CURFIL's options spell them, in any case.
  for (const char* yes : {"true", "1", "yes", "on", "True", "YES"}) {
    t.on = false;
    schema.setText(t, "on", yes);
    EXPECT_TRUE(t.on) << yes;
  }
  for (const char* no : {"false", "0", "no", "off", "FALSE"}) {
    t.on = true;
    schema.setText(t, "on", no);
    EXPECT_FALSE(t.on) << no;
  }
}

TEST(ParameterSchema, BadTextNamesTheParameter) {
  const auto schema = toySchema();
  Toy t;
  EXPECT_EQ(errorOf([&] { schema.setText(t, "count", "two"); }), "count: 'two' is not a whole number");
  EXPECT_EQ(errorOf([&] { schema.setText(t, "count", "2.5"); }), "count: '2.5' is not a whole number");
  EXPECT_EQ(errorOf([&] { schema.setText(t, "count", ""); }), "count: '' is not a whole number");
  EXPECT_EQ(errorOf([&] { schema.setText(t, "count", "0"); }), "count must be in [1, 10], got 0");
  EXPECT_EQ(errorOf([&] { schema.setText(t, "seed", "99999999999999999999"); }),
            "seed: '99999999999999999999' is out of range");
  EXPECT_EQ(errorOf([&] { schema.setText(t, "ratio", "x"); }), "ratio: 'x' is not a number");
  EXPECT_EQ(errorOf([&] { schema.setText(t, "ratio", "inf"); }), "ratio must be a finite number, got inf");
  EXPECT_EQ(errorOf([&] { schema.setText(t, "on", "maybe"); }), "on: 'maybe' is not true or false");
  EXPECT_EQ(errorOf([&] { schema.setText(t, "nope", "1"); }), "toy options: no parameter 'nope'");
}

TEST(ParameterSchema, AnIntegerBoundAtInt64MaxPrintsAsIt) {
  const auto schema = toySchema();
  Toy t;
  EXPECT_EQ(errorOf([&] { schema.set(t, "seed", std::int64_t(-1)); }),
            "toy options: seed must be in [0, 9223372036854775807], got -1");
}

TEST(ParameterSchema, ValidateNamesTheFirstParameterOutOfRange) {
  const auto schema = toySchema();
  Toy t;
  EXPECT_NO_THROW(schema.validate(t));
  t.ratio = -1.0;
  t.count = 0;
  EXPECT_EQ(errorOf([&] { schema.validate(t); }), "toy options: count must be in [1, 10], got 0");
}

TEST(ParameterSchema, PresetsAndLookups) {
  const auto schema = toySchema();
  EXPECT_EQ(schema.preset("big").count, 10);
  EXPECT_EQ(errorOf([&] { schema.preset("small"); }), "toy options: no preset 'small' (presets: big)");
  ASSERT_NE(schema.find("ratio"), nullptr);
  EXPECT_EQ(schema.find("ratio")->spec.unit, "m");
  EXPECT_EQ(schema.find("nope"), nullptr);
  EXPECT_EQ(std::get<std::int64_t>(schema.get(Toy{}, "count")), 3);
  EXPECT_EQ(schema.defaults(), Toy{});
}

TEST(ParameterSchema, ValueTextIsWhatAUserTypes) {
  EXPECT_EQ(parameterValueText(std::int64_t(-3)), "-3");
  EXPECT_EQ(parameterValueText(0.1), "0.1");
  EXPECT_EQ(parameterValueText(50.0), "50");
  EXPECT_EQ(parameterValueText(true), "true");
  EXPECT_EQ(parameterValueText(std::string("classUniform")), "classUniform");
}

}  // namespace
}  // namespace hf
