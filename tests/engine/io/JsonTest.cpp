#include "hf/io/Json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "IoTestHelpers.h"
#include "TestSupport.h"

namespace hf::io {
namespace {

using test::errorOf;

TEST(Json, SyntaxErrorGivesFileLineColumnAndReason) {
  const std::string message = errorOf([] { JsonDocument::parse("{\n  \"fx\": 1,\n  \"fy\" 2\n}", "camera.json"); });
  EXPECT_NE(message.find("camera.json:3:"), std::string::npos) << message;
  EXPECT_NE(message.find("invalid JSON"), std::string::npos) << message;
  EXPECT_NE(message.find("colon"), std::string::npos) << message;  // rapidjson's reason
}

TEST(Json, TrailingGarbageIsAnError) {
  EXPECT_NE(errorOf([] { JsonDocument::parse("[1] [2]", "a.json"); }).find("a.json:1:"), std::string::npos);
}

TEST(Json, EmptyTextIsAnError) { EXPECT_NE(errorOf([] { JsonDocument::parse("", "e.json"); }).find("e.json"), std::string::npos); }

TEST(Json, WrongTypeNamesFileFieldAndBothTypes) {
  const JsonDocument doc = JsonDocument::parse(R"({"fx":"525"})", "camera.json");
  EXPECT_EQ(errorOf([&] { doc.root().field("fx").number(); }), "camera.json: field \"fx\" must be a number, got string");
}

TEST(Json, NestedPathsNameArrayElements) {
  const JsonDocument doc = JsonDocument::parse(R"([{"t":[1,2,true]}])", "f.json");
  const std::string message = errorOf([&] { doc.root().at(0).field("t").numbers(3); });
  EXPECT_EQ(message, "f.json: field \"[0].t[2]\" must be a number, got true");
}

TEST(Json, MissingFieldIsNamed) {
  const JsonDocument doc = JsonDocument::parse(R"({"a":{"b":1}})", "x.json");
  EXPECT_EQ(errorOf([&] { doc.root().field("a").field("c"); }), "x.json: field \"a.c\" is missing");
  EXPECT_EQ(errorOf([&] { doc.root().field("z"); }), "x.json: field \"z\" is missing");
}

TEST(Json, UnknownKeysAreRejectedWhereTheFormatIsClosed) {
  const JsonDocument doc = JsonDocument::parse(R"({"fx":1,"focal":2})", "camera.json");
  const std::string message = errorOf([&] { doc.root().requireOnlyKeys({"fx", "fy"}); });
  EXPECT_NE(message.find("unknown field \"focal\""), std::string::npos) << message;
  EXPECT_NE(message.find("fx, fy"), std::string::npos) << message;
  EXPECT_NO_THROW(JsonDocument::parse(R"({"fx":1})", "c").root().requireOnlyKeys({"fx", "fy"}));
}

TEST(Json, NumberArrayMustHaveTheExpectedLength) {
  const JsonDocument doc = JsonDocument::parse("[1,2,3]", "n.json");
  EXPECT_EQ(doc.root().numbers(3), (std::vector<double>{1, 2, 3}));
  EXPECT_NE(errorOf([&] { doc.root().numbers(4); }).find("must have 4 numbers, got 3"), std::string::npos);
}

TEST(Json, NanAndInfinityAreParsedButRejectedAsNumbers) {
  const JsonDocument doc = JsonDocument::parse("[NaN, Infinity, -Infinity]", "n.json");
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NE(errorOf([&] { doc.root().at(i).number(); }).find("must be a finite number"), std::string::npos);
}

TEST(Json, IntegersAcceptWholeDoublesAndCheckTheRange) {
  const JsonDocument doc = JsonDocument::parse("[2, 2.0, 2.5, -1, 1e30, 18446744073709551615]", "i.json");
  const JsonValue root = doc.root();
  EXPECT_EQ(root.at(0).int32(0, 10), 2);
  EXPECT_EQ(root.at(1).int32(0, 10), 2);
  EXPECT_NE(errorOf([&] { root.at(2).int32(); }).find("must be an integer"), std::string::npos);
  EXPECT_NE(errorOf([&] { root.at(3).int32(0); }).find("in [0,"), std::string::npos);
  EXPECT_NE(errorOf([&] { root.at(4).integer(); }).find("must be an integer"), std::string::npos);
  EXPECT_NE(errorOf([&] { root.at(5).integer(); }).find("must be an integer"), std::string::npos);
}

TEST(Json, PositiveNumberRejectsZeroAndNegative) {
  const JsonDocument doc = JsonDocument::parse("[0, -1, 0.5]", "p.json");
  EXPECT_NE(errorOf([&] { doc.root().at(0).positiveNumber(); }).find("must be positive"), std::string::npos);
  EXPECT_NE(errorOf([&] { doc.root().at(1).positiveNumber(); }).find("must be positive"), std::string::npos);
  EXPECT_EQ(doc.root().at(2).positiveNumber(), 0.5);
}

TEST(Json, DeepNestingIsAnErrorOrAValueNeverACrash) {
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  EXPECT_NO_THROW(JsonDocument::parse(deep, "deep.json"));
  EXPECT_THROW(JsonDocument::parse(std::string(200000, '['), "deep.json"), Error);
}

TEST(Json, WriterIsCompactAndFloatsRoundTripExactly) {
  JsonWriter writer;
  writer.beginObject();
  writer.key("a");
  writer.value(0.1f);
  writer.key("b");
  writer.value(525.0f);
  writer.key("c");
  writer.value("x\"y");
  writer.endObject();
  EXPECT_EQ(writer.text(), R"({"a":0.1,"b":525,"c":"x\"y"})");

  // Shortest float text parses back to the same float for awkward values too.
  std::uint32_t state = 12345;
  for (int i = 0; i < 20000; ++i) {
    state = state * 1664525u + 1013904223u;
    float value;
    const std::uint32_t bits = state;
    std::memcpy(&value, &bits, sizeof value);
    if (!std::isfinite(value)) continue;
    JsonWriter w;
    w.beginArray();
    w.value(value);
    w.endArray();
    const JsonDocument doc = JsonDocument::parse(w.text(), "round");
    ASSERT_EQ(float(doc.root().at(0).number()), value) << w.text();
  }
}

TEST(Json, VeryLongNumbersParseWithoutReadingOutOfBounds) {
  // Found by fuzzing: rapidjson's full-precision path indexed past its power table.
  const std::string number = "2.1444009999999499999999999994" + std::string(90, '0') + "9999949999999999994" +
                             std::string(200, '0');
  const JsonDocument doc = JsonDocument::parse("[" + number + "]", "long.json");
  EXPECT_NEAR(doc.root().at(0).number(), 2.1444009999999499, 1e-12);
}

TEST(Json, WriterRefusesNonFiniteNumbers) {
  JsonWriter writer;
  writer.beginArray();
  EXPECT_THROW(writer.value(std::numeric_limits<double>::quiet_NaN()), Error);
  EXPECT_THROW(writer.value(std::numeric_limits<float>::infinity()), Error);
}

TEST(Json, ReadFileNamesAMissingFile) {
  const auto dir = hf::test::freshTempDir("json");
  const std::string message = errorOf([&] { JsonDocument::readFile(dir / "nope.json"); });
  EXPECT_NE(message.find("nope.json"), std::string::npos) << message;
}

}  // namespace
}  // namespace hf::io
