// hf train --preset-file: a preset file of resources/presets trains the same forest,
// byte for byte, as the --preset of the same name; options given override it; a bad
// preset file is a one-line error naming the file and the key.

#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "Cli.h"
#include "TestSupport.h"
#include "hf/forest/ForestFile.h"
#include "hf/forest/TrainingSchema.h"
#include "hf/io/AtomicFile.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::cli {
namespace {

struct HfRun {
  int code = -1;
  std::string out, err;
};

HfRun hf(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  HfRun run;
  run.code = runCli(args, out, err, false);
  run.out = out.str();
  run.err = err.str();
  return run;
}

std::filesystem::path presetFile(const std::string& name) {
  // tests/app/ → the repository root.
  return std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "resources" / "presets" /
         ("forest-" + name + ".json");
}

/// The `tiny` synthetic preset's dataset, written once per test process.
const std::filesystem::path& tinyDataset() {
  static const std::filesystem::path dataset = [] {
    const std::filesystem::path root = test::processTempDir("train-preset-file");
    std::filesystem::remove_all(root);
    synth::PresetOptions preset;
    preset.frames = 3;
    synth::SynthOutputOptions output;
    output.writerThreads = 1;
    synth::writeSyntheticDataset(synth::makePreset("tiny", preset), root / "synth", output, Progress());
    return root / "synth" / "dataset";
  }();
  return dataset;
}

/// Trains with `options` into a fresh folder; returns the folder.
std::filesystem::path train(const std::string& name, const std::vector<std::string>& options) {
  const std::filesystem::path out = test::freshTempDir(name) / "trees";
  std::vector<std::string> args{"train", "--folderTraining", tinyDataset().string(), "--outputFolder", out.string(),
                                "--device", "cpu"};
  args.insert(args.end(), options.begin(), options.end());
  const HfRun run = hf(args);
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(std::regex_search(run.out, std::regex("^trained [0-9]+ trees \\([0-9]+ nodes, depth [0-9]+, [0-9]+ "
                                                    "classes\\) on cpu in [0-9.]+ s\n  .*tree-0\\.json\\.gz\n")))
      << run.out;
  return out;
}

void expectSameTreeFiles(const std::filesystem::path& a, const std::filesystem::path& b, int trees) {
  for (int t = 0; t < trees; ++t) {
    const std::string name = forest::treeFileName(t);
    ASSERT_TRUE(std::filesystem::exists(a / name)) << a / name;
    EXPECT_EQ(io::readFileBytes(a / name), io::readFileBytes(b / name)) << name;
  }
  EXPECT_FALSE(std::filesystem::exists(a / forest::treeFileName(trees)));
  EXPECT_FALSE(std::filesystem::exists(b / forest::treeFileName(trees)));
}

TEST(TrainPresetFile, FastPresetFileAndPresetFastWriteByteIdenticalTrees) {
  const auto byName = train("by-name", {"--preset", "fast"});
  const auto byFile = train("by-file", {"--preset-file", presetFile("fast").string()});
  expectSameTreeFiles(byName, byFile, 3);
  // And the trees hold the preset's parameters, every field.
  EXPECT_EQ(forest::readTreeFile(byFile / "tree-0.json.gz").parameters, forest::TrainingParameters::fast());
}

TEST(TrainPresetFile, StandardPresetFileAndPresetStandardWriteByteIdenticalTrees) {
  // Two trees and fewer features keep the test quick; the overrides apply to both alike.
  const std::vector<std::string> quick{"--trees", "2", "--featureCount", "150"};
  std::vector<std::string> byNameArgs{"--preset", "standard"}, byFileArgs{"--preset-file", presetFile("standard")};
  byNameArgs.insert(byNameArgs.end(), quick.begin(), quick.end());
  byFileArgs.insert(byFileArgs.end(), quick.begin(), quick.end());
  const auto byName = train("by-name", byNameArgs);
  const auto byFile = train("by-file", byFileArgs);
  expectSameTreeFiles(byName, byFile, 2);
  forest::TrainingParameters expected = forest::TrainingParameters::standard();
  expected.trees = 2;
  expected.featureCount = 150;
  EXPECT_EQ(forest::readTreeFile(byFile / "tree-1.json.gz").parameters, expected);
}

TEST(TrainPresetFile, OptionsGivenOverrideThePresetFile) {
  const auto out = train("override", {"--preset-file", presetFile("fast").string(), "--trees", "1", "--useCIELab",
                                      "yes", "--cacheSizeLimit", "false"});
  forest::TrainingParameters expected = forest::TrainingParameters::fast();
  expected.trees = 1;
  expected.useCIELab = true;
  expected.cacheSizeLimitMiB = std::int64_t(1) << 40;  // curfil_train's "false": unlimited
  EXPECT_EQ(forest::readTreeFile(out / "tree-0.json.gz").parameters, expected);
}

TEST(TrainPresetFile, ABadPresetFileIsAOneLineErrorNamingFileAndKey) {
  const auto dir = test::freshTempDir("bad");
  io::writeFileAtomic(dir / "p.json", std::string_view(R"({"_source": "mine", "featureCont": 300})"));
  const HfRun run = hf({"train", "--folderTraining", tinyDataset().string(), "--outputFolder", (dir / "out").string(),
                        "--preset-file", (dir / "p.json").string()});
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_NE(run.err.find("p.json: field \"featureCont\" is not one of the training parameters (known: trees,"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  const HfRun missing = hf({"train", "--folderTraining", tinyDataset().string(), "--outputFolder",
                            (dir / "out").string(), "--preset-file", (dir / "none.json").string()});
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("none.json"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace hf::cli
