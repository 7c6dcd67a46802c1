// hf train --folderTraining DIR --outputFolder DIR [options]: grows a Hough forest
// (docs/forest.md) through session::TrainingJob and writes tree-<n>.json.gz files.
// Accepts the thesis's Listing B.1 (CURFIL's curfil_train options, booleans as
// `--useCIELab false`) unchanged. The forest options, their help, defaults and ranges
// come from forest::trainingSchema().

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "ProgressBar.h"
#include "SchemaOptions.h"
#include "Verb.h"
#include "hf/core/Error.h"
#include "hf/core/Progress.h"
#include "hf/forest/TrainingSchema.h"
#include "hf/io/ParameterJson.h"
#include "hf/session/TrainingJob.h"

namespace hf::cli {

namespace {

// curfil_train takes `--cacheSizeLimit true|false` besides a size in MiB.
constexpr const char* kCacheSizeLimit = "cacheSizeLimit";

std::string valueName(const ParameterSpec& spec) {
  if (spec.name == kCacheSizeLimit) return "MIB|BOOL";
  switch (spec.type) {
    case ParameterType::Integer: return "N";
    case ParameterType::Real: return "X";
    case ParameterType::Boolean: return "BOOL";
    case ParameterType::Choice: return "T";
    case ParameterType::Text: return "TEXT";
  }
  return "V";
}

/// The spec's meaning, unit and range (or choices), wrapped under the help column.
std::string helpOf(const ParameterSpec& spec) {
  std::string help = schemaHelp(spec);
  if (spec.type == ParameterType::Choice) {
    std::string choices;
    for (const std::string& c : spec.choices) choices += (choices.empty() ? "" : " or ") + c;
    help += " [" + choices + "]";
  }
  if (spec.name == kCacheSizeLimit) help += " As curfil_train: true = automatic, false = unlimited.";
  constexpr std::size_t kWidth = 72, kColumn = 28;
  std::string wrapped, line;
  std::size_t start = 0;
  while (start < help.size()) {
    std::size_t end = help.find(' ', start);
    if (end == std::string::npos) end = help.size();
    const std::string word = help.substr(start, end - start);
    if (!line.empty() && line.size() + 1 + word.size() > kWidth) {
      wrapped += line + "\n" + std::string(kColumn, ' ');
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  return wrapped + line;
}

std::string presetNames(const char* separator) {
  std::string names;
  for (const auto& preset : forest::trainingSchema().presets()) names += (names.empty() ? "" : separator) + preset.first;
  return names;
}

}  // namespace

void declareTrain(ArgParser& parser) {
  const auto& schema = forest::trainingSchema();
  parser.requiredOption({"--folderTraining"}, "DIR", "the training dataset folder (or a folder of them)")
      .requiredOption({"--outputFolder"}, "DIR", "where tree-<n>.json.gz are written (created)")
      .option({"--preset"}, "P",
              "start from a parameter set: fast (thesis Table 7.2) or standard (Table 7.1); options given override it")
      .option({"--preset-file"}, "F.json",
              "start from a preset file (resources/presets/*.json; over --preset when both are given); options "
              "given override it");
  for (const auto& parameter : schema.parameters()) {
    const ParameterSpec& spec = parameter.spec;
    parser.group(spec.group + " (curfil_train options)")
        .option({"--" + spec.name}, valueName(spec), helpOf(spec),
                parameterValueText(parameter.get(schema.defaults())));
  }
  parser.group("Output")
      .option({"--profile"}, "BOOL", "print the time of each stage", "false")
      .epilog("Example (thesis Listing B.1):\n"
              "  hf train --folderTraining data/train --outputFolder trees --trees 3 --maxTrainingSamples 300 \\\n"
              "    --featureCount 250 --numThresholds 20 --samplesPerImage 2000 --maxDepth 15 --minSampleCount 200 \\\n"
              "    --boxRadius 60 --regionSize 3 --useCIELab false --cacheSizeLimit true --maxAdditionalSamples 0 \\\n"
              "    --percentageUsageOfDispersion 50 --trainAllDepths true --randomBucketEachTree true\n"
              "  hf train --preset fast --folderTraining data/train --outputFolder trees --device cuda --profile true\n"
              "  hf train --preset-file resources/presets/forest-fast.json --folderTraining data/train "
              "--outputFolder trees");
}

namespace {

forest::TrainingParameters parametersFrom(const ParsedArgs& args) {
  const auto& schema = forest::trainingSchema();
  forest::TrainingParameters p = schema.defaults();
  if (auto preset = args.optionalValue("--preset")) {
    if (std::none_of(schema.presets().begin(), schema.presets().end(),
                     [&](const auto& named) { return named.first == *preset; }))
      throw UsageError("--preset must be " + presetNames(" or ") + ", got '" + *preset + "'");
    p = schema.preset(*preset);
  }
  if (auto file = args.optionalValue("--preset-file")) p = io::readParameterFile(*file, schema, p);
  for (const auto& parameter : schema.parameters()) {
    const std::string& name = parameter.spec.name;
    if (!args.given("--" + name)) continue;
    std::string text = args.value("--" + name);
    if (name == kCacheSizeLimit && (text == "true" || text == "auto")) text = "0";
    if (name == kCacheSizeLimit && text == "false") text = parameterValueText(std::int64_t(parameter.spec.maximum));
    try {
      schema.setText(p, name, text);
    } catch (const Error& e) {
      throw UsageError(std::string("--") + e.what());
    }
  }
  return p;
}

}  // namespace

int runTrain(const VerbContext& context) {
  const ParsedArgs& args = context.args;
  session::TrainingJobSettings settings;
  settings.parameters = parametersFrom(args);
  settings.trainingFolder = args.value("--folderTraining");
  settings.outputFolder = args.value("--outputFolder");
  settings.device = context.device;
  const bool profile = args.boolean("--profile");

  ProgressBar bar(context.err, context.terminal);
  session::TrainingJob job(settings);
  job.onProgressText(bar.callback());
  const session::TrainingSummary summary = job.run();
  bar.finish();
  char line[160];
  std::snprintf(line, sizeof line, "trained %d trees (%lld nodes, depth %d, %d classes) on %s in %.2f s\n",
                summary.trees, static_cast<long long>(summary.nodes), summary.depth, summary.classCount,
                context.device.toString().c_str(), summary.seconds);
  context.out << line;
  for (const std::filesystem::path& file : summary.files) context.out << "  " << file.string() << "\n";
  if (profile) context.out << job.timings().table();
  return 0;
}

}  // namespace hf::cli
