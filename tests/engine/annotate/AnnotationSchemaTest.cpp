// annotationSchema() and mergeProject(): a run's settings override the project file's,
// the source becomes absolute, boxes join from frame 0, bad settings name themselves.

#include "hf/annotate/AnnotationSchema.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "hf/core/Error.h"

namespace hf::annotate {
namespace {

TEST(AnnotationSchema, DefaultsAreANewProjectsAndWithinTheirRanges) {
  const ParameterSchema<AnnotationProject>& schema = annotationSchema();
  EXPECT_NO_THROW(schema.validate(AnnotationProject{}));
  EXPECT_EQ(parameterValueText(schema.get(schema.defaults(), "volumeSize")), "2");
  EXPECT_EQ(parameterValueText(schema.get(schema.defaults(), "volumeVoxels")), "256");
  EXPECT_EQ(parameterValueText(schema.get(schema.defaults(), "photometricWeight")), "0.01");
  EXPECT_EQ(parameterValueText(schema.get(schema.defaults(), "gapNeighbours")), std::to_string(kDefaultGapNeighbours));
  for (const Parameter<AnnotationProject>& p : schema.parameters()) EXPECT_FALSE(p.spec.meaning.empty()) << p.spec.name;
}

TEST(AnnotationSchema, GivenSettingsOverrideTheProjectAndTheRestStays) {
  AnnotationProject fromFile;
  fromFile.source = "relative/sequence";
  fromFile.volume.size = 3.0f;
  fromFile.volume.voxels = 512;
  fromFile.every = 4;
  fromFile.mask.fillGaps = false;
  ProjectOverrides overrides;
  overrides.settings = {{"volumeVoxels", std::int64_t(128)}, {"groundTruthPoses", true}, {"minVisibleFraction", 0.25}};
  overrides.boxes = {WorldBox{5, 2, "", Pose::Identity(), Eigen::Vector3f(0.5f, 0.5f, 0.9f)}};
  const AnnotationProject merged = mergeProject(fromFile, overrides);
  EXPECT_EQ(merged.volume.voxels, 128);
  EXPECT_TRUE(merged.useGroundTruthPoses);
  EXPECT_FLOAT_EQ(merged.mask.minVisibleFraction, 0.25f);
  EXPECT_FLOAT_EQ(merged.volume.size, 3.0f) << "not given: the project's";
  EXPECT_EQ(merged.every, 4);
  EXPECT_FALSE(merged.mask.fillGaps);
  EXPECT_EQ(merged.source, (std::filesystem::current_path() / "relative/sequence").lexically_normal().string());
  ASSERT_EQ(merged.boxesAt(0).size(), 1u);
  EXPECT_EQ(merged.boxesAt(0)[0].id, 5);

  overrides = {};
  overrides.source = "openni";
  EXPECT_EQ(mergeProject(fromFile, overrides).source, "openni");
  EXPECT_EQ(mergeProject(AnnotationProject{}, {}).source, "openni") << "no source: the live sensor";
}

TEST(AnnotationSchema, ABadSettingNamesItself) {
  ProjectOverrides overrides;
  overrides.settings = {{"gapNeighbours", std::int64_t(9)}};
  try {
    mergeProject(AnnotationProject{}, overrides);
    FAIL() << "9 neighbours of 8";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("gapNeighbours"), std::string::npos) << e.what();
  }
  overrides.settings = {{"volumeColour", true}};
  EXPECT_THROW(mergeProject(AnnotationProject{}, overrides), Error);
}

}  // namespace
}  // namespace hf::annotate
