// hf predict START MAX TESTDIR STATSDIR TREE...: the thesis's curfil_predict (Appendix B,
// Listing B.2): evaluates the forest on an annotated test set at each depth from START
// to MAX and writes performance.data, precision_recall.data, confusion_matrix.data,
// report.json and precision_recall.png into STATSDIR.

#include <string>

#include "OrientationOptions.h"
#include "ProgressBar.h"
#include "Verb.h"
#include "hf/core/Progress.h"
#include "hf/session/EvaluationJob.h"

namespace hf::cli {

void declarePredict(ArgParser& parser) {
  parser.positional("START", "the first tree depth to test (root = 1)")
      .positional("MAX", "the last tree depth to test")
      .positional("TESTDIR", "the annotated test set: a dataset folder or a folder of them")
      .positional("STATSDIR", "where the statistics files go (created if needed)")
      .positionalList("TREE", "tree files (tree-*.json.gz) or a folder holding them");
  declareDetectionOption(parser, "stride");
  parser.option({"--frames", "-n"}, "N", "evaluate only the first N frames (default: all)")
      .option({"--block"}, "B", "evaluation-grid blocks of B x B x B Hough cells", "8");
  declareDetectionOption(parser, "threshold");
  parser.epilog("Writes, as curfil_predict did:\n"
                "  performance.data       # Avg_Precision Avg_Accuracy Avg_Orientation_Error(Degrees)\n"
                "  precision_recall.data  # Recall Precision   (per depth)\n"
                "  confusion_matrix.data  # Depth True_Class Predicted_0 ...\n"
                "and report.json and precision_recall.png.\n"
                "Example: hf predict 15 15 /tmp/test/dataset /tmp/stats /tmp/forest/tree-*.json.gz");
  declareOrientationOptions(parser);
}

int runPredict(const VerbContext& context) {
  const ParsedArgs& args = context.args;
  detect::EvaluationOptions options;
  const auto depthOf = [&](const char* name) {
    const std::string text = args.positional(name);
    try {
      std::size_t used = 0;
      const long value = std::stol(text, &used);
      if (used == text.size() && value >= 1 && value <= 1000) return int(value);
    } catch (const std::exception&) {
    }
    throw UsageError(std::string(name) + ": '" + text + "' is not a tree depth (a whole number >= 1)");
  };
  options.startDepth = depthOf("START");
  options.maxDepth = depthOf("MAX");
  if (options.maxDepth < options.startDepth)
    throw UsageError("MAX (" + std::to_string(options.maxDepth) + ") must not be below START (" +
                     std::to_string(options.startDepth) + ")");
  readDetectionOption(args, "stride", options.detector);
  readDetectionOption(args, "threshold", options.detector);
  options.blockSize = int(args.integer("--block", 1, 64));
  readOrientationOptions(args, options.detector);
  if (args.given("--frames")) options.maxFrames = args.integer("--frames", 1);
  session::EvaluationJobSettings settings;
  settings.testFolder = args.positional("TESTDIR");
  settings.trees = args.positionals("TREE");
  settings.options = options;
  settings.device = context.device;
  session::EvaluationJob job(settings);

  ProgressBar bar(context.err, context.terminal);
  job.onProgressText(bar.callback());
  const session::EvaluationOutcome outcome = job.run();
  bar.finish();

  session::writeEvaluationFiles(args.positional("STATSDIR"), outcome);
  for (const eval::DepthEvaluation& r : outcome.depths) context.out << session::formatDepthSummary(r);
  context.out << "wrote performance.data, precision_recall.data, confusion_matrix.data, report.json and "
                 "precision_recall.png to "
              << args.positional("STATSDIR") << "\n";
  return 0;
}

}  // namespace hf::cli
