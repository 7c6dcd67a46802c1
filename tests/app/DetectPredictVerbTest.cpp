// hf predict and hf detect in-process, on a tiny synthetic set with a forest trained
// here: the thesis's Listing B.2 and Appendix C command lines, their files and output,
// and their one-line errors.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "Cli.h"
#include "TestSupport.h"
#include "TinyWorld.h"
#include "hf/forest/ForestFile.h"
#include "hf/io/Json.h"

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

forest::TrainingParameters worldParameters() {
  forest::TrainingParameters p;
  p.trees = 2;
  p.featureCount = 40;
  p.numThresholds = 10;
  p.samplesPerImage = 1000;
  p.maxDepth = 8;
  p.minSampleCount = 20;
  p.boxRadius = 20;
  p.trainAllDepths = true;
  return p;
}

const test::TinyWorld& world() {
  static const test::TinyWorld w = test::makeTinyWorld("detect-predict-world", 3, worldParameters());
  return w;
}

std::string tree(int n) { return (world().forest / forest::treeFileName(n)).string(); }

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int lines(const std::string& text) { return int(std::count(text.begin(), text.end(), '\n')); }

TEST(PredictVerb, ListingB2WritesTheThreeDataFilesReportAndPlot) {
  const auto stats = test::freshTempDir("stats");
  const HfRun run = hf({"predict", "7", "8", world().dataset.string(), stats.string(), tree(0), tree(1), "--device", "cpu"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("depth 7: AP "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("depth 8: AP "), std::string::npos) << run.out;
  const std::string performance = readText(stats / "performance.data");
  EXPECT_EQ(performance.rfind("# Avg_Precision Avg_Accuracy Avg_Orientation_Error(Degrees)\n7 ", 0), 0u) << performance;
  EXPECT_EQ(lines(performance), 3);
  EXPECT_NE(performance.find("\n8 "), std::string::npos);
  const std::string pr = readText(stats / "precision_recall.data");
  EXPECT_EQ(pr.rfind("# Recall Precision\n7 ", 0), 0u) << pr.substr(0, 80);
  EXPECT_EQ(readText(stats / "confusion_matrix.data").rfind("# Depth True_Class Predicted_0 Predicted_1 Predicted_2\n7 1 ", 0),
            0u);
  EXPECT_EQ(performance.find("nan"), std::string::npos);
  const io::JsonDocument report = io::JsonDocument::readFile(stats / "report.json");
  EXPECT_EQ(report.root().field("depths").size(), 2u);
  EXPECT_TRUE(std::filesystem::file_size(stats / "precision_recall.png") > 1000);
}

TEST(PredictVerb, AFolderOfTreesWorksLikeTheFiles) {
  const auto stats = test::freshTempDir("stats");
  const HfRun run = hf({"predict", "8", "8", world().dataset.string(), stats.string(), world().forest.string(),
                        "--stride", "2", "--device", "cpu"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(lines(readText(stats / "performance.data")), 2);
}

TEST(PredictVerb, BadInputGivesOneLineReasons) {
  const auto stats = test::freshTempDir("stats");
  const HfRun deep = hf({"predict", "8", "9", world().dataset.string(), stats.string(), tree(0), "--device", "cpu"});
  EXPECT_EQ(deep.code, 1);
  EXPECT_NE(deep.err.find("depth 9 is beyond the trained depth 8"), std::string::npos) << deep.err;
  EXPECT_EQ(lines(deep.err), 1) << deep.err;

  const auto empty = test::freshTempDir("empty");
  const HfRun none = hf({"predict", "8", "8", empty.string(), stats.string(), tree(0), "--device", "cpu"});
  EXPECT_EQ(none.code, 1);
  EXPECT_NE(none.err.find("is not a dataset folder"), std::string::npos) << none.err;

  const HfRun order = hf({"predict", "9", "8", world().dataset.string(), stats.string(), tree(0)});
  EXPECT_EQ(order.code, 2);
  EXPECT_NE(order.err.find("must not be below START"), std::string::npos) << order.err;

  const HfRun word = hf({"predict", "fifteen", "8", world().dataset.string(), stats.string(), tree(0)});
  EXPECT_EQ(word.code, 2);
  EXPECT_NE(word.err.find("START: 'fifteen' is not a tree depth"), std::string::npos) << word.err;

  const HfRun kernel = hf({"predict", "8", "8", world().dataset.string(), stats.string(), tree(0),
                           "--orientation-kernel", "0"});
  EXPECT_EQ(kernel.code, 2);
  EXPECT_NE(kernel.err.find("--orientation-kernel"), std::string::npos) << kernel.err;

  // A tree of another forest (other parameters) among the files.
  forest::Tree other = forest::readTreeFile(tree(1));
  other.parameters.featureCount = 99;
  const auto foreign = test::freshTempDir("foreign");
  forest::writeTreeFile(foreign / "tree-1.json.gz", other);
  const HfRun mixed = hf({"predict", "8", "8", world().dataset.string(), stats.string(), tree(0),
                          (foreign / "tree-1.json.gz").string(), "--device", "cpu"});
  EXPECT_EQ(mixed.code, 1);
  EXPECT_NE(mixed.err.find("other parameters"), std::string::npos) << mixed.err;
  EXPECT_NE(mixed.err.find("featureCount 40 vs 99"), std::string::npos) << mixed.err;
}

TEST(DetectVerb, JsonLinesOverlaysAndProfile) {
  const auto out = test::freshTempDir("seen");
  const std::string sequence = (world().dataset / "tiny-orbit").string();
  const HfRun run = hf({"detect", "-if", sequence, "-ifo", tree(0), tree(1), "--out", out.string(), "--profile",
                        "--device", "cpu", "--boxes", world().dataset.string()});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(lines(run.out), 3) << run.out;
  std::istringstream jsonLines(run.out);
  std::string line;
  int withDetections = 0;
  while (std::getline(jsonLines, line)) {
    const io::JsonDocument doc = io::JsonDocument::parse(line, "line");
    const io::JsonValue detections = doc.root().field("detections");
    if (detections.size() > 0) {
      ++withDetections;
      EXPECT_EQ(detections.at(0).field("centre").numbers(3).size(), 3u);
      EXPECT_EQ(detections.at(0).field("orientation").numbers(4).size(), 4u);
      EXPECT_GE(detections.at(0).field("class").int32(), 0);
    }
  }
  EXPECT_EQ(withDetections, 3);
  EXPECT_TRUE(std::filesystem::exists(out / "overlay-000000.png"));
  EXPECT_TRUE(std::filesystem::exists(out / "hough-000002.png"));
  EXPECT_NE(run.err.find("ms/frame detection"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("voting"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("mean shift"), std::string::npos) << run.err;
}

TEST(DetectVerb, DepthAndStrideOptionsAndErrors) {
  const std::string sequence = (world().dataset / "tiny-orbit").string();
  const HfRun shallow = hf({"detect", "-if", sequence, "-ifo", world().forest.string(), "--depth", "4", "--stride", "2",
                            "--frames", "1", "--device", "cpu"});
  ASSERT_EQ(shallow.code, 0) << shallow.err;
  EXPECT_EQ(lines(shallow.out), 1);
  const HfRun deep = hf({"detect", "-if", sequence, "-ifo", tree(0), "--depth", "20", "--device", "cpu"});
  EXPECT_EQ(deep.code, 1);
  EXPECT_NE(deep.err.find("beyond the trained depth"), std::string::npos) << deep.err;
  const HfRun noForest = hf({"detect", "-if", sequence});
  EXPECT_EQ(noForest.code, 2);
  const HfRun missing = hf({"detect", "-if", sequence, "-ifo", "/nonexistent/tree-0.json.gz", "--device", "cpu"});
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("/nonexistent/tree-0.json.gz"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace hf::cli
