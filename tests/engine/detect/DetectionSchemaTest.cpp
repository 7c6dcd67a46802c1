// The detection schema describes DetectorOptions: defaults, ranges, round trips; and the
// per-frame JSON line of detections.

#include <gtest/gtest.h>

#include "hf/core/Error.h"
#include "hf/detect/DetectionJson.h"
#include "hf/detect/DetectionSchema.h"

namespace hf::detect {
namespace {

TEST(DetectionSchema, DefaultsAreTheDetectorsAndWithinTheirRanges) {
  const auto& schema = detectionSchema();
  schema.validate(schema.defaults());
  schema.validate(DetectorOptions{});
  EXPECT_EQ(parameterValueText(schema.get(DetectorOptions{}, "threshold")), "0.02");
  EXPECT_EQ(parameterValueText(schema.get(DetectorOptions{}, "depth")), "0");
  EXPECT_EQ(parameterValueText(schema.get(DetectorOptions{}, "stride")), "1");
  EXPECT_EQ(parameterValueText(schema.get(DetectorOptions{}, "orientation")), "refined");
  EXPECT_EQ(parameterValueText(schema.get(DetectorOptions{}, "orientationKernel")), "45");
  EXPECT_EQ(parameterValueText(schema.get(DetectorOptions{}, "mergeDistance")), "0.05");
  for (const auto& p : schema.parameters()) {
    EXPECT_FALSE(p.spec.meaning.empty()) << p.spec.name;
    EXPECT_FALSE(p.spec.group.empty()) << p.spec.name;
  }
}

TEST(DetectionSchema, SetsEveryFieldItNames) {
  const auto& schema = detectionSchema();
  DetectorOptions o;
  schema.setText(o, "depth", "7");
  schema.setText(o, "stride", "3");
  schema.setText(o, "threshold", "0.25");
  schema.setText(o, "windowRadius", "5");
  schema.setText(o, "startSpacing", "6");
  schema.setText(o, "maxIterations", "40");
  schema.setText(o, "mergeDistance", "0.1");
  schema.setText(o, "maxDetections", "12");
  schema.setText(o, "orientation", "modal");
  schema.setText(o, "orientationKernel", "30");
  schema.setText(o, "cellsX", "80");
  schema.setText(o, "cellsY", "70");
  schema.setText(o, "cellsZ", "90");
  schema.setText(o, "zNear", "0.4");
  schema.setText(o, "zStep", "0.05");
  EXPECT_EQ(o.depth, 7);
  EXPECT_EQ(o.stride, 3);
  EXPECT_EQ(o.meanShift.threshold, 0.25f);
  EXPECT_EQ(o.meanShift.windowRadius, 5);
  EXPECT_EQ(o.meanShift.startSpacing, 6);
  EXPECT_EQ(o.meanShift.maxIterations, 40);
  EXPECT_EQ(o.meanShift.mergeDistance, 0.1f);
  EXPECT_EQ(o.meanShift.maxDetections, 12);
  EXPECT_FALSE(o.refineOrientation);
  EXPECT_EQ(o.orientationKernelDegrees, 30.0f);
  EXPECT_EQ(o.grid.nx, 80);
  EXPECT_EQ(o.grid.ny, 70);
  EXPECT_EQ(o.grid.nz, 90);
  EXPECT_EQ(o.grid.zNear, 0.4f);
  EXPECT_EQ(o.grid.zStep, 0.05f);
  // Each read gives back what was set.
  for (const auto& p : schema.parameters()) {
    DetectorOptions copy;
    schema.set(copy, p.spec.name, p.get(o));
    EXPECT_EQ(parameterValueText(p.get(copy)), parameterValueText(p.get(o))) << p.spec.name;
  }
}

TEST(DetectionSchema, OutOfRangeValuesNameTheParameter) {
  const auto& schema = detectionSchema();
  DetectorOptions o;
  const auto errorOf = [&](const char* name, const char* text) {
    try {
      schema.setText(o, name, text);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(errorOf("threshold", "1.5").find("threshold"), std::string::npos);
  EXPECT_NE(errorOf("stride", "0").find("stride"), std::string::npos);
  EXPECT_NE(errorOf("orientation", "best").find("modal"), std::string::npos);
  EXPECT_NE(errorOf("depth", "deep").find("depth"), std::string::npos);
  EXPECT_EQ(o.meanShift.threshold, 0.02f);
  EXPECT_EQ(o.stride, 1);
}

TEST(DetectionJson, OneLineWithTheFieldsAndUnitsOfTheFormat) {
  FrameDetections found;
  found.validPixels = 1200;
  found.totalVotes = 2.5;
  Detection d;
  d.classId = 2;
  d.score = 0.5f;
  d.centre = {0.25f, -0.5f, 2.0f};
  d.orientation = Eigen::Quaternionf(1.0f, 0.0f, 0.0f, 0.0f);
  d.size = {0.5f, 0.25f, 1.0f};
  found.detections.push_back(d);
  EXPECT_EQ(detectionsToJson(7, 0.25, found),
            "{\"frame\":7,\"timestamp\":0.25,\"valid_pixels\":1200,\"votes\":2.5,\"detections\":[{\"class\":2,"
            "\"score\":0.5,\"centre\":[0.25,-0.5,2],\"orientation\":[0,0,0,1],\"size\":[0.5,0.25,1]}]}");
  EXPECT_EQ(detectionsToJson(0, 0.0, FrameDetections{}),
            "{\"frame\":0,\"timestamp\":0,\"valid_pixels\":0,\"votes\":0,\"detections\":[]}");
}

}  // namespace
}  // namespace hf::detect
