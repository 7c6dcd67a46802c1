#include "hf/io/ObjectAnnotationJson.h"

#include <gtest/gtest.h>

#include "IoTestHelpers.h"
#include "TestSupport.h"

namespace hf::io {
namespace {

using test::errorOf;

ObjectAnnotation chair() {
  ObjectAnnotation object;
  object.id = 3;
  object.classId = 2;
  object.cameraFromObject = poseFromTum(0.25f, -0.125f, 2.0f, 0.0f, 0.0f, 0.38268343f, 0.92387953f);
  object.size = Eigen::Vector3f(0.45f, 0.52f, 0.93f);
  return object;
}

TEST(ObjectAnnotationJson, ParsesTheDesignExample) {
  const auto objects =
      parseObjectAnnotations(R"([{"id":1,"class":2,"object_transform":[0.1,0.2,1.5,0,0,0,1,0.4,0.5,0.6]}])", "f.json");
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].id, 1);
  EXPECT_EQ(objects[0].classId, 2);
  EXPECT_TRUE(objects[0].cameraFromObject.translation().isApprox(Eigen::Vector3f(0.1f, 0.2f, 1.5f)));
  EXPECT_TRUE(objects[0].cameraFromObject.linear().isIdentity());
  EXPECT_EQ(objects[0].size, Eigen::Vector3f(0.4f, 0.5f, 0.6f));
}

TEST(ObjectAnnotationJson, EmptyListIsNoObjects) { EXPECT_TRUE(parseObjectAnnotations("[]", "f.json").empty()); }

TEST(ObjectAnnotationJson, WriteThenParseGivesTheSameObjects) {
  const std::vector<ObjectAnnotation> objects{chair(), chair()};
  const auto parsed = parseObjectAnnotations(objectAnnotationsToJson(objects), "f.json");
  ASSERT_EQ(parsed.size(), 2u);
  EXPECT_EQ(parsed[0].id, 3);
  EXPECT_EQ(parsed[0].size, objects[0].size);
  EXPECT_EQ(parsed[0].cameraFromObject.translation(), objects[0].cameraFromObject.translation());
  EXPECT_TRUE(parsed[0].cameraFromObject.linear().isApprox(objects[0].cameraFromObject.linear(), 1e-6f));
  // A second round trip is bit-exact: the text is a fixed point.
  EXPECT_EQ(objectAnnotationsToJson(parsed), objectAnnotationsToJson(objects));
}

TEST(ObjectAnnotationJson, VisibleFractionIsOptionalAndRoundTrips) {
  ObjectAnnotation seen = chair();
  seen.visibleFraction = 0.625f;
  const std::string text = objectAnnotationsToJson({chair(), seen});
  EXPECT_EQ(text.find("visib_fract"), text.rfind("visib_fract"));  // written once: unknown is left out
  const auto parsed = parseObjectAnnotations(text, "f.json");
  ASSERT_EQ(parsed.size(), 2u);
  EXPECT_LT(parsed[0].visibleFraction, 0.0f);
  EXPECT_EQ(parsed[1].visibleFraction, 0.625f);
  EXPECT_NE(errorOf([] {
              parseObjectAnnotations(R"([{"id":1,"class":2,"visib_fract":1.5,"object_transform":[0,0,1,0,0,0,1,1,1,1]}])",
                                     "f.json");
            }).find("visib_fract"),
            std::string::npos);
}

TEST(ObjectAnnotationJson, QuaternionIsWrittenScalarLast) {
  const std::string text = objectAnnotationsToJson({chair()});
  EXPECT_NE(text.find("\"object_transform\":[0.25,-0.125,2,0,0,0.382683"), std::string::npos) << text;
  EXPECT_NE(text.find(",0.923879"), std::string::npos) << text;
}

TEST(ObjectAnnotationJson, BadInputNamesTheFileAndTheField) {
  struct Case {
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {R"({"id":1})", "top-level value must be an array, got object"},
      {R"([{"id":"1","class":2,"object_transform":[0,0,1,0,0,0,1,1,1,1]}])", "field \"[0].id\" must be an integer, got string"},
      {R"([{"id":1,"object_transform":[0,0,1,0,0,0,1,1,1,1]}])", "field \"[0].class\" is missing"},
      {R"([{"id":1,"class":2,"object_transform":[0,0,1,0,0,0,1,1,1]}])", "must have 10 numbers, got 9"},
      {R"([{"id":1,"class":2,"object_transform":[0,0,NaN,0,0,0,1,1,1,1]}])", "field \"[0].object_transform[2]\" must be a finite number"},
      {R"([{"id":1,"class":2,"object_transform":[0,0,1,0,0,0,-Infinity,1,1,1]}])", "object_transform[6]\" must be a finite number"},
      {R"([{"id":1,"class":2,"object_transform":[0,0,1,0,0,0,1,1,0,1]}])", "object_transform[8]\" (box edge length) must be positive"},
      {R"([{"id":1,"class":2,"object_transform":[0,0,1,0,0,0,1,1,1,-2]}])", "(box edge length) must be positive"},
      {R"([{"id":1,"class":2,"object_transform":[0,0,1,0,0,0,0,1,1,1]}])", "quaternion is zero"},
      {R"([{"id":1,"class":2,"object_transform":[1e39,0,1,0,0,0,1,1,1,1]}])", "out of the float range"},
      {R"([{"id":-1,"class":2,"object_transform":[0,0,1,0,0,0,1,1,1,1]}])", "field \"[0].id\" must be an integer in [0, 65535]"},
      {R"([{"id":1,"class":2,"object_transform":[0,0,1,0,0,0,1,1,1,1],"score":1}])", "unknown field \"[0].score\""},
      {R"([{"id":1,"class":2,"object_transform":[0,0,1,0,0,0,1,1,1,1]},])", "f.json:1:"},
      {R"([{"id":1,"class":2,"object_transform":"0 0 1"}])", "must be an array of 10 numbers, got string"},
  };
  for (const Case& c : cases) {
    const std::string message = errorOf([&] { parseObjectAnnotations(c.text, "f.json"); });
    EXPECT_EQ(message.rfind("f.json", 0), 0u) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.text << "\n -> " << message;
  }
}

TEST(ObjectAnnotationJson, WritingAnInvalidObjectIsAnError) {
  ObjectAnnotation object = chair();
  object.size.y() = 0;
  EXPECT_NE(errorOf([&] { objectAnnotationsToJson({object}); }).find("box size must be finite and positive"),
            std::string::npos);
  object = chair();
  object.cameraFromObject.translation().x() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(errorOf([&] { objectAnnotationsToJson({object}); }).find("non-finite"), std::string::npos);
}

TEST(ObjectAnnotationJson, ReadFileNamesTheFile) {
  const auto dir = hf::test::freshTempDir("objects");
  test::writeText(dir / "frame-000007.json", "[{]");
  const std::string message = errorOf([&] { readObjectAnnotations(dir / "frame-000007.json"); });
  EXPECT_NE(message.find("frame-000007.json:1:"), std::string::npos) << message;
}

}  // namespace
}  // namespace hf::io
