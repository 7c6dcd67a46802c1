// hf ate EST GT: absolute trajectory error (the TUM RGB-D benchmark's definition)
// between an estimated trajectory and the ground truth, after rigid alignment.

#include <cstdio>

#include "Verb.h"
#include "hf/fusion/TrajectoryError.h"

namespace hf::cli {

void declareAte(ArgParser& parser) {
  parser.positional("EST", "the estimated trajectory (TUM format, e.g. from hf fuse --trajectory)")
      .positional("GT", "the ground truth: a TUM groundtruth.txt or a 7-Scenes folder of frame-*.pose.txt")
      .option({"--max-difference"}, "S", "largest time difference of an associated pair, seconds", "0.02")
      .flag({"--json"}, "print the result as one JSON object")
      .epilog("Poses are associated by timestamp, the estimate is aligned to the ground truth by the rigid\n"
              "transform that minimises the squared position errors (Horn), and the RMSE, mean, median and\n"
              "maximum of the remaining position errors are printed (metres).\n"
              "Example: hf ate t.txt ../shared/data/7scenes-redkitchen-000-299/data");
}

int runAte(const VerbContext& context) {
  const ParsedArgs& args = context.args;
  const io::TumTrajectory estimate = fusion::readTrajectory(args.positional("EST"));
  const io::TumTrajectory groundTruth = fusion::readTrajectory(args.positional("GT"));
  const fusion::TrajectoryError ate =
      fusion::absoluteTrajectoryError(estimate, groundTruth, args.number("--max-difference", 1e-6, 1e3));
  char text[512];
  if (args.flag("--json")) {
    std::snprintf(text, sizeof text,
                  "{\"pairs\":%d,\"estimated\":%zu,\"rmse_m\":%.6f,\"mean_m\":%.6f,\"median_m\":%.6f,\"max_m\":%.6f}\n",
                  ate.pairs, estimate.size(), ate.rmse, ate.mean, ate.median, ate.max);
  } else {
    std::snprintf(text, sizeof text,
                  "pairs        %d of %zu estimated poses\nATE rmse     %.4f m\nATE mean     %.4f m\n"
                  "ATE median   %.4f m\nATE max      %.4f m\n",
                  ate.pairs, estimate.size(), ate.rmse, ate.mean, ate.median, ate.max);
  }
  context.out << text;
  return 0;
}

}  // namespace hf::cli
