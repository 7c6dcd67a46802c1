// The training parameters' schema: every field round trips through JSON and text, range
// errors name the field, the presets are the thesis's tables, the preset files in
// resources/presets hold exactly the schema's presets, and the forest file's parameter
// block keeps its format.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "TestSupport.h"
#include "hf/forest/TrainingSchema.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/ParameterJson.h"

namespace hf::forest {
namespace {

const ParameterSchema<TrainingParameters>& schema() { return trainingSchema(); }

std::filesystem::path presetFolder() {
  // tests/engine/forest/ → the repository root.
  return std::filesystem::path(__FILE__).parent_path().parent_path().parent_path().parent_path() / "resources" /
         "presets";
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

/// One change to each field of TrainingParameters, by hand: a field the schema misses
/// leaves the JSON unchanged and fails the round trip test.
std::vector<std::pair<std::string, std::function<void(TrainingParameters&)>>> everyFieldChanged() {
  using P = TrainingParameters;
  return {
      {"trees", [](P& p) { p.trees = 7; }},
      {"maxTrainingSamples", [](P& p) { p.maxTrainingSamples = 42; }},
      {"featureCount", [](P& p) { p.featureCount = 999; }},
      {"numThresholds", [](P& p) { p.numThresholds = 7; }},
      {"samplesPerImage", [](P& p) { p.samplesPerImage = 123; }},
      {"maxDepth", [](P& p) { p.maxDepth = 22; }},
      {"minSampleCount", [](P& p) { p.minSampleCount = 5; }},
      {"boxRadius", [](P& p) { p.boxRadius = 0; }},
      {"regionSize", [](P& p) { p.regionSize = 9; }},
      {"useCIELab", [](P& p) { p.useCIELab = true; }},
      {"useDepthFilling", [](P& p) { p.useDepthFilling = true; }},
      {"cacheSizeLimit", [](P& p) { p.cacheSizeLimitMiB = 4096; }},
      {"maxAdditionalSamples", [](P& p) { p.maxAdditionalSamples = 1000; }},
      {"percentageUsageOfDispersion", [](P& p) { p.percentageUsageOfDispersion = 12.5; }},
      {"trainAllDepths", [](P& p) { p.trainAllDepths = true; }},
      {"randomBucketEachTree", [](P& p) { p.randomBucketEachTree = true; }},
      {"subsamplingType", [](P& p) { p.subsamplingType = SubsamplingType::PixelUniform; }},
      {"backgroundWeight", [](P& p) { p.backgroundWeight = 3.0; }},
      {"relaxedOffsetUncertainty", [](P& p) { p.relaxedOffsetUncertainty = true; }},
      {"randomSeed", [](P& p) { p.randomSeed = 9007199254740993ull; }},  // 2^53 + 1: not a double
      {"voteBins", [](P& p) { p.voteCube.bins = 16; }},
      {"voteCubeSize", [](P& p) { p.voteCube.size = 0.3f; }},
      {"orientationBins", [](P& p) { p.orientation.bins = 21; }},
  };
}

TEST(TrainingSchema, DescribesEveryFieldOnceWithItsMeaning) {
  const auto changes = everyFieldChanged();
  ASSERT_EQ(schema().parameters().size(), changes.size());
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const ParameterSpec& spec = schema().parameters()[i].spec;
    EXPECT_EQ(spec.name, changes[i].first) << "the schema lists the parameters in the forest file's order";
    EXPECT_GT(spec.meaning.size(), 20u) << spec.name;
    EXPECT_FALSE(spec.group.empty()) << spec.name;
  }
  EXPECT_EQ(schema().find("percentageUsageOfDispersion")->spec.unit, "%");
  EXPECT_EQ(schema().find("voteCubeSize")->spec.unit, "m");
  EXPECT_EQ(schema().defaults(), TrainingParameters());
}

TEST(TrainingSchema, EveryFieldRoundTripsThroughJsonAndText) {
  const std::string defaults = io::parametersToJson(schema(), TrainingParameters());
  for (const auto& [name, change] : everyFieldChanged()) {
    TrainingParameters changed;
    change(changed);
    ASSERT_NE(changed, TrainingParameters()) << name;
    const std::string json = io::parametersToJson(schema(), changed);
    EXPECT_NE(json, defaults) << name << " is not written";
    EXPECT_EQ(io::parametersFromJson(json, "p.json", schema(), TrainingParameters()), changed) << name;
    // Compact, as the forest file embeds it.
    io::JsonWriter w;
    io::writeParameters(w, schema(), changed);
    EXPECT_EQ(io::parametersFromJson(w.text(), "p.json", schema(), TrainingParameters(),
                                     io::MissingParameters::Refuse),
              changed)
        << name;
    // As text, the way --name VALUE and a form's field give it.
    TrainingParameters fromText;
    schema().setText(fromText, name, parameterValueText(schema().get(changed, name)));
    EXPECT_EQ(fromText, changed) << name;
  }
}

TEST(TrainingSchema, AFileMayHoldSomeParametersAndComments) {
  const TrainingParameters p = io::parametersFromJson(R"({"_source": "a note", "featureCount": 500, "useCIELab": true})",
                                                      "some.json", schema(), TrainingParameters::fast());
  TrainingParameters expected = TrainingParameters::fast();
  expected.featureCount = 500;
  expected.useCIELab = true;
  EXPECT_EQ(p, expected);
  // The seed as a number or as a decimal string.
  EXPECT_EQ(io::parametersFromJson(R"({"randomSeed": 17})", "n.json", schema(), TrainingParameters()).randomSeed, 17u);
  EXPECT_EQ(io::parametersFromJson(R"({"randomSeed": "17"})", "n.json", schema(), TrainingParameters()).randomSeed,
            17u);
  // A real given as an integer, an integer given as 2.0.
  const TrainingParameters q = io::parametersFromJson(R"({"voteCubeSize": 2, "trees": 4.0})", "n.json", schema(),
                                                      TrainingParameters());
  EXPECT_EQ(q.voteCube.size, 2.0f);
  EXPECT_EQ(q.trees, 4);
}

TEST(TrainingSchema, BadJsonNamesTheFileAndTheField) {
  const auto read = [](const std::string& text) {
    return errorOf([&] { io::parametersFromJson(text, "p.json", schema(), TrainingParameters()); });
  };
  const std::string unknown = read(R"({"featureCounts": 5})");
  EXPECT_NE(unknown.find("p.json: field \"featureCounts\" is not one of the training parameters"), std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find("known: trees, maxTrainingSamples, featureCount,"), std::string::npos) << unknown;
  EXPECT_EQ(read(R"({"useCIELab": "yes"})"), "p.json: field \"useCIELab\" must be true or false, got string");
  EXPECT_EQ(read(R"({"subsamplingType": "random"})"),
            "p.json: field \"subsamplingType\" must be one of classUniform, pixelUniform, got 'random'");
  EXPECT_EQ(read(R"({"randomSeed": "12a"})"),
            "p.json: field \"randomSeed\" must be a whole number (a number or a decimal string), got '12a'");
  EXPECT_EQ(read(R"([1, 2])"), "p.json: top-level value must be an object, got array");
  const std::string missing = errorOf([] {
    io::parametersFromJson(R"({"trees": 3})", "p.json", schema(), TrainingParameters(), io::MissingParameters::Refuse);
  });
  EXPECT_EQ(missing, "p.json: field \"maxTrainingSamples\" is missing");
}

TEST(TrainingSchema, RangeErrorsNameTheField) {
  for (const auto& parameter : schema().parameters()) {
    const ParameterSpec& spec = parameter.spec;
    if (spec.type != ParameterType::Integer && spec.type != ParameterType::Real) continue;
    ASSERT_TRUE(std::isfinite(spec.minimum)) << spec.name;
    const std::string below = spec.type == ParameterType::Integer ? std::to_string(std::int64_t(spec.minimum) - 1)
                                                                  : parameterValueText(spec.minimum - 1.0);
    TrainingParameters p;
    const std::string text = errorOf([&] { schema().setText(p, spec.name, below); });
    EXPECT_EQ(text.rfind(spec.name + " must be ", 0), 0u) << text;
    const std::string json = errorOf(
        [&] { io::parametersFromJson("{\"" + spec.name + "\": " + below + "}", "p.json", schema(), p); });
    EXPECT_EQ(json.rfind("p.json: field \"" + spec.name + "\" must be ", 0), 0u) << json;
    EXPECT_EQ(p, TrainingParameters()) << spec.name;
  }
}

TEST(TrainingSchema, ValidateNamesTheFieldInEngineTerms) {
  TrainingParameters p;
  p.numThresholds = 0;
  EXPECT_EQ(errorOf([&] { p.validate(); }), "training parameters: numThresholds must be in [1, 128], got 0");
  p = TrainingParameters();
  p.voteCube.size = 0.0f;
  EXPECT_EQ(errorOf([&] { p.validate(); }), "training parameters: voteCubeSize must be in [0.001, 100] m, got 0");
  p = TrainingParameters();
  p.randomSeed = ~0ull;  // above 2^63 - 1
  EXPECT_NE(errorOf([&] { p.validate(); }).find("randomSeed must be >= 0"), std::string::npos);
  EXPECT_NO_THROW(TrainingParameters().validate());
}

TEST(TrainingSchema, PresetsAreTheThesisTables) {
  // Table 7.2, the Fast Forest.
  const TrainingParameters fast = TrainingParameters::fast();
  EXPECT_EQ(fast.trees, 3);
  EXPECT_EQ(fast.maxTrainingSamples, 300);
  EXPECT_EQ(fast.featureCount, 250);
  EXPECT_EQ(fast.numThresholds, 20);
  EXPECT_EQ(fast.samplesPerImage, 2000);
  EXPECT_EQ(fast.maxDepth, 15);
  EXPECT_EQ(fast.minSampleCount, 200);
  EXPECT_EQ(fast.boxRadius, 60);
  EXPECT_EQ(fast.regionSize, 3);
  EXPECT_EQ(fast.percentageUsageOfDispersion, 80.0);
  EXPECT_FALSE(fast.useCIELab);
  // Table 7.1, the standard forest; what neither table names keeps the default.
  const TrainingParameters standard = TrainingParameters::standard();
  TrainingParameters expected = fast;
  expected.trees = 10;
  expected.featureCount = 5750;
  expected.samplesPerImage = 4500;
  expected.percentageUsageOfDispersion = 50.0;
  expected.useCIELab = true;
  EXPECT_EQ(standard, expected);
  TrainingParameters defaults;
  defaults.percentageUsageOfDispersion = 80.0;
  EXPECT_EQ(fast, defaults);
  EXPECT_EQ(TrainingParameters::preset("standard"), standard);
  EXPECT_EQ(errorOf([] { TrainingParameters::preset("quick"); }),
            "training parameters: no preset 'quick' (presets: fast, standard)");
}

TEST(TrainingSchema, PresetFilesHoldEveryFieldWithTheSchemasPresetValues) {
  for (const auto& [name, values] : schema().presets()) {
    const std::filesystem::path file = presetFolder() / ("forest-" + name + ".json");
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    // Every field present (Refuse), read over a base that differs from the preset in
    // every field, so that each one must come from the file.
    TrainingParameters other;
    for (const auto& [field, change] : everyFieldChanged()) change(other);
    const TrainingParameters read = io::readParameterFile(file, schema(), other, io::MissingParameters::Refuse);
    for (const auto& parameter : schema().parameters())
      EXPECT_EQ(parameter.get(read), parameter.get(values)) << file.filename() << " " << parameter.spec.name;
    EXPECT_EQ(read, values) << file;
  }
}

TEST(TrainingSchema, TheForestFilesParameterBlockKeepsItsFormat) {
  // Byte for byte what tree files have always held, so trees keep their bytes.
  io::JsonWriter w;
  io::writeParameters(w, schema(), TrainingParameters());
  EXPECT_EQ(w.text(),
            R"({"trees":3,"maxTrainingSamples":300,"featureCount":250,"numThresholds":20,"samplesPerImage":2000,)"
            R"("maxDepth":15,"minSampleCount":200,"boxRadius":60,"regionSize":3,"useCIELab":false,)"
            R"("useDepthFilling":false,"cacheSizeLimit":0,"maxAdditionalSamples":0,"percentageUsageOfDispersion":50,)"
            R"("trainAllDepths":false,"randomBucketEachTree":false,"subsamplingType":"classUniform",)"
            R"("backgroundWeight":0,"relaxedOffsetUncertainty":false,"randomSeed":"4711","voteBins":8,)"
            R"("voteCubeSize":1,"orientationBins":11})");
  // A float cube edge as its float's shortest text (0.3, not 0.30000001192092896).
  TrainingParameters p;
  p.voteCube.size = 0.3f;
  io::JsonWriter v;
  io::writeParameters(v, schema(), p);
  EXPECT_NE(v.text().find(R"("voteCubeSize":0.3,)"), std::string::npos) << v.text();
}

}  // namespace
}  // namespace hf::forest
