// hf train --folderTraining DIR --outputFolder DIR [options]: grows a Hough forest
// (docs/forest.md) and writes tree-<n>.json.gz files. Accepts the thesis's Listing B.1
// (CURFIL's curfil_train options, booleans as `--useCIELab false`) unchanged.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "ProgressBar.h"
#include "Verb.h"
#include "hf/core/Error.h"
#include "hf/core/Progress.h"
#include "hf/core/Timing.h"
#include "hf/forest/ForestFile.h"
#include "hf/forest/Trainer.h"

namespace hf::cli {

void declareTrain(ArgParser& parser) {
  const forest::TrainingParameters d;
  parser.requiredOption({"--folderTraining"}, "DIR", "the training dataset folder (or a folder of them)")
      .requiredOption({"--outputFolder"}, "DIR", "where tree-<n>.json.gz are written (created)")
      .option({"--preset"}, "P", "start from a parameter set: fast (thesis Table 7.2) or standard (Table 7.1); "
                                 "options given override it")
      .group("Forest (curfil_train options)")
      .option({"--trees"}, "N", "number of trees", std::to_string(d.trees))
      .option({"--maxTrainingSamples"}, "N", "images per tree", std::to_string(d.maxTrainingSamples))
      .option({"--featureCount"}, "N", "random features per level", std::to_string(d.featureCount))
      .option({"--numThresholds"}, "N", "thresholds per feature and node", std::to_string(d.numThresholds))
      .option({"--samplesPerImage"}, "N", "training pixels per image", std::to_string(d.samplesPerImage))
      .option({"--subsamplingType"}, "T", "classUniform or pixelUniform", "classUniform")
      .option({"--maxDepth"}, "N", "tree levels (root = 1)", std::to_string(d.maxDepth))
      .option({"--minSampleCount"}, "N", "nodes with fewer samples become leaves", std::to_string(d.minSampleCount))
      .option({"--boxRadius"}, "R", "largest feature offset, pixel·metres", std::to_string(d.boxRadius))
      .option({"--regionSize"}, "R", "largest region half-extent, pixel·metres", std::to_string(d.regionSize))
      .option({"--useCIELab"}, "BOOL", "colour features in CIELab instead of RGB", "false")
      .option({"--useDepthFilling"}, "BOOL", "fill missing depth from neighbouring pixels", "false")
      .option({"--percentageUsageOfDispersion"}, "P", "% of nodes that minimise the offset uncertainty",
              "50")
      .option({"--backgroundWeight"}, "L", "λ of the background-weighted information gain (Eq. 5-7); 0 = off", "0")
      .option({"--relaxedOffsetUncertainty"}, "BOOL", "per-class offset uncertainty (Eq. 4)", "false")
      .option({"--trainAllDepths"}, "BOOL", "statistics in every node (depth chosen at test time)", "false")
      .option({"--randomBucketEachTree"}, "BOOL", "each tree its own random subset of images", "false")
      .option({"--maxAdditionalSamples"}, "N", "extra samples pushed down each finished tree", "0")
      .option({"--randomSeed"}, "S", "seed of every random choice", std::to_string(d.randomSeed))
      .option({"--voteBins"}, "N", "voting-cube bins per side", "8")
      .option({"--voteCubeSize"}, "M", "voting-cube edge, metres", "1")
      .option({"--orientationBins"}, "N", "orientation bins per side over qx, qy, qz", "11")
      .group("Resources and output")
      .option({"--cacheSizeLimit"}, "MIB|BOOL",
              "image cache: true = automatic (half the RAM / the free GPU memory), false = unlimited, or MiB",
              "true")
      .option({"--profile"}, "BOOL", "print the time of each stage", "false")
      .epilog("Example (thesis Listing B.1):\n"
              "  hf train --folderTraining data/train --outputFolder trees --trees 3 --maxTrainingSamples 300 \\\n"
              "    --featureCount 250 --numThresholds 20 --samplesPerImage 2000 --maxDepth 15 --minSampleCount 200 \\\n"
              "    --boxRadius 60 --regionSize 3 --useCIELab false --cacheSizeLimit true --maxAdditionalSamples 0 \\\n"
              "    --percentageUsageOfDispersion 50 --trainAllDepths true --randomBucketEachTree true\n"
              "  hf train --preset fast --folderTraining data/train --outputFolder trees --device cuda --profile true");
}

namespace {

forest::TrainingParameters parametersFrom(const ParsedArgs& args) {
  forest::TrainingParameters p;
  if (auto preset = args.optionalValue("--preset")) {
    try {
      p = forest::TrainingParameters::preset(*preset);
    } catch (const Error& e) {
      throw UsageError(std::string("--preset: ") + e.what());
    }
  }
  auto integer = [&](const char* name, int& field, std::int64_t lo, std::int64_t hi) {
    if (args.given(name) || !args.given("--preset")) field = int(args.integer(name, lo, hi));
  };
  auto boolean = [&](const char* name, bool& field) {
    if (args.given(name) || !args.given("--preset")) field = args.boolean(name);
  };
  integer("--trees", p.trees, 1, 1000);
  integer("--maxTrainingSamples", p.maxTrainingSamples, 1, INT32_MAX);
  integer("--featureCount", p.featureCount, 1, 65535);
  integer("--numThresholds", p.numThresholds, 1, 128);
  integer("--samplesPerImage", p.samplesPerImage, 1, 1000000);
  integer("--maxDepth", p.maxDepth, 1, 30);
  integer("--minSampleCount", p.minSampleCount, 1, INT32_MAX);
  integer("--boxRadius", p.boxRadius, 0, 32767);
  integer("--regionSize", p.regionSize, 1, 32767);
  integer("--maxAdditionalSamples", p.maxAdditionalSamples, 0, INT32_MAX);
  integer("--voteBins", p.voteCube.bins, 1, 64);
  integer("--orientationBins", p.orientation.bins, 1, 64);
  boolean("--useCIELab", p.useCIELab);
  boolean("--useDepthFilling", p.useDepthFilling);
  boolean("--relaxedOffsetUncertainty", p.relaxedOffsetUncertainty);
  boolean("--trainAllDepths", p.trainAllDepths);
  boolean("--randomBucketEachTree", p.randomBucketEachTree);
  if (args.given("--percentageUsageOfDispersion") || !args.given("--preset"))
    p.percentageUsageOfDispersion = args.number("--percentageUsageOfDispersion", 0.0, 100.0);
  p.backgroundWeight = args.number("--backgroundWeight", 0.0, 1e6);
  p.voteCube.size = float(args.number("--voteCubeSize", 1e-3, 100.0));
  p.randomSeed = std::uint64_t(args.integer("--randomSeed", 0));
  try {
    p.subsamplingType = forest::parseSubsamplingType(args.value("--subsamplingType"));
  } catch (const Error& e) {
    throw UsageError(std::string("--") + e.what());
  }
  const std::string cache = args.value("--cacheSizeLimit");
  if (cache == "true" || cache == "auto") p.cacheSizeLimitMiB = 0;
  else if (cache == "false") p.cacheSizeLimitMiB = std::int64_t(1) << 40;
  else p.cacheSizeLimitMiB = args.integer("--cacheSizeLimit", 1);
  try {
    p.validate();
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
  return p;
}

}  // namespace

int runTrain(const VerbContext& context) {
  const ParsedArgs& args = context.args;
  const forest::TrainingParameters p = parametersFrom(args);
  const bool profile = args.boolean("--profile");
  const std::filesystem::path output(args.value("--outputFolder"));
  const auto start = std::chrono::steady_clock::now();

  ProgressBar bar(context.err, context.terminal);
  Progress progress(bar.callback());
  StageTimings timings;
  const std::vector<forest::Tree> trees =
      forest::trainForest(args.value("--folderTraining"), p, context.device, progress, &timings);
  bar.finish();
  {
    ScopedTimer timer(&timings, "writing");
    forest::writeForest(output, trees);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  long nodes = 0;
  int depth = 0;
  for (const forest::Tree& t : trees) {
    nodes += t.nodeCount();
    depth = std::max(depth, t.depth());
  }
  char line[160];
  std::snprintf(line, sizeof line, "trained %zu trees (%ld nodes, depth %d, %d classes) on %s in %.2f s\n",
                trees.size(), nodes, depth, trees.front().classCount, context.device.toString().c_str(), seconds);
  context.out << line;
  for (const forest::Tree& t : trees) context.out << "  " << (output / forest::treeFileName(t.index)).string() << "\n";
  if (profile) context.out << timings.table();
  return 0;
}

}  // namespace hf::cli
