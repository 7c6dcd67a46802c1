// fusionSchema(): its defaults are FusionOptions{}'s and valid, values round-trip as
// typed, the angle travels in degrees, and bad values name the parameter.

#include "hf/fusion/FusionSchema.h"

#include <gtest/gtest.h>

#include <set>

#include "hf/core/Error.h"

namespace hf::fusion {
namespace {

TEST(FusionSchema, DefaultsAreTheEnginesAndWithinTheirRanges) {
  const ParameterSchema<FusionOptions>& schema = fusionSchema();
  EXPECT_NO_THROW(schema.validate(FusionOptions{}));
  std::set<std::string> names;
  for (const Parameter<FusionOptions>& p : schema.parameters()) {
    EXPECT_TRUE(names.insert(p.spec.name).second) << "two parameters are called " << p.spec.name;
    EXPECT_FALSE(p.spec.meaning.empty()) << p.spec.name;
    EXPECT_FALSE(p.spec.group.empty()) << p.spec.name;
  }
  EXPECT_EQ(parameterValueText(schema.get(schema.defaults(), "volumeSize")), "2");
  EXPECT_EQ(parameterValueText(schema.get(schema.defaults(), "icpDistanceThreshold")), "0.1") << "floats read as typed";
  EXPECT_EQ(parameterValueText(schema.get(schema.defaults(), "minConstraint")), "0.0025");
  EXPECT_EQ(std::get<std::int64_t>(schema.get(schema.defaults(), "icpIterationsHalf")), 5);
}

TEST(FusionSchema, SetsTheOptionsAndTheAngleTravelsInDegrees) {
  const ParameterSchema<FusionOptions>& schema = fusionSchema();
  FusionOptions options;
  schema.setText(options, "voxelsPerSide", "512");
  schema.setText(options, "truncation", "0.03");
  schema.setText(options, "icpIterationsQuarter", "0");
  schema.setText(options, "colorVolume", "false");
  schema.setText(options, "icpAngleThreshold", "20");
  EXPECT_EQ(options.voxelsPerSide, 512);
  EXPECT_FLOAT_EQ(options.truncation, 0.03f);
  EXPECT_EQ(options.icpIterations[2], 0);
  EXPECT_FALSE(options.colorVolume);
  EXPECT_FLOAT_EQ(options.icpAngleThreshold, float(20.0 * 3.14159265358979323846 / 180.0));
  EXPECT_EQ(parameterValueText(schema.get(options, "icpAngleThreshold")), "20");
  EXPECT_NO_THROW(options.validate());
}

TEST(FusionSchema, AValueOutOfRangeNamesTheParameter) {
  FusionOptions options;
  try {
    fusionSchema().setText(options, "normalSpan", "5");
    FAIL() << "a normal span of 5 voxels is out of range";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("normalSpan"), std::string::npos) << e.what();
  }
  EXPECT_EQ(options.normalSpan, 2) << "unchanged";
  EXPECT_THROW(fusionSchema().setText(options, "noSuchParameter", "1"), Error);
}

}  // namespace
}  // namespace hf::fusion
