// boxes.json: the world-frame boxes hf annotate reads (and hf synth writes): round trip
// and every kind of bad input named by file and field.

#include "hf/annotate/BoxesFile.h"

#include <gtest/gtest.h>

#include <fstream>

#include "TestSupport.h"
#include "hf/core/Error.h"

namespace hf::annotate {
namespace {

std::string errorOfParse(const std::string& boxes) {
  try {
    parseBoxesJson(R"({"version":1,"origin":"base_centre","boxes":[)" + boxes + "]}", "b.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const char* kGood = R"({"id":1,"class":2,"pose":[0.5,0,0,0,0,0,1],"size":[0.4,0.5,0.9]})";

TEST(BoxesFile, WriteThenReadGivesTheSameBoxes) {
  const auto folder = hf::test::freshTempDir("boxes");
  WorldBox a{1, 2, "office", poseFromTum(0.5f, -1.0f, 0.0f, 0.0f, 0.0f, 0.38268343f, 0.92387953f), {0.4f, 0.5f, 0.9f}};
  WorldBox b{7, 1, "", Pose::Identity(), {1.0f, 2.0f, 3.0f}};
  writeBoxesFile(folder / "b.json", {a, b});
  const std::vector<WorldBox> read = readBoxesFile(folder / "b.json");
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].id, 1);
  EXPECT_EQ(read[0].classId, 2);
  EXPECT_EQ(read[0].model, "office");
  EXPECT_TRUE(read[0].worldFromObject.isApprox(a.worldFromObject, 1e-6f));
  EXPECT_EQ(read[0].size, a.size);
  EXPECT_EQ(read[1].id, 7);
  EXPECT_TRUE(read[1].model.empty());
}

TEST(BoxesFile, AGoodBoxParses) { EXPECT_EQ(errorOfParse(kGood), ""); }

TEST(BoxesFile, UnknownFieldIsAnErrorNamingIt) {
  const std::string e = errorOfParse(R"({"id":1,"class":2,"pose":[0,0,0,0,0,0,1],"size":[1,1,1],"colour":3})");
  EXPECT_NE(e.find("b.json"), std::string::npos) << e;
  EXPECT_NE(e.find("colour"), std::string::npos) << e;
}

TEST(BoxesFile, ZeroOrNegativeSizeIsAnErrorNamingTheField) {
  for (const char* size : {"[0,1,1]", "[1,-0.5,1]", "[1,1,0]"}) {
    const std::string e = errorOfParse(std::string(R"({"id":1,"class":2,"pose":[0,0,0,0,0,0,1],"size":)") + size + "}");
    EXPECT_NE(e.find("b.json"), std::string::npos) << e;
    EXPECT_NE(e.find("size"), std::string::npos) << e;
  }
}

TEST(BoxesFile, NanOrInfinitePoseIsAnError) {
  for (const char* pose : {"[NaN,0,0,0,0,0,1]", "[0,0,0,0,0,0,0]", "[0,0,-Infinity,0,0,0,1]"}) {
    const std::string e = errorOfParse(std::string(R"({"id":1,"class":2,"size":[1,1,1],"pose":)") + pose + "}");
    EXPECT_NE(e.find("b.json"), std::string::npos) << pose << ": " << e;
    EXPECT_NE(e.find("pose"), std::string::npos) << pose << ": " << e;
  }
  // A number beyond double is a syntax error, named by file, line and column.
  EXPECT_NE(errorOfParse(R"({"id":1,"class":2,"size":[1,1,1],"pose":[0,0,1e999,0,0,0,1]})").find("b.json:1:"),
            std::string::npos);
}

TEST(BoxesFile, AnIdUsedTwiceIsAnError) {
  const std::string e = errorOfParse(std::string(kGood) + "," + kGood);
  EXPECT_NE(e.find("b.json"), std::string::npos) << e;
  EXPECT_NE(e.find("id"), std::string::npos) << e;
  EXPECT_NE(e.find("repeats"), std::string::npos) << e;
}

TEST(BoxesFile, ClassBelowOneIsAnError) {
  for (const char* cls : {"0", "-3"}) {
    const std::string e = errorOfParse(std::string(R"({"id":1,"pose":[0,0,0,0,0,0,1],"size":[1,1,1],"class":)") + cls + "}");
    EXPECT_NE(e.find("b.json"), std::string::npos) << e;
    EXPECT_NE(e.find("class"), std::string::npos) << e;
  }
}

TEST(BoxesFile, MissingFileIsAnErrorNamingIt) {
  try {
    readBoxesFile("/nonexistent/boxes.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/boxes.json"), std::string::npos);
  }
}

TEST(BoxesFile, ValidationRejectsBoxesMadeInCode) {
  WorldBox box{1, 1, "", Pose::Identity(), {1.0f, 1.0f, 1.0f}};
  EXPECT_NO_THROW(validateWorldBox(box, "click"));
  WorldBox flat = box;
  flat.size.z() = 0.0f;
  EXPECT_THROW(validateWorldBox(flat, "click"), Error);
  WorldBox nan = box;
  nan.worldFromObject.translation().x() = std::nanf("");
  EXPECT_THROW(validateWorldBox(nan, "click"), Error);
  WorldBox noClass = box;
  noClass.classId = 0;
  EXPECT_THROW(validateWorldBox(noClass, "click"), Error);
  EXPECT_THROW(validateWorldBoxes({box, box}, "click"), Error);
}

TEST(BoxesFile, CentreIsHalfTheHeightAboveTheBase) {
  WorldBox box{1, 1, "", poseFromTum(1.0f, 2.0f, 0.5f, 0.0f, 0.0f, 0.0f, 1.0f), {0.4f, 0.6f, 1.0f}};
  EXPECT_TRUE(boxCentreWorld(box).isApprox(Eigen::Vector3f(1.0f, 2.0f, 1.0f)));
}

}  // namespace
}  // namespace hf::annotate
