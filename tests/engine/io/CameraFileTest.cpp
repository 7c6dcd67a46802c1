#include "hf/io/CameraFile.h"

#include <gtest/gtest.h>

#include "IoTestHelpers.h"
#include "TestSupport.h"

namespace hf::io {
namespace {

using test::errorOf;

TEST(CameraFile, ParsesTheDesignExample) {
  const DatasetInfo info = parseCameraJson(
      R"({"fx":525,"fy":525,"cx":319.5,"cy":239.5,"width":640,"height":480,"depth_unit_m":0.001})", "camera.json");
  EXPECT_EQ(info.intrinsics, Intrinsics::kinectV1());
  EXPECT_EQ(info.depthUnitMetres, 0.001);
}

TEST(CameraFile, DepthUnitIsOptionalAndDefaultsToMillimetres) {
  const DatasetInfo info =
      parseCameraJson(R"({"fx":500,"fy":501,"cx":300,"cy":200,"width":320,"height":240})", "camera.json");
  EXPECT_EQ(info.depthUnitMetres, 0.001);
  EXPECT_EQ(info.intrinsics.width, 320);
}

TEST(CameraFile, WriteThenReadGivesTheSameValuesExactly) {
  const auto dir = hf::test::freshTempDir("camera");
  DatasetInfo info;
  info.intrinsics = Intrinsics{517.3f, 516.5f, 318.6f, 255.3f, 640, 480};
  info.depthUnitMetres = 1.0 / 5000.0;
  writeCameraFile(dir / "camera.json", info);
  EXPECT_EQ(readCameraFile(dir / "camera.json"), info);
  EXPECT_EQ(test::temporaryFiles(dir), 0);
}

TEST(CameraFile, TextIsCompactJsonInTheDocumentedKeyOrder) {
  EXPECT_EQ(cameraJson(DatasetInfo{}),
            R"({"fx":525,"fy":525,"cx":319.5,"cy":239.5,"width":640,"height":480,"depth_unit_m":0.001})");
}

TEST(CameraFile, WrongTypeNamesTheFieldAndTypes) {
  EXPECT_EQ(errorOf([] { parseCameraJson(R"({"fx":"525","fy":525,"cx":1,"cy":1,"width":2,"height":2})", "camera.json"); }),
            "camera.json: field \"fx\" must be a number, got string");
}

TEST(CameraFile, MissingFieldIsNamed) {
  const std::string message = errorOf([] { parseCameraJson(R"({"fx":525,"fy":525,"cx":1,"cy":1,"width":2})", "c.json"); });
  EXPECT_EQ(message, "c.json: field \"height\" is missing");
}

TEST(CameraFile, UnknownKeyIsAnError) {
  const std::string message =
      errorOf([] { parseCameraJson(R"({"fx":1,"fy":1,"cx":1,"cy":1,"width":2,"height":2,"k1":0.1})", "c.json"); });
  EXPECT_NE(message.find("unknown field \"k1\""), std::string::npos) << message;
}

TEST(CameraFile, InvalidValuesAreRejected) {
  // Zero focal length, fractional and negative size, zero depth unit, float overflow.
  for (const char* text : {R"({"fx":0,"fy":1,"cx":1,"cy":1,"width":2,"height":2})",
                           R"({"fx":1,"fy":1,"cx":1,"cy":1,"width":2.5,"height":2})",
                           R"({"fx":1,"fy":1,"cx":1,"cy":1,"width":-2,"height":2})",
                           R"({"fx":1,"fy":1,"cx":1,"cy":1,"width":2,"height":2,"depth_unit_m":0})",
                           R"({"fx":1e300,"fy":1,"cx":1,"cy":1,"width":2,"height":2})",
                           R"({"fx":NaN,"fy":1,"cx":1,"cy":1,"width":2,"height":2})", R"([])", R"(null)"}) {
    const std::string message = errorOf([&] { parseCameraJson(text, "camera.json"); });
    EXPECT_EQ(message.rfind("camera.json", 0), 0u) << text << " -> " << message;
  }
}

TEST(CameraFile, MissingFileIsNamed) {
  const auto dir = hf::test::freshTempDir("camera");
  EXPECT_NE(errorOf([&] { readCameraFile(dir / "camera.json"); }).find((dir / "camera.json").string()), std::string::npos);
}

}  // namespace
}  // namespace hf::io
