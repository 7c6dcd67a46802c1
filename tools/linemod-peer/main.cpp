// hf-linemod-peer: the LINEMOD row of issue 6. Trains OpenCV's LINEMOD on a HoughFusion
// training dataset (one template per visible object of each frame, from its mask),
// detects every frame of a test dataset, and scores the detections with the engine's
// evaluation (the protocol of `hf predict`): single-class AP on the first sequences,
// multi-class AP on all, training time and test time per frame. See README.md.

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "ArgParser.h"
#include "PeerEvaluation.h"
#include "PeerReport.h"
#include "ProgressBar.h"
#include "hf/core/Error.h"
#include "hf/io/DatasetReader.h"

namespace {

using hf::cli::ArgParser;
using hf::cli::ParsedArgs;

constexpr const char* kCommand = "hf-linemod-peer";

ArgParser makeParser() {
  ArgParser parser(kCommand, "OpenCV LINEMOD trained and scored on HoughFusion datasets (the issue-6 peer)");
  parser.requiredOption({"--train"}, "DIR", "training dataset folder (or folder of them), as for hf train")
      .requiredOption({"--test"}, "DIR", "annotated test dataset folder (or folder of them), as for hf predict")
      .requiredOption({"--out"}, "DIR", "where report.json, single/ and multi/ go (created if needed)")
      .option({"--single-sequences"}, "N", "single-class AP on the first N test sequences (the thesis: 2)", "2")
      .option({"--threshold"}, "T", "LINEMOD similarity threshold of a match, percent", "60")
      .option({"--depth-range"}, "MM", "DepthNormal distance threshold, mm (getDefaultLINEMOD: 2000)", "5000")
      .option({"--nms"}, "R", "drop detections within R metres of a stronger one", "0.2")
      .option({"--max-detections"}, "N", "detections kept per frame", "50")
      .option({"--min-pixels"}, "N", "objects with fewer mask pixels give no template", "400")
      .option({"--train-every"}, "N", "a template from every N-th training frame", "1")
      .option({"--train-frames"}, "N", "at most N training frames (default: all)")
      .option({"--frames", "-n"}, "N", "detect only the first N test frames (default: all)")
      .epilog("Example:\n"
              "  hf synth --preset chairs-train --frames 6 --out /tmp/train\n"
              "  hf synth --preset chairs-test --frames 6 --out /tmp/test\n"
              "  hf-linemod-peer --train /tmp/train/dataset --test /tmp/test/dataset --out /tmp/linemod");
  return parser;
}

std::string describe(const hf::eval::DepthEvaluation& r) {
  char line[320];
  std::snprintf(line, sizeof(line),
                "AP %.4f (class-agnostic %.4f, class-aware %.4f), classification %.4f, orientation error %.2f deg, "
                "%ld objects in %ld frames, %ld detections (%ld correct)",
                r.curve.averagePrecision, r.averagePrecisionClassAgnostic, r.averagePrecisionClassAware,
                r.confusion.accuracy(), r.orientation.meanDegrees(), r.objects, r.frames, r.detections,
                r.detectionsCorrect);
  return line;
}

int run(const ParsedArgs& args, std::ostream& out, std::ostream& err, bool terminal) {
  hf::peer::LinemodOptions options;
  options.matchThreshold = float(args.number("--threshold", 0.0, 100.0));
  options.depthRangeMm = int(args.integer("--depth-range", 1, 65535));
  options.nmsRadius = float(args.number("--nms", 0.0, 10.0));
  options.maxDetections = int(args.integer("--max-detections", 1, 100000));
  options.minMaskPixels = int(args.integer("--min-pixels", 1));
  options.trainEvery = int(args.integer("--train-every", 1));
  if (args.given("--train-frames")) options.maxTrainFrames = args.integer("--train-frames", 1);
  const std::int64_t testFrames = args.given("--frames") ? args.integer("--frames", 1) : 0;

  hf::peer::PeerReport report;
  report.trainingFolder = args.value("--train");
  report.testFolder = args.value("--test");
  report.options = options;
  report.singleSequences = int(args.integer("--single-sequences", 1, 1000000));

  hf::peer::LinemodModel model(options);
  {
    hf::cli::ProgressBar bar(err, terminal);
    hf::Progress progress(bar.callback());
    report.training = model.train(report.trainingFolder, progress.portion(0.0, 1.0, "training"));
    bar.finish();
  }
  const hf::peer::TrainingSummary& t = report.training;
  out << "trained " << t.templates << " templates (";
  for (auto it = t.templatesPerClass.begin(); it != t.templatesPerClass.end(); ++it)
    out << (it == t.templatesPerClass.begin() ? "" : ", ") << "class " << it->first << ": " << it->second;
  char line[256];
  std::snprintf(line, sizeof(line), ") from %lld frames in %.2f s (LINEMOD extraction %.2f s; CPU %.2f s); "
                "%lld objects, %lld too small, %lld without enough features\n",
                (long long)t.frames, t.seconds, t.extractionSeconds, t.cpuSeconds, (long long)t.objects,
                (long long)t.tooSmall, (long long)t.failed);
  out << line;

  std::vector<hf::peer::PeerFrame> frames;
  {
    hf::cli::ProgressBar bar(err, terminal);
    hf::Progress progress(bar.callback());
    frames = hf::peer::detectTestSet(model, report.testFolder, testFrames, progress.portion(0.0, 1.0, "detecting"));
    bar.finish();
  }
  report.testSequences = hf::io::DatasetReader(report.testFolder).sequenceCount();
  report.single = hf::peer::scorePeerFrames(hf::peer::firstSequences(frames, report.singleSequences));
  report.multi = hf::peer::scorePeerFrames(frames);
  for (const hf::peer::PeerFrame& f : frames) report.testCpuSecondsPerFrame += f.cpuSeconds / double(frames.size());
  hf::peer::writePeerReport(args.value("--out"), report);

  out << "single-class (first " << report.singleSequences << " sequences): " << describe(report.single) << "\n";
  out << "multi-class (all " << report.testSequences << " sequences): " << describe(report.multi) << "\n";
  std::snprintf(line, sizeof(line), "test: %.1f ms/frame (CPU %.1f ms/frame) over %ld frames\n",
                1e3 * report.multi.secondsPerFrame, 1e3 * report.testCpuSecondsPerFrame, report.multi.frames);
  out << line;
  out << "wrote report.json, single/ and multi/ to " << args.value("--out") << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    const ArgParser parser = makeParser();
    const ParsedArgs parsed = parser.parse(args);
    if (parsed.helpRequested()) {
      std::cout << parser.help();
      return 0;
    }
    return run(parsed, std::cout, std::cerr, isatty(STDERR_FILENO) != 0);
  } catch (const hf::cli::UsageError& error) {
    std::cerr << kCommand << ": " << error.what() << " (see '" << kCommand << " --help')\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << kCommand << ": " << error.what() << "\n";
    return 1;
  }
}
